#pragma once
// Runs the real monotower executable from a test (exit code, stdout, stderr) and checks the bad-input
// contract of README: exit code 2 and exactly one line on stderr naming the file, the key, the value and
// what is allowed. Test support only: includes nothing from src/.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace cli_run {

namespace fs = std::filesystem;

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A directory of the build tree for one test's files.
inline fs::path work_dir(const std::string& name) {
  const fs::path dir = fs::path(MONOTOWER_BINARY).parent_path() / name;
  fs::create_directories(dir);
  return dir;
}

/// Replaces the one occurrence of `from` (the test fails if it is not there exactly once).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(from, at + 1) == std::string::npos);
  return text.replace(at, from.size(), to);
}

struct Run {
  int code = -1;
  std::string out, err;
};

/// Runs `monotower COMMAND FILE ARGS...`; arguments are single-quoted for the shell; stdout and stderr go
/// to FILE.out and FILE.err beside the input.
inline Run run(const std::string& command, const fs::path& file, const std::vector<std::string>& args = {}) {
  const fs::path out = fs::path(file).replace_extension(".out"),
                 err = fs::path(file).replace_extension(".err");
  std::string cmd = "'" + std::string(MONOTOWER_BINARY) + "' " + command + " '" + file.string() + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  cmd += " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

/// Exit code 2 and exactly one line on stderr holding the file name and every fragment (key, value, rule).
inline void check_bad_input(const std::string& command, const fs::path& file,
                            const std::vector<std::string>& fragments,
                            const std::vector<std::string>& args = {}) {
  const Run r = run(command, file, args);
  INFO("stderr: " << r.err);
  CHECK(r.code == 2);
  REQUIRE(!r.err.empty());
  CHECK(r.err.back() == '\n');
  CHECK(r.err.find('\n') == r.err.size() - 1);  // one line
  CHECK(r.err.find(file.string()) != std::string::npos);
  for (const auto& f : fragments) {
    INFO("expected fragment: " << f);
    CHECK(r.err.find(f) != std::string::npos);
  }
  std::cout << file.filename().string() << ": exit " << r.code << ", " << r.err;
}

/// `monotower rao` on a copy of models/draugen.toml in `dir` (rao writes MODEL.out / MODEL.err beside its
/// input) at one frequency omega, with `extra` arguments; returns the CSV's column names and its one row.
struct CsvRow {
  std::vector<std::string> names;
  std::vector<double> values;
  /// The value of the column `name` (the test fails if there is none).
  double operator[](const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return values[i];
    FAIL("no column " << name);
    return 0.0;
  }
};
inline CsvRow draugen_rao_row(const fs::path& dir, double omega, std::vector<std::string> extra = {}) {
  const fs::path csv = dir / "rao.csv", model = dir / "draugen.toml";
  fs::copy_file(fs::path(MONOTOWER_SOURCE_DIR) / "models/draugen.toml", model,
                fs::copy_options::overwrite_existing);
  std::vector<std::string> args = {"--omega-from", std::to_string(omega), "--omega-to", "1.0", "--count", "1",
                                   "-o",           csv.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const Run rao = run("rao", model, args);
  INFO(rao.err);
  REQUIRE(rao.code == 0);
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  CsvRow r;
  std::stringstream hs(header), ls(line);
  for (std::string c; std::getline(hs, c, ',');) r.names.push_back(c);
  for (std::string c; std::getline(ls, c, ',');) r.values.push_back(std::stod(c));
  REQUIRE(r.names.size() == r.values.size());
  return r;
}

}  // namespace cli_run
