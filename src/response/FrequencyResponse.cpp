// The frequency-domain response to a unit regular wave (FrequencyResponse.hpp).
#include "response/FrequencyResponse.hpp"

#include <cmath>
#include <memory>
#include <string>

#include "basis/RigidTranslation.hpp"
#include "core/Errors.hpp"
#include "core/IndependentJobs.hpp"
#include "hydro/HydroDatabase.hpp"
#include "hydro/SectionHydro.hpp"
#include "loads/SectionLoads.hpp"
#include "structure/FoundationImpedance.hpp"

namespace monotower {
namespace {
using cd = std::complex<double>;
}  // namespace

FrequencyResponse frequency_response(const EigenAnalysis& an, const Eigen::VectorXd& omega,
                                     const ResponseOptions& options) {
  const Model& model = an.model();
  const bool ground = options.ground;  // issue 20: a unit ground acceleration instead of the wave
  if (!model.has_sea() && !ground)
    throw InputError(model.source_file, "environment.sea_depth", "0", "a wave response needs sea water");
  // A, B, X, A33, B33, X_3 of one radiation solve per frequency, from the model's database (the one owner
  // of the hydrodynamics: exact samples, kept, so a warm run reads them back from the cache).
  if (model.has_sea() && an.external().level() != HydroLevel::Trefftz)
    throw InputError("--external", "external", name_of(an.external().level(), kHydroLevelNames),
                     "the wave response needs \"trefftz\" (radiation damping and excitation)");
  const HydroDatabase* hydro_db = model.has_sea() ? &an.hydro() : nullptr;
  if (!ground) hydro_db->require_excitation(model.source_file, "rao excitation");
  for (int k = 0; k < omega.size(); ++k)
    if (!(omega(k) > 0.0) || !std::isfinite(omega(k)))
      throw InputError("rao", "omega", std::to_string(omega(k)), "must be finite and > 0 rad/s");
  for (double z : options.heights)
    if (!(z >= 0.0 && z <= an.basis().length()))
      throw InputError(model.source_file, "--height", std::to_string(z),
                       "must lie on the tower, 0 <= z <= L = " + std::to_string(an.basis().length()) + " m");
  const double L = an.basis().length();
  const BeamBasis& basis = an.basis();
  const StructuralMatrices& st = an.structure();
  const InternalLiquid& in = an.internal();
  const SloshingModes& sl = an.sloshing();
  const int Q = basis.size(), Qs = sl.count(), n = Q + Qs, N = static_cast<int>(omega.size());
  // Soil dashpots: the Veletsos-Verbic impedance's Im S(omega) / omega at each frequency (the frequency
  // domain takes the frequency-dependent foundation damping exactly; structure/FoundationImpedance).
  std::unique_ptr<FoundationImpedance> impedance;
  if (options.soil_dashpots && model.soil.base.present)
    throw InputError(
        model.source_file, "soil_dashpots", "true",
        "the Veletsos-Verbic dashpots need the half-space soil; soil.base_stiffness takes its damping "
        "from soil.base_damping (always applied)");
  if (options.soil_dashpots && !model.soil.rigid)
    impedance = std::make_unique<FoundationImpedance>(model.soil);

  // Output rows W(L), W(0), W'(0); the foundation dashpot matrix is c_x w0 w0^T + c_r r0 r0^T.
  Eigen::VectorXd tipr, d1, d2, w0, r0;
  basis.evaluate_all(L, tipr, d1, d2);
  basis.evaluate_all(0.0, w0, r0, d2);
  Eigen::VectorXd kappa(Qs);
  for (int k = 0; k < Qs; ++k) kappa(k) = sl.kappa(k);

  // Heave: the database holds A33, B33, X_3 on elastic soil only (a rigid soil has no heave freedom, and
  // the database solves no heave problem for it): X_3 is NaN there.
  const bool heave = !ground && hydro_db->has_heave();
  Eigen::VectorXd rigid;
  if (ground) {
    rigid = rigid_translation(basis, model.soil.rigid, model.source_file, "ground motion");
    for (double z : options.heights)
      if (z < lowest_dry_section(an.geometry()))
        throw InputError(model.source_file, "--height", std::to_string(z),
                         "under ground motion only dry heights (>= " +
                             std::to_string(lowest_dry_section(an.geometry())) + " m) have section loads");
  }
  const double heave_mass = an.geometry().heave_mass();
  const double kv = model.soil.heaves() ? an.heave_stiffness() : 0.0;

  // The basis holds xi_1 = 1 and xi_2 = z / L on elastic soil (BeamBasis.hpp): their rows are the global
  // force and moment balances.
  FrequencyResponse out;
  const bool balance_rows = !st.soil.rigid && Q >= 2 && basis.function(0).kind == BeamBasis::Kind::Constant &&
                            basis.function(1).kind == BeamBasis::Kind::Linear;
  // Under ground motion the soil reactions are what matters (any basis); their equilibrium twins need the rows.
  out.base_loads = balance_rows || (ground && !st.soil.rigid);
  out.omega = omega;
  out.excitation.omega = omega;
  out.excitation.horizontal.resize(N, Q);
  out.excitation.heave.resize(N);
  out.weights.resize(N, Q);
  out.sloshing.resize(N, Qs);
  out.bending_moment.resize(N, static_cast<int>(options.heights.size()));
  out.lowest_dry_section = lowest_dry_section(an.geometry());
  const cd nan(std::nan(""), std::nan(""));
  out.section_shear = Eigen::MatrixXcd::Constant(N, static_cast<int>(options.heights.size()), nan);
  out.section_moment = out.section_shear;
  // Wet heights (water or contained liquid above): the hydrodynamic rows of their test fields, solved per
  // frequency beside the basis (hydro/SectionHydro.hpp); wet_index[h] is the height's row there.
  std::vector<double> wet;
  std::vector<int> wet_index(options.heights.size(), -1);
  for (std::size_t h = 0; h < options.heights.size(); ++h)
    if (options.heights[h] < out.lowest_dry_section) {
      wet_index[h] = static_cast<int>(wet.size());
      wet.push_back(options.heights[h]);
    }
  std::unique_ptr<SectionHydro> section_hydro;
  if (!wet.empty())
    section_hydro = std::make_unique<SectionHydro>(an.geometry(), basis, TrefftzOptions::from_model(model),
                                                   sl, in.level, wet);
  for (Eigen::VectorXcd* v :
       {&out.tip, &out.tip_acceleration, &out.wall_elevation, &out.heave, &out.base_shear,
        &out.overturning_moment, &out.base_shear_equilibrium, &out.overturning_moment_equilibrium})
    *v = Eigen::VectorXcd::Zero(N);

  // The frequencies are independent: two threads (core/IndependentJobs.hpp), each writing its own rows.
  run_independent(N, [&](int k) {
    const double w = omega(k), w2 = w * w;
    const Eigen::Vector3d dashpots = impedance ? impedance->dashpots_at(w) : Eigen::Vector3d::Zero().eval();
    const BaseMatrix& cb = st.soil.damping;  // [soil] base_damping (zero on the half-space)
    const Eigen::MatrixXd Csoil = (dashpots[0] + cb.a11) * w0 * w0.transpose() +
                                  (dashpots[1] + cb.a55) * r0 * r0.transpose() +
                                  cb.a15 * (w0 * r0.transpose() + r0 * w0.transpose());
    HydroSample r;  // A, B and the Haskind X of one solve (exact read); in air (ground motion only) none
    if (hydro_db) {
      r = hydro_db->sample(w);
    } else {
      r.A = r.B = Eigen::MatrixXd::Zero(Q, Q);
      r.X = Eigen::VectorXcd::Zero(Q);
    }
    // What the database does not hold: the rows of the section test fields at wet heights (SectionHydro).
    const SectionHydroRows wet_rows = section_hydro ? section_hydro->rows(w) : SectionHydroRows{};
    const Eigen::MatrixXd MB = st.mass + in.added_mass + r.A;
    // The wave's X, or the ground's effective load on the relative motion (ResponseOptions::ground).
    const Eigen::VectorXcd X =
        ground ? Eigen::VectorXcd(-(MB.cast<cd>() + cd(0, 1 / w) * r.B.cast<cd>()) * rigid) : r.X;
    Eigen::MatrixXcd S(n, n);
    S.topLeftCorner(Q, Q).real() = st.stiffness - w2 * MB;
    S.topLeftCorner(Q, Q).imag() = -w * (r.B + Csoil);
    if (Qs > 0) {
      S.topRightCorner(Q, Qs) = (-w2 * in.coupling.transpose()).cast<cd>();
      S.bottomLeftCorner(Qs, Q) = (-w2 * in.coupling).cast<cd>();
      S.bottomRightCorner(Qs, Qs) =
          (sl.stiffness_diagonal() - w2 * sl.mass_diagonal()).asDiagonal().toDenseMatrix().cast<cd>();
    }
    Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(n);
    rhs.head(Q) = X;
    if (ground && Qs > 0) rhs.tail(Qs) = (-in.coupling * rigid).cast<cd>();
    const Eigen::VectorXcd x = S.partialPivLu().solve(rhs);
    const Eigen::VectorXcd b = x.head(Q), beta = x.tail(Qs);
    out.excitation.horizontal.row(k) = X.transpose();
    out.weights.row(k) = b.transpose();
    out.sloshing.row(k) = beta.transpose();
    out.tip(k) = tipr.cast<cd>().dot(b);
    out.tip_acceleration(k) = -w2 * out.tip(k);
    for (std::size_t h = 0; h < options.heights.size(); ++h) {
      const double z = options.heights[h];
      out.bending_moment(k, static_cast<int>(h)) = bending_moment(an.geometry(), basis, b, z);
      SectionLoad load;
      if (wet_index[h] < 0) {
        // Under ground motion the inertia above acts on b_abs = b + r u_g, u_g = -1 / omega^2 (a rigid
        // translation has no slope: the gravity terms are unchanged).
        load = section_load_above(an.geometry(), basis,
                                  ground ? Eigen::VectorXcd(b - rigid.cast<cd>() / w2) : b, w, z);
      } else {
        const int i = wet_index[h];
        WetSectionRows rows;
        rows.shear_impedance =
            wet_rows.shear_impedance.row(i) + section_hydro->shear_internal().row(i).cast<cd>();
        rows.moment_impedance =
            wet_rows.moment_impedance.row(i) + section_hydro->moment_internal().row(i).cast<cd>();
        rows.shear_excitation = wet_rows.shear_excitation(i);
        rows.moment_excitation = wet_rows.moment_excitation(i);
        rows.shear_coupling = section_hydro->shear_coupling().row(i);
        rows.moment_coupling = section_hydro->moment_coupling().row(i);
        load = wet_section_load_above(an.geometry(), basis, b, beta, w, z, rows);
      }
      out.section_shear(k, static_cast<int>(h)) = load.shear;
      out.section_moment(k, static_cast<int>(h)) = load.moment;
    }
    out.wall_elevation(k) = kappa.cast<cd>().dot(beta);  // f_k(r0) = 1 (SloshingModes.hpp)

    out.excitation.heave(k) = heave ? r.x3 : nan;
    if (heave) out.heave(k) = r.x3 / cd(kv - w2 * (heave_mass + r.a33), -w * (r.b33 + dashpots[2]));

    if (out.base_loads) {
      const BaseReaction br = base_reaction(basis, st.soil, dashpots, b, w);
      out.base_shear(k) = br.shear;
      out.overturning_moment(k) = br.moment;
      // every other load on the rigid translation and the rigid rotation about O
      Eigen::VectorXcd others =
          X + w2 * (MB.cast<cd>() * b) + cd(0.0, w) * (r.B.cast<cd>() * b) - st.geometric.cast<cd>() * b;
      if (Qs > 0) others += w2 * (in.coupling.transpose().cast<cd>() * beta);
      out.base_shear_equilibrium(k) = balance_rows ? others(0) : nan;
      out.overturning_moment_equilibrium(k) = balance_rows ? L * others(1) : nan;
    }
  });
  return out;
}

}  // namespace monotower
