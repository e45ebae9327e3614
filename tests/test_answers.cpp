// SUNDIALS-style answer files (issue 9, item 7): tests/answers/*.txt hold the figures the manual publishes
// for the shipped models (eigenperiods, heave, the verify table and kernel checks of the main job), each
// with the snippet of the page that prints it. For every file this test
//   1. runs the command of its `run:` line through the real executable (eigen --json; simulate to HDF5),
//   2. compares every value with the fresh result: |computed - answer| <= max(1e-6 |answer|, half a unit
//      of the answer's last printed digit) (README prints 4-7 significant figures; 1e-6 is the issue's
//      tolerance where the printed digits allow it),
//   3. checks that the page contains the snippet verbatim and that the snippet holds the value, the page
//      being one of the file's `page:` lines (docs/verification/paper.md, ...) or, without them, README.md
//      or any page under docs/,
// so that the manual cannot drift from the code. These are REGRESSION checks of the printed figures
// (issue 25): the answers are the manual's monotower columns, which the program printed; they catch the
// manual and the code drifting apart, not a wrong result. The second case compares the answers that have
// an independent source with that source directly (closed forms; the other figures' sources are the tests
// named in the manual next to them).
#include <sys/wait.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "output/Hdf5File.hpp"
#include "support/CliRun.hpp"

namespace {

namespace fs = std::filesystem;

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

struct Answer {
  std::string key, value, snippet;
};

struct AnswerFile {
  std::vector<std::string> run;    // command, then arguments
  std::vector<std::string> pages;  // the pages that print the figures (relative to the source tree)
  std::vector<Answer> answers;
};

AnswerFile read_answers(const fs::path& p) {
  AnswerFile f;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    if (line.rfind("run:", 0) == 0) {
      std::istringstream s(line.substr(4));
      for (std::string w; s >> w;) f.run.push_back(w);
      continue;
    }
    if (line.rfind("page:", 0) == 0) {
      f.pages.push_back(trim(line.substr(5)));
      continue;
    }
    // key | value | snippet (the snippet may hold '|': README tables)
    const auto a = line.find('|'), b = a == std::string::npos ? a : line.find('|', a + 1);
    REQUIRE(b != std::string::npos);
    f.answers.push_back(
        {trim(line.substr(0, a)), trim(line.substr(a + 1, b - a - 1)), trim(line.substr(b + 1))});
  }
  REQUIRE(f.run.size() >= 2);
  return f;
}

/// Half a unit of the last printed digit of `text` ("4.0578" -> 5e-5, "1.69e-03" -> 5e-6, "24" -> 0.5).
double half_unit(const std::string& text) {
  const auto e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  const auto dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : int(mantissa.size() - dot - 1);
  const int exponent = e == std::string::npos ? 0 : std::stoi(text.substr(e + 1));
  return 0.5 * std::pow(10.0, exponent - decimals);
}

/// The number at `key` ("heave_period", "coupled_periods[2]") of the flat JSON object of `eigen --json`.
double json_number(const std::string& json, const std::string& key) {
  const auto br = key.find('[');
  const std::string name = key.substr(0, br);
  const std::size_t index = br == std::string::npos ? 0 : std::stoul(key.substr(br + 1));
  const auto at = json.find("\"" + name + "\": ");
  REQUIRE(at != std::string::npos);
  std::size_t p = at + name.size() + 4;
  if (br != std::string::npos) {
    REQUIRE(json[p] == '[');
    ++p;
    for (std::size_t k = 0; k < index; ++k) {
      p = json.find(',', p);
      REQUIRE(p != std::string::npos);
      ++p;
    }
  }
  return std::stod(json.substr(p));
}

/// The number at `key` of a simulate file: a dataset's first value, or "/verification/x[Tc2]" for the
/// row of label Tc2.
double h5_number(const monotower::Hdf5Reader& f, const std::string& key) {
  const auto br = key.find('[');
  const std::vector<double> v = f.read(key.substr(0, br));
  if (br == std::string::npos) {
    REQUIRE(!v.empty());
    return v[0];
  }
  const std::string label = key.substr(br + 1, key.size() - br - 2);
  const std::vector<std::string> labels = f.read_strings("/verification/label");
  for (std::size_t i = 0; i < labels.size() && i < v.size(); ++i)
    if (labels[i] == label) return v[i];
  FAIL("no /verification row labelled " << label);
  return 0;
}

/// The text of the pages an answer file names, else of README.md and every page of the manual (docs/).
std::string published_text(const fs::path& root, const AnswerFile& af) {
  std::vector<fs::path> pages;
  for (const std::string& p : af.pages) pages.push_back(root / p);
  if (pages.empty()) {
    pages.push_back(root / "README.md");
    for (const auto& e : fs::recursive_directory_iterator(root / "docs"))
      if (e.path().extension() == ".md") pages.push_back(e.path());
  }
  std::string text;
  for (const fs::path& p : pages) {
    INFO("page " << p.string());
    REQUIRE(fs::exists(p));
    text += cli_run::read_file(p) + "\n";
  }
  return text;
}

/// `monotower COMMAND FILE ARGS...` with stdout and stderr in `stem`.out/.err (not beside the input,
/// which lies in the source tree).
cli_run::Run run_in(const fs::path& stem, const std::string& command, const fs::path& file,
                    const std::vector<std::string>& args) {
  std::string cmd = "'" + std::string(MONOTOWER_BINARY) + "' " + command + " '" + file.string() + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  const fs::path out = stem.string() + ".out", err = stem.string() + ".err";
  const int status = std::system((cmd + " > '" + out.string() + "' 2> '" + err.string() + "'").c_str());
  cli_run::Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = cli_run::read_file(out);
  r.err = cli_run::read_file(err);
  return r;
}

}  // namespace

TEST_CASE("answer files (regression): the figures the manual publishes are what the code computes today",
          "[answers]") {
  const fs::path root = MONOTOWER_SOURCE_DIR;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(root / "tests" / "answers"))
    if (e.path().extension() == ".txt") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 8);
  for (const fs::path& p : files) {
    DYNAMIC_SECTION(p.filename().string()) {
      const AnswerFile af = read_answers(p);
      REQUIRE(!af.answers.empty());
      const std::string published = published_text(root, af);
      const fs::path input = root / af.run[1];
      std::vector<std::string> args(af.run.begin() + 2, af.run.end());
      const fs::path work = cli_run::work_dir("test_answers_files");
      const fs::path h5 = work / (p.stem().string() + ".h5");
      if (af.run[0] == "simulate") args.insert(args.end(), {"-o", h5.string()});
      const cli_run::Run r = run_in(work / p.stem(), af.run[0], input, args);
      INFO("command: " << af.run[0] << " " << input.string() << "\nstderr: " << r.err);
      REQUIRE(r.code == 0);
      std::unique_ptr<monotower::Hdf5Reader> file;
      if (af.run[0] == "simulate") file = std::make_unique<monotower::Hdf5Reader>(h5.string());
      for (const Answer& a : af.answers) {
        INFO(p.filename().string() << ": " << a.key << " = " << a.value << " (page: \"" << a.snippet
                                   << "\")");
        const double answer = std::stod(a.value);
        const double computed = file ? h5_number(*file, a.key) : json_number(r.out, a.key);
        const double tol = std::max(1e-6 * std::abs(answer), half_unit(a.value));
        CHECK(std::abs(computed - answer) <= tol);
        CHECK(published.find(a.snippet) != std::string::npos);
        CHECK(a.snippet.find(a.value) != std::string::npos);
      }
    }
  }
}

TEST_CASE("answer files: the sloshing periods against the closed form of an upright cylinder", "[answers]") {
  // Independent source: the natural sloshing frequencies of an upright circular cylinder of radius r0 filled
  // to depth h, sigma_n^2 = g (j_n / r0) tanh(j_n h / r0) with j_n the zeros of J_1' (Abramson 1966; Faltinsen
  // & Timokha 2009, ch. 5), computed here, not by the code. Draugen: r0 = 7.5 m, h = 250 - 7 = 243 m;
  // monopile: r0 = 4.19 m, h = 45 - 1 = 44 m (models/*.toml), g = 9.81. Each answer must equal the closed
  // form to half a unit of its last printed digit.
  const double j1p[5] = {1.8411837813406593, 5.3314427735250325, 8.5363163663462770, 11.706004902592064,
                         14.863588633909033};
  struct Tank {
    std::string file;
    double r0, h;
  };
  const fs::path root = MONOTOWER_SOURCE_DIR;
  int compared = 0;
  for (const Tank& t : {Tank{"draugen-eigen.txt", 7.5, 243.0}, Tank{"monopile-eigen.txt", 4.19, 44.0}}) {
    const AnswerFile af = read_answers(root / "tests" / "answers" / t.file);
    for (const Answer& a : af.answers) {
      if (a.key.rfind("sloshing_periods[", 0) != 0) continue;
      const int n = std::stoi(a.key.substr(17));
      REQUIRE(n < 5);
      const double k = j1p[n] / t.r0,
                   period = 2.0 * 3.14159265358979323846 / std::sqrt(9.81 * k * std::tanh(k * t.h));
      INFO(t.file << ": " << a.key << " = " << a.value << ", closed form " << period);
      CHECK(std::abs(period - std::stod(a.value)) <= half_unit(a.value));
      ++compared;
    }
  }
  CHECK(compared == 6);
}
