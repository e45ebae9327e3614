// Section loads of the structural eigenmodes (ModeLoads.hpp).
#include "response/ModeLoads.hpp"

#include <algorithm>
#include <memory>
#include <string>

#include "core/Errors.hpp"
#include "hydro/SectionHydro.hpp"
#include "loads/SectionLoads.hpp"

namespace monotower {
namespace {
using cd = std::complex<double>;
}  // namespace

ModeLoads mode_loads(const EigenAnalysis& an, const std::vector<Mode>& modes,
                     const std::vector<double>& heights) {
  const Model& model = an.model();
  const BeamBasis& basis = an.basis();
  const double L = basis.length();
  for (double z : heights)
    if (!(z >= 0.0 && z <= L))
      throw InputError(model.source_file, "--height", std::to_string(z),
                       "must lie on the tower, 0 <= z <= L = " + std::to_string(L) + " m");
  const int nm = static_cast<int>(modes.size()), H = static_cast<int>(heights.size());
  ModeLoads out;
  out.heights = heights;
  out.base_loads = !an.structure().soil.rigid;
  out.base_shear = out.overturning_moment = Eigen::VectorXd::Zero(nm);
  out.section_shear = out.section_moment = out.bending_moment = Eigen::MatrixXd::Zero(nm, H);
  const double dry = lowest_dry_section(an.geometry());
  std::vector<double> wet;
  std::vector<int> wet_index(heights.size(), -1);
  for (std::size_t h = 0; h < heights.size(); ++h)
    if (heights[h] < dry) {
      wet_index[h] = static_cast<int>(wet.size());
      wet.push_back(heights[h]);
    }
  const bool sea_above = model.has_sea() && !wet.empty() &&
                         *std::min_element(wet.begin(), wet.end()) < model.environment.sea_depth;
  if (sea_above && an.external().level() != HydroLevel::Trefftz)
    throw InputError("--external", "external", name_of(an.external().level(), kHydroLevelNames),
                     "section loads below the sea surface need \"trefftz\" (the rows of the section test "
                     "fields come from the Trefftz radiation solve)");
  std::unique_ptr<SectionHydro> hydro;
  if (!wet.empty())
    hydro = std::make_unique<SectionHydro>(an.geometry(), basis, TrefftzOptions::from_model(model),
                                           an.sloshing(), an.internal().level, wet);
  for (int k = 0; k < nm; ++k) {
    const Mode& md = modes[static_cast<std::size_t>(k)];
    const Eigen::VectorXcd b = md.weights.cast<cd>();
    const Eigen::VectorXcd beta = md.sloshing.cast<cd>();  // empty for (57), the sloshing part of (58)
    const double sigma = md.omega;
    if (out.base_loads) {
      const BaseReaction r = base_reaction(basis, an.structure().soil, Eigen::Vector3d::Zero(), b, sigma);
      out.base_shear(k) = r.shear.real();
      out.overturning_moment(k) = r.moment.real();
    }
    // A(sigma) of the test fields: the real part of the radiation impedance rows (no damping in (57)).
    const SectionHydroRows rows = hydro && sea_above ? hydro->rows(sigma) : SectionHydroRows{};
    for (int h = 0; h < H; ++h) {
      const double z = heights[static_cast<std::size_t>(h)];
      out.bending_moment(k, h) = bending_moment(an.geometry(), basis, b, z).real();
      SectionLoad load;
      const int i = wet_index[static_cast<std::size_t>(h)];
      if (i < 0) {
        load = section_load_above(an.geometry(), basis, b, sigma, z);
      } else {
        WetSectionRows w;
        w.shear_impedance = hydro->shear_internal().row(i).cast<cd>();
        w.moment_impedance = hydro->moment_internal().row(i).cast<cd>();
        if (rows.shear_impedance.rows() > 0) {
          w.shear_impedance += rows.shear_impedance.row(i).real().cast<cd>();
          w.moment_impedance += rows.moment_impedance.row(i).real().cast<cd>();
        }
        w.shear_coupling = hydro->shear_coupling().row(i);
        w.moment_coupling = hydro->moment_coupling().row(i);
        load = wet_section_load_above(an.geometry(), basis, b, beta, sigma, z, w);
      }
      out.section_shear(k, h) = load.shear.real();
      out.section_moment(k, h) = load.moment.real();
    }
  }
  return out;
}

}  // namespace monotower
