// Issue 13: a section table read from a CSV file ([tower.sections] file = "...", README "Section tables").
// References: (1) the stepped steel tube the shipped table was tabulated from (models/stepped-tower.toml,
// whose m, EI, rho I the model computes from R_e, R_i, rho, E): a table equal to the tube gives its periods
// (to 1e-10, the agreement issue 13 asks of a table equal to a tube); (2) the same table written inline as
// TOML arrays, parsed here by the test's own reader: it must give identical periods (the file is only another
// spelling of the table). Bad files go through the real executable (tests/support/CliRun.hpp): exit 2 and
// one line naming the file, the line and column, the value and the rule.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "model/ModelFile.hpp"
#include "support/CliRun.hpp"
#include "support/StructuralPeriods.hpp"

using namespace monotower;
namespace fs = std::filesystem;

namespace {
const fs::path kModels = fs::path(MONOTOWER_SOURCE_DIR) / "models";
const fs::path kTableModel = kModels / "import-examples" / "stepped-tower-table.toml";
const fs::path kTableFile = kModels / "import-examples" / "stepped-tower-sections.csv";
constexpr double kTableEqualsTube = 1e-10;  // issue 13, item 6

std::vector<double> periods(const Model& m) { return test_support::structural_periods(m, 4); }
using test_support::worst_relative;

// The CSV's columns as TOML arrays (the test's own reading: skip '#' lines, the header, split at commas;
// the header is "z, mass_per_length, EI, rotary_inertia_per_length, outer_diameter").
std::string inline_arrays(const std::string& csv) {
  std::vector<std::vector<std::string>> cols(5);
  std::istringstream in(csv);
  bool header = true;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      REQUIRE(line == "z, mass_per_length, EI, rotary_inertia_per_length, outer_diameter");
      header = false;
      continue;
    }
    std::istringstream cells(line);
    std::string cell;
    for (auto& c : cols) {
      REQUIRE(std::getline(cells, cell, ','));
      c.push_back(cell);
    }
  }
  const char* keys[] = {"z", "mass_per_length", "bending_stiffness", "rotary_inertia", "outer_diameter"};
  std::string s;
  for (std::size_t k = 0; k < cols.size(); ++k) {
    s += std::string(keys[k]) + " = [";
    for (std::size_t i = 0; i < cols[k].size(); ++i) s += (i ? "," : "") + cols[k][i];
    s += "]\n";
  }
  return s;
}
}  // namespace

TEST_CASE("a section table from a CSV file equals the tube it tabulates and its inline copy",
          "[stepped][sections]") {
  const std::string file_line = "file = \"stepped-tower-sections.csv\"\n";
  const std::string model_text = cli_run::read_file(kTableModel);
  const std::string inline_text =
      cli_run::replaced(model_text, file_line, inline_arrays(cli_run::read_file(kTableFile)));
  for (const char* rayleigh : {"false", "true"}) {
    const std::vector<Override> o = {{"physics.rotary_inertia", rayleigh}};
    const Model from_file = load_model(kTableModel.string(), o);
    REQUIRE(from_file.tower.sections.z.size() == 13);
    CHECK(from_file.tower.sections.file ==
          (kTableModel.parent_path() / "stepped-tower-sections.csv").string());
    const auto t_file = periods(from_file);
    const auto t_tube = periods(load_model((kModels / "stepped-tower.toml").string(), o));
    // the inline copy is loaded under the same label, so only the table's spelling differs
    const auto t_inline = periods(load_model_text(inline_text, kTableModel.string(), o));
    // the echoed model text (outputs' "model" attribute) carries the table inline and loads on its own
    const auto t_echo = periods(load_model_text(from_file.source_text, "echo.toml"));
    for (int i = 0; i < 4; ++i)
      INFO("rotary_inertia " << rayleigh << ": T" << i + 1 << " = " << t_file[i] << " s (file), " << t_tube[i]
                             << " s (tube)");
    CHECK(worst_relative(t_file, t_tube) < kTableEqualsTube);
    CHECK(t_file == t_inline);  // the same doubles reach the model: identical periods
    CHECK(t_file == t_echo);
    CHECK(from_file.source_text.find("stepped-tower-sections.csv") != std::string::npos);
  }
}

TEST_CASE("bad section files and option names are refused: exit 2, one line naming file, place, value, rule",
          "[stepped][sections][input]") {
  const fs::path dir = cli_run::work_dir("test_section_files");
  const std::string model = cli_run::read_file(kTableModel), csv = cli_run::read_file(kTableFile);
  // Writes STEM.toml (the example with `model_from` -> `model_to`) and its table STEM.csv (the example's with
  // `csv_from` -> `csv_to`) and checks the one-line error.
  const auto bad = [&](const std::string& stem, const std::string& model_from, const std::string& model_to,
                       const std::string& csv_from, const std::string& csv_to,
                       const std::vector<std::string>& fragments) {
    std::string m =
        cli_run::replaced(model, "file = \"stepped-tower-sections.csv\"", "file = \"" + stem + ".csv\"");
    if (!model_from.empty()) m = cli_run::replaced(m, model_from, model_to);
    const fs::path model_path = dir / (stem + ".toml");
    std::ofstream(model_path) << m;
    std::ofstream(dir / (stem + ".csv"))
        << (csv_from.empty() ? csv : cli_run::replaced(csv, csv_from, csv_to));
    cli_run::check_bad_input("eigen", model_path, fragments);
  };
  // Line numbers: 6 comment lines, the header on line 7, the station z = 0 on line 8, z = 8 on line 9, ...
  const std::string row9 = "8.0, 5846.899769004967, 599516896148.7234, 24266.160082210234, 5.8";
  SECTION("a missing file") {
    bad("missing-file", "file = \"missing-file.csv\"", "file = \"no-such-table.csv\"", "", "",
        {"tower.sections.file", "no-such-table.csv", "cannot be read",
         "relative to the model file's folder"});
  }
  SECTION("a missing required column") {
    bad("no-mass", "", "", csv, "z, EI\n0.0, 1e11\n96.0, 1e11\n",
        {".csv", "line 1 (header)", "(no mass_per_length)", "required column is missing"});
  }
  SECTION("an unknown column") {
    bad("unknown-column", "", "", "outer_diameter\n", "diameter\n",
        {".csv", "line 7 (header), column 5", "\"diameter\"", "unknown"});
  }
  SECTION("a non-numeric cell") {
    bad("non-numeric", "", "", row9, "8.0, 5846.899769004967, 6e11 Nm2, 24266.160082210234, 5.8",
        {".csv", "line 9, column EI", "\"6e11 Nm2\"", "must be a number"});
  }
  SECTION("NaN") {
    bad("nan", "", "", row9, "8.0, nan, 599516896148.7234, 24266.160082210234, 5.8",
        {".csv", "line 9, column mass_per_length", "nan", "finite"});
  }
  SECTION("a negative value") {
    bad("negative", "", "", row9, "8.0, 5846.899769004967, -599516896148.7234, 24266.160082210234, 5.8",
        {".csv", "line 9, column EI", "-5.995168961e+11", "must be > 0"});
  }
  SECTION("unsorted stations") {
    bad("unsorted", "", "", "16.0, 5348", "6.0, 5348", {".csv", "line 10, column z", "6", "sorted"});
  }
  SECTION("a station outside the tower") {
    bad("outside", "", "", "96.0, 1817", "100.0, 1817",
        {".csv", "line 20, column z", "100", "must equal tower.length = 96"});
  }
  SECTION("a short row") {
    bad("short-row", "", "", row9, "8.0, 5846.899769004967, 599516896148.7234",
        {".csv", "line 9", "3 cells", "one cell per column"});
  }
  SECTION("both a file and inline arrays") {
    bad("both", "interpolation = \"stepwise\"", "interpolation = \"stepwise\"\nz = [0.0, 96.0]", "", "",
        {"tower.sections.z", "either as tower.sections.file or as inline arrays, not both"});
  }
  SECTION("an unknown interpolation (an enum since the file is read)") {
    bad("interpolation", "interpolation = \"stepwise\"", "interpolation = \"cubic\"", "", "",
        {"tower.sections.interpolation", "\"cubic\"", "must be one of \"linear\", \"stepwise\""});
  }
  SECTION("an unknown basis") {
    bad("basis", "basis = \"elements\"", "basis = \"spline\"", "", "",
        {"discretisation.basis", "\"spline\"", "must be one of \"auto\", \"paper\", \"elements\""});
  }
}
