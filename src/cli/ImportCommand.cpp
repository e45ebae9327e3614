// `monotower import bmodes MAIN.bmi|SECTIONS.dat [--length L] ... -o MODEL.toml` and
// `monotower import elastodyn TOWERFILE [--main MAINFILE] [--length L] ... -o MODEL.toml`: a tower of the
// wind-energy tools as a monotower model file (model/TowerImport.hpp; README gives the conventions).
// --direction both writes MODEL-fa.toml and MODEL-ss.toml (and the sections files likewise).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/Commands.hpp"
#include "cli/ModelOptions.hpp"
#include "eigen/EigenAnalysis.hpp"
#include "model/ModelFile.hpp"
#include "model/TowerImport.hpp"
#include "output/TextFile.hpp"

namespace monotower {
namespace {

struct ImportArgs {
  std::string file, output, sections_file, direction = "fa";
  double radius = 3.0;
  BmodesOptions bmodes;
  ElastodynOptions elastodyn;
};

// path with "-fa"/"-ss" before its extension (--direction both).
std::string suffixed(const std::string& path, const std::string& tag) {
  if (path.empty()) return path;
  namespace fs = std::filesystem;
  const fs::path p(path);
  return (p.parent_path() / (p.stem().string() + "-" + tag + p.extension().string())).string();
}

double first_frequency(const Model& m) {
  EigenAnalysis an(m, AnalysisOptions{});
  return an.structural_modes(1).front().omega / (2 * 3.14159265358979323846);
}

void write_one(const ImportedTower& t, const ImportArgs& a, const std::string& output,
               const std::string& sections_file, bool bmodes) {
  for (const auto& w : t.warnings) std::cerr << "warning: " << w << "\n";
  const std::string text = imported_model_toml(t, a.radius);
  // The file written is a valid model (its own checks); a value outside its usual range (a deck in other
  // units than SI) is named now, once.
  const Model model = load_model_text(text, output);
  print_warnings(model);
  if (!sections_file.empty()) {
    // The model refers to the CSV by its path relative to the model file's folder (how it is read back).
    namespace fs = std::filesystem;
    const fs::path folder = fs::absolute(output).lexically_normal().parent_path();
    const fs::path csv = fs::absolute(sections_file).lexically_normal();
    const fs::path rel = csv.lexically_relative(folder);
    const std::string relative = (rel.empty() ? csv : rel).generic_string();
    write_text_atomically(sections_file, imported_sections_csv(t), "--sections-file");
    write_text_atomically(output, imported_model_toml(t, a.radius, relative), "-o");
    load_model(output);  // and reads back as the same model
    std::cout << "wrote " << sections_file << " (the section table) and ";
  } else {
    write_text_atomically(output, text, "-o");
  }
  std::cout << (sections_file.empty() ? "wrote " : "") << output << ": " << t.direction << ", " << t.z.size()
            << " stations over " << t.length << " m, top mass " << t.top_mass << " kg, gravity " << t.gravity
            << " m/s^2\n";
  if (bmodes && t.gravity > 0) {
    // BModes v3.00 computes towers without gravity (Grav = 0): say how much the written gravity moves f1.
    const Model dry = load_model_text(text, output, {{"environment.gravity", "0"}});
    const double f = first_frequency(model), f0 = first_frequency(dry);
    std::cout << fmt::format(
        "BModes computes without gravity: f1 = {:.6g} Hz with g = {} m/s^2, {:.6g} Hz "
        "without ({:+.3f} %); --gravity 0 reproduces BModes\n",
        f, t.gravity, f0, 100 * (f / f0 - 1));
  }
}

template <class Options, class Import>
int finish(ImportArgs& a, Options& options, Import import, bool bmodes) {
  const bool both = a.direction == "both";
  for (const std::string dir : {"fa", "ss"}) {
    if (!both && import_direction(a.file, a.direction, bmodes) != dir) continue;
    options.direction = dir;
    const ImportedTower t = import(a.file, options);
    write_one(t, a, both ? suffixed(a.output, dir) : a.output,
              both ? suffixed(a.sections_file, dir) : a.sections_file, bmodes);
  }
  return 0;
}

}  // namespace

void register_import(CLI::App& app, std::vector<CommandRunner>& runners) {
  CLI::App* cmd = app.add_subcommand("import", "a tower of BModes or OpenFAST ElastoDyn as a model file");
  cmd->require_subcommand(1);
  {
    auto a = std::make_shared<ImportArgs>();
    CLI::App* b =
        cmd->add_subcommand("bmodes", "a BModes tower: its main input file or a section-property file");
    b->add_option("FILE", a->file, "BModes main input file (.bmi) or section-property file")->required();
    b->add_option("-o,--output", a->output, "the model file to write (TOML)")->required();
    b->add_option("--length", a->bmodes.length,
                  "flexible tower length, m: required with a section file (BModes: radius - hub_rad)");
    b->add_option("--direction", a->direction, "fa (fore-aft, default), ss (side-side) or both");
    b->add_option("--top-mass", a->bmodes.top_mass, "section file only: tower-top mass, kg");
    b->add_option("--top-cg", a->bmodes.top_cg, "section file only: its c.m. above the top, m");
    b->add_option("--top-inertia", a->bmodes.top_inertia,
                  "section file only: its inertia about the tower-top point, kg m^2");
    b->add_option("--gravity", a->bmodes.gravity, "gravity written to the model, m/s^2 (default 9.80665)");
    b->add_option("--tip-reading", a->bmodes.tip_reading,
                  "file (default): cm_loc, cm_axial as labelled; bmodes-v3: as BModes v3.00 reads them");
    b->add_option("--radius", a->radius, "outer radius of the nominal tube profile, m (default 3)");
    b->add_option("--sections-file", a->sections_file,
                  "write the section table to this CSV, referred to by the model");
    runners.push_back({b, [a] { return finish(*a, a->bmodes, import_bmodes, true); }});
  }
  {
    auto a = std::make_shared<ImportArgs>();
    CLI::App* e = cmd->add_subcommand("elastodyn", "an OpenFAST ElastoDyn tower file (and its main file)");
    e->add_option("TOWERFILE", a->file, "ElastoDyn tower input file")->required();
    e->add_option("-o,--output", a->output, "the model file to write (TOML)")->required();
    e->add_option("--main", a->elastodyn.main_file,
                  "ElastoDyn main input: TowerHt - TowerBsHt, the rotor-nacelle assembly, Gravity");
    e->add_option("--length", a->elastodyn.length, "flexible tower length, m (without --main)");
    e->add_option("--direction", a->direction, "fa (fore-aft, default), ss (side-side) or both");
    e->add_option(
        "--rotor", a->elastodyn.rotor,
        "locked (default): the rotor's inertia about the shaft counts in side-side; free: left out");
    e->add_option("--rotor-mass", a->elastodyn.rotor_mass,
                  "without --main only: a mass at the tower top, kg (default 0)");
    e->add_option("--gravity", a->elastodyn.gravity, "m/s^2 (default: the main file's Gravity)");
    e->add_option("--radius", a->radius, "outer radius of the nominal tube profile, m (default 3)");
    e->add_option("--sections-file", a->sections_file,
                  "write the section table to this CSV, referred to by the model");
    runners.push_back({e, [a] { return finish(*a, a->elastodyn, import_elastodyn, false); }});
  }
}

}  // namespace monotower
