// `monotower import bmodes FILE --length L ... -o MODEL.toml` and
// `monotower import elastodyn TOWERFILE [--main MAINFILE] [--length L] ... -o MODEL.toml`: a tower of the
// wind-energy tools as a monotower model file (model/TowerImport.hpp; README gives the conventions).
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/Commands.hpp"
#include "cli/ModelOptions.hpp"
#include "model/ModelFile.hpp"
#include "model/TowerImport.hpp"
#include "output/TextFile.hpp"

namespace monotower {
namespace {

struct ImportArgs {
  std::string file, output, sections_file;
  double radius = 3.0;
  BmodesOptions bmodes;
  ElastodynOptions elastodyn;
};

int finish(const ImportedTower& t, const ImportArgs& a) {
  const std::string text = imported_model_toml(t, a.radius);
  // The file written is a valid model (its own checks); a value outside its usual range (a deck in other
  // units than SI) is named now, once.
  print_warnings(load_model_text(text, a.output));
  if (!a.sections_file.empty()) {
    // The model refers to the CSV by its path relative to the model file's folder (how it is read back).
    namespace fs = std::filesystem;
    const fs::path folder = fs::absolute(a.output).lexically_normal().parent_path();
    const fs::path csv = fs::absolute(a.sections_file).lexically_normal();
    const fs::path rel = csv.lexically_relative(folder);
    const std::string relative = (rel.empty() ? csv : rel).generic_string();
    write_text_atomically(a.sections_file, imported_sections_csv(t), "--sections-file");
    write_text_atomically(a.output, imported_model_toml(t, a.radius, relative), "-o");
    load_model(a.output);  // and reads back as the same model
    std::cout << "wrote " << a.sections_file << " (the section table) and ";
  } else {
    write_text_atomically(a.output, text, "-o");
  }
  std::cout << (a.sections_file.empty() ? "wrote " : "") << a.output << ": " << t.z.size()
            << " stations over " << t.length << " m, top mass " << t.top_mass << " kg\n";
  return 0;
}

}  // namespace

void register_import(CLI::App& app, std::vector<CommandRunner>& runners) {
  CLI::App* cmd = app.add_subcommand("import", "a tower of BModes or OpenFAST ElastoDyn as a model file");
  cmd->require_subcommand(1);
  {
    auto a = std::make_shared<ImportArgs>();
    CLI::App* b = cmd->add_subcommand("bmodes", "a BModes section-property file (tower)");
    b->add_option("FILE", a->file, "BModes section-property file")->required();
    b->add_option("-o,--output", a->output, "the model file to write (TOML)")->required();
    b->add_option("--length", a->bmodes.length, "flexible tower length, m (BModes: radius - hub_rad)")
        ->required();
    b->add_option("--direction", a->bmodes.direction, "flap (default) or edge properties");
    b->add_option("--top-mass", a->bmodes.top_mass, "tower-top mass, kg (BModes tip_mass)");
    b->add_option("--top-cg", a->bmodes.top_cg, "its centre of gravity above the top, m (BModes cm_axial)");
    b->add_option("--top-inertia", a->bmodes.top_inertia, "its inertia about the tower-top point, kg m^2");
    b->add_option("--radius", a->radius, "outer radius of the nominal tube profile, m (default 3)");
    b->add_option("--sections-file", a->sections_file,
                  "write the section table to this CSV, referred to by the model");
    runners.push_back({b, [a] { return finish(import_bmodes(a->file, a->bmodes), *a); }});
  }
  {
    auto a = std::make_shared<ImportArgs>();
    CLI::App* e = cmd->add_subcommand("elastodyn", "an OpenFAST ElastoDyn tower file");
    e->add_option("TOWERFILE", a->file, "ElastoDyn tower input file")->required();
    e->add_option("-o,--output", a->output, "the model file to write (TOML)")->required();
    e->add_option("--main", a->elastodyn.main_file, "ElastoDyn main input: TowerHt - TowerBsHt, top masses");
    e->add_option("--length", a->elastodyn.length, "flexible tower length, m (without --main)");
    e->add_option("--direction", a->elastodyn.direction, "fa (fore-aft, default) or ss (side-to-side)");
    e->add_option("--rotor-mass", a->elastodyn.rotor_mass, "blade mass added at the hub, kg (default 0)");
    e->add_option("--radius", a->radius, "outer radius of the nominal tube profile, m (default 3)");
    e->add_option("--sections-file", a->sections_file,
                  "write the section table to this CSV, referred to by the model");
    runners.push_back({e, [a] { return finish(import_elastodyn(a->file, a->elastodyn), *a); }});
  }
}

}  // namespace monotower
