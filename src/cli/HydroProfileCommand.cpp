// `monotower hydro-profile MODEL --period T [-o FILE.csv]`: strip theory against the Trefftz solution along
// the tower (figures 4 and 5 of the paper): for W = xi_1, xi_2 and the first xi^(1)_k of set (59) (or the
// basis functions named by --function), the two sides of (70), -psi_W(R_e(z), z) against R_e(z) W(z), and
// the sectional hydrodynamic loads per unit length they imply, (68) against (69):
//   added-mass density  a(z) = pi rho_w R_e (-psi_W)      (Trefftz),  pi rho_w R_e^2 W  (strip), kg/m,
//   damping density     b(z) = pi rho_w omega R_e psibar_W (Trefftz), 0 (strip),           kg/(m s),
// i.e. the horizontal force per unit length per unit generalised acceleration (velocity) of the basis
// weight (m). The roof term of (56b) is a concentrated moment at z = l2, not a density: it is left out, and
// l2 appears twice (the caisson wall below, the tower wall above).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "basis/BeamBasis.hpp"
#include "cli/Commands.hpp"
#include "cli/ModelOptions.hpp"
#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "geometry/TowerGeometry.hpp"
#include "hydro/ExternalTrefftz.hpp"
#include "model/ModelFile.hpp"
#include "output/TextFile.hpp"

namespace monotower {
namespace {

struct ProfileArgs {
  std::string path;
  std::vector<std::string> sets;
  double period = 0;
  std::string output = "output/hydro-profile.csv";
  std::vector<int> functions;  // 1-based basis indices; empty: xi_1, xi_2 and the first of set (59)
  int points = 200;
  std::string variant;  // empty: the default of TrefftzOptions
};

// xi_1, xi_2 (elastic soil) and the first function of set (59): the curves of figures 4a, 4b and 5a.
std::vector<int> default_functions(const BeamBasis& basis) {
  std::vector<int> f;
  for (int i = 0; i < basis.size(); ++i) {
    const auto kind = basis.function(i).kind;
    if (kind == BeamBasis::Kind::Constant || kind == BeamBasis::Kind::Linear) f.push_back(i);
    if (kind == BeamBasis::Kind::Set59) {
      f.push_back(i);
      break;
    }
  }
  // "elements" basis: the first three functions (the lowest node's value and slope, then the next)
  if (f.empty())
    for (int i = 0; i < std::min(3, basis.size()); ++i) f.push_back(i);
  return f;
}

int hydro_profile(const ProfileArgs& a, const Model& model);

int run_hydro_profile(const ProfileArgs& a) {
  if (!(a.period > 0))
    throw InputError("--period", "period", fmt::format("{}", a.period), "must be > 0 s (inf: rigid lid)");
  std::vector<Override> overrides;
  for (const auto& s : a.sets) overrides.push_back(parse_override(s));
  Model model = load_model(a.path, overrides);
  print_warnings(model);
  return naming_suspects([&] { return hydro_profile(a, model); }, [&] { return suspect_inputs(model); });
}

int hydro_profile(const ProfileArgs& a, const Model& model) {
  if (!model.has_sea())
    throw InputError(a.path, "environment.sea_depth", "0", "hydro-profile needs sea water (d > 0)");
  const TowerGeometry geometry(model);
  const BeamBasis basis(model);
  TrefftzOptions options = TrefftzOptions::from_model(model);
  if (!a.variant.empty()) options.variant = a.variant;
  const TrefftzExternal external(geometry, basis, options);

  std::vector<int> functions;
  for (int f : a.functions) {
    if (f < 1 || f > basis.size())
      throw InputError("--function", "function", std::to_string(f),
                       "must be a basis index in 1.." + std::to_string(basis.size()));
    functions.push_back(f - 1);
  }
  if (functions.empty()) functions = default_functions(basis);

  const double omega = std::isinf(a.period) ? 0.0 : 2 * kPi / a.period;
  const double rho = model.environment.water_density;
  std::vector<HydroProfile> curves;
  for (int f : functions) curves.push_back(external.hydro_profile(f, omega, a.points));

  std::ostringstream csv;
  csv << "z [m],R_e [m]";
  for (int f : functions) {
    const std::string p = fmt::format("xi{}", f + 1);
    csv << fmt::format(",{0} [1],{0} strip -psi [m],{0} trefftz -psi [m],{0} trefftz -psibar [m]", p)
        << fmt::format(",{0} strip added mass [kg/m],{0} trefftz added mass [kg/m]", p)
        << fmt::format(",{0} trefftz damping [kg/(m s)]", p);
  }
  csv << "\n";
  const auto& z = curves.front().z;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double R = curves.front().radius[i];
    csv << fmt::format("{:.10g},{:.10g}", z[i], R);
    for (const auto& c : curves) {
      const double xi = R > 0 ? c.strip[i] / R : 0.0;
      csv << fmt::format(",{:.10g},{:.10g},{:.10g},{:.10g}", xi, c.strip[i], c.trefftz[i],
                         c.damping_component[i])
          << fmt::format(",{:.10g},{:.10g}", kPi * rho * R * c.strip[i], kPi * rho * R * c.trefftz[i])
          // b = pi rho omega R psibar, and damping_component = -psibar
          << fmt::format(",{:.10g}", -kPi * rho * omega * R * c.damping_component[i]);
    }
    csv << "\n";
  }
  write_text_atomically(a.output, csv.str(), "-o");
  std::string names;
  for (int f : functions)
    names += fmt::format("{}xi{} ({})", names.empty() ? "" : ", ", f + 1, basis.label(f));
  std::cout << fmt::format("wrote {} ({} heights, T = {} s, omega = {:.6g} rad/s, variant {}; {})\n",
                           a.output, z.size(), a.period, omega, options.variant, names);
  return 0;
}

}  // namespace

void register_hydro_profile(CLI::App& app, std::vector<CommandRunner>& runners) {
  auto args = std::make_shared<ProfileArgs>();
  CLI::App* cmd = app.add_subcommand(
      "hydro-profile", "strip theory against Trefftz along the tower, eq. (70), figures 4-5 (CSV)");
  cmd->add_option("model", args->path, "model file (TOML), e.g. models/draugen.toml")->required();
  cmd->add_option("--set", args->sets, "override a model key (repeatable)");
  cmd->add_option("--period", args->period, "trial period T, s (inf: the rigid-lid limit)")->required();
  cmd->add_option("-o,--output", args->output, "CSV file, relative to the working directory")
      ->capture_default_str();
  cmd->add_option("--function", args->functions,
                  "basis function, 1-based (repeatable; default xi_1, xi_2 and the first of set (59))");
  cmd->add_option("--points", args->points, "uniform heights in (0, d) (l2 is added from both sides)")
      ->check(CLI::Range(2, 100000))
      ->capture_default_str();
  cmd->add_option("--variant", args->variant, "Trefftz variant: outgoing | paper | matched");
  runners.push_back({cmd, [args] { return run_hydro_profile(*args); }});
}

}  // namespace monotower
