#include "geometry/TowerGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "core/Quadrature.hpp"
#include "core/ValueText.hpp"

namespace monotower {
namespace {

// Linear pieces of one radius column between consecutive distinct profile z.
PiecewiseQuadratic linear_spline(const std::vector<ProfilePoint>& prof, bool outer) {
  PiecewiseQuadratic f;
  for (std::size_t i = 1; i < prof.size(); ++i) {
    const auto &a = prof[i - 1], &b = prof[i];
    if (b.z == a.z) continue;  // a jump
    const double ra = outer ? a.outer_radius : a.inner_radius;
    const double rb = outer ? b.outer_radius : b.inner_radius;
    f.pieces().push_back({a.z, b.z, ra, (rb - ra) / (b.z - a.z), 0.0});
  }
  return f;
}

// C1 smoothing at the interior kinks (Appendix C): on [zk - eps, zk + eps] the two lines are
// replaced by the Hermite cubic matching value and slope at both ends (for two lines meeting at the
// midpoint it reduces to a parabola). Kinks at h1 and l2 (where the basis has curvature jumps) and
// at jumps are left alone.
void smooth(PiecewiseQuadratic& f, double eps, double h1, double l2, const std::string& label) {
  if (eps <= 0) return;
  auto& p = f.pieces();
  std::vector<PiecewiseQuadratic::Piece> out;
  for (std::size_t i = 0; i < p.size(); ++i) out.push_back(p[i]);
  for (std::size_t i = 1; i < out.size(); ++i) {
    auto& a = out[i - 1];
    auto& b = out[i];
    const double zk = b.za;
    if (a.zb != zk || a.c2 != 0 || b.c2 != 0) continue;
    if (zk == h1 || zk == l2) continue;
    const double ra = a.c0 + a.c1 * (zk - a.za), rb = b.c0;
    if (std::abs(ra - rb) > 1e-12 * (1 + std::abs(ra))) continue;  // a jump, not a kink
    if (std::abs(a.c1 - b.c1) < 1e-14) continue;                   // no kink
    if (eps >= zk - a.za || eps >= b.zb - zk)
      throw InputError(label, "tower.smoothing", std::to_string(eps),
                       "the smoothing interval around the kink at z = " + std::to_string(zk) +
                           " must fit inside its neighbouring linear pieces");
    const double z0 = zk - eps, z1 = zk + eps;
    const double v0 = a.c0 + a.c1 * (z0 - a.za), s0 = a.c1;
    const double v1 = b.c0 + b.c1 * (z1 - b.za), s1 = b.c1;
    // Hermite on [z0, z1] with these end values/slopes; for lines meeting at the middle c3 = 0.
    const double hh = z1 - z0;
    const double c2 = (3 * (v1 - v0) / hh - 2 * s0 - s1) / hh;
    PiecewiseQuadratic::Piece mid{z0, z1, v0, s0, c2};
    PiecewiseQuadratic::Piece left{a.za, z0, a.c0, a.c1, 0};
    PiecewiseQuadratic::Piece right{z1, b.zb, v1, s1, 0};
    out[i - 1] = left;
    out[i] = right;
    out.insert(out.begin() + static_cast<long>(i), mid);
    ++i;
  }
  p = out;
}
// The element ends of the "elements" basis (TowerGeometry::element_ends): merge, then cut.
std::vector<double> element_mesh(const std::vector<double>& breaks, double L, double max_length,
                                 std::string& note) {
  // 1. Merge: breakpoints within delta of the first of their cluster are one element end, at the middle of
  // the cluster (0 or L for a cluster at an end). Why not a short element: the bending stiffness of an
  // element of length h grows like E I / h^3, so the low modes, whose energy lies in the long elements,
  // keep only eps (L / h)^3 of relative accuracy in double precision, whatever the grading of the mesh
  // (measured on the IEA-15 tower with 3-mm ramps: T1 +0.3 %, with 1-cm ramps 2e-5). A cluster is a step
  // or a short ramp of the properties; with the end at its middle the second derivative of the elements
  // jumps where the ramp's does on average, an energy error of about (w / L) (jump of E I / E I)^2 / 12 for
  // a ramp of width w.
  const double delta = kStepMergeTolerance * L;
  std::vector<double> inside;
  for (double z : breaks)
    if (z > 0.0 && z < L) inside.push_back(z);
  std::vector<double> ends{0.0};
  int merged = 0;
  double widest = 0, widest_at = 0;
  for (std::size_t i = 0; i < inside.size();) {
    std::size_t j = i;
    while (j + 1 < inside.size() && inside[j + 1] - inside[i] < delta) ++j;
    const double lo = inside[i], hi = inside[j];
    double end = 0.5 * (lo + hi);
    if (lo < delta) end = 0.0;    // a cluster at the base
    if (L - hi < delta) end = L;  // at the top
    if (j > i || end == 0.0 || end == L) {
      merged += static_cast<int>(j - i) + (end == 0.0 || end == L ? 1 : 0);
      if (hi - lo >= widest) widest = hi - lo, widest_at = lo;
    }
    if (end > ends.back()) ends.push_back(end);
    i = j + 1;
  }
  if (ends.back() < L) ends.push_back(L);
  if (merged > 0)
    note = std::to_string(merged) + " breakpoint" + (merged > 1 ? "s" : "") + " closer than " +
           number_text(kStepMergeTolerance) + " L = " + number_text(delta, 4) +
           " m to a neighbour merged into one element end (a step; the widest cluster " +
           number_text(widest, 4) + " m at z = " + number_text(widest_at, 8) +
           " m); the properties between them are still integrated exactly";
  // 2. Cut to at most max_length (automatic: L / 10).
  const double hmax = max_length > 0 ? max_length : L / kAutomaticElementsPerLength;
  std::vector<double> cut{0.0};
  for (std::size_t i = 1; i < ends.size(); ++i) {
    const double a = ends[i - 1], b = ends[i];
    const int parts = std::max(1, static_cast<int>(std::ceil((b - a) / hmax - 1e-12)));
    for (int k = 1; k <= parts; ++k) cut.push_back(k == parts ? b : a + (b - a) * k / parts);
  }
  return cut;
}

}  // namespace

const PiecewiseQuadratic::Piece& PiecewiseQuadratic::piece(double z, Side side) const {
  // First piece with zb > z (Above) or zb >= z (Below); clamp at the ends.
  for (const auto& p : pieces_) {
    if (side == Side::Above ? (z < p.zb) : (z <= p.zb)) {
      if (z >= p.za || &p == &pieces_.front()) return p;
    }
  }
  return pieces_.back();
}

double PiecewiseQuadratic::value(double z, Side side) const {
  const auto& p = piece(z, side);
  const double s = z - p.za;
  return p.c0 + s * (p.c1 + s * p.c2);
}

double PiecewiseQuadratic::slope(double z, Side side) const {
  const auto& p = piece(z, side);
  return p.c1 + 2 * p.c2 * (z - p.za);
}

TowerGeometry::TowerGeometry(const Model& model) : model_(model) {
  const auto& t = model.tower;
  re_ = linear_spline(t.profile, true);
  ri_ = linear_spline(t.profile, false);
  smooth(re_, t.smoothing, t.shaft_bottom, t.caisson_height, model.source_file);
  smooth(ri_, t.smoothing, t.shaft_bottom, t.caisson_height, model.source_file);

  for (const auto* f : {&re_, &ri_})
    for (const auto& p : f->pieces()) {
      breaks_.push_back(p.za);
      breaks_.push_back(p.zb);
    }
  for (const auto& s : t.segments) {
    breaks_.push_back(s.z_from);
    breaks_.push_back(s.z_to);
  }
  for (const auto& pm : t.point_masses) breaks_.push_back(pm.z);
  for (double z : t.sections.z) breaks_.push_back(z);
  breaks_.push_back(t.shaft_bottom);
  breaks_.push_back(t.caisson_height);
  if (model.has_sea()) breaks_.push_back(model.environment.sea_depth);
  breaks_.push_back(t.inner_liquid_level);
  std::sort(breaks_.begin(), breaks_.end());
  breaks_.erase(
      std::unique(breaks_.begin(), breaks_.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }),
      breaks_.end());
  if (resolved_basis(model) == BasisKind::Elements) {
    element_ends_ = element_mesh(breaks_, t.length, model.discretisation.element_max_length, mesh_note_);
    // Every element end joins the breakpoints, so that every quadrature of every stage (structure,
    // hydrodynamics) splits where the basis' second derivative jumps (a Gauss piece across an element end
    // loses the spectral accuracy: measured 1e-5 on T1 at 30 m elements, README "Choosing the basis"); the
    // merged breakpoints stay, so the properties between a merged pair are still integrated exactly.
    std::vector<double> all = breaks_;
    all.insert(all.end(), element_ends_.begin(), element_ends_.end());
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    breaks_ = all;
  }

  const auto& d = model.discretisation;
  auto q = composite_gauss(0.0, t.length, breaks_, d.quadrature_points, d.quadrature_max_piece);
  beam_mass_ = q.integrate([&](double z) { return mass_per_length(z); }) + point_mass_above(0.0);
  if (model.has_liquid()) {
    auto ql = composite_gauss(t.shaft_bottom, t.inner_liquid_level, breaks_, d.quadrature_points,
                              d.quadrature_max_piece);
    liquid_mass_ = t.liquid_density * ql.integrate([&](double z) { return inner_area(z); });
  }
  mass_above_ = table_above(t.length, [&](double s) { return mass_per_length(s); });
  if (model.has_liquid())
    liquid_above_ = table_above(t.inner_liquid_level, [&](double s) { return inner_area(s); });
  if (model.has_sea())
    sea_above_ = table_above(model.environment.sea_depth, [&](double s) { return outer_area(s); });
}

std::vector<double> TowerGeometry::table_above(double top, const std::function<double(double)>& f) const {
  // from[j] = int over [breaks_[j], top] as composite_gauss(breaks_[j], top, breaks_) splits it: pieces
  // between the breakpoints inside (b_j + 1e-12, top - 1e-12), each subdivided as that function does.
  const auto& d = model_.discretisation;
  std::vector<double> from(breaks_.size(), 0.0);
  double above = 0.0, cut = top;  // the integral over [cut, top]
  for (std::size_t j = breaks_.size(); j-- > 0;) {
    const double b = breaks_[j];
    if (!(b < top - 1e-12)) continue;
    above += composite_gauss(b, cut, {}, d.quadrature_points, d.quadrature_max_piece).integrate(f);
    from[j] = above, cut = b;
  }
  return from;
}

double TowerGeometry::integral_above(const std::vector<double>& from, double top,
                                     const std::function<double(double)>& f, double z) const {
  if (!(top > z)) return 0.0;
  const auto& d = model_.discretisation;
  const auto j =
      static_cast<std::size_t>(std::upper_bound(breaks_.begin(), breaks_.end(), z + 1e-12) - breaks_.begin());
  if (j < breaks_.size() && breaks_[j] < top - 1e-12)
    return composite_gauss(z, breaks_[j], {}, d.quadrature_points, d.quadrature_max_piece).integrate(f) +
           from[j];
  return composite_gauss(z, top, {}, d.quadrature_points, d.quadrature_max_piece).integrate(f);
}

double TowerGeometry::density(double z) const {
  for (const auto& s : model_.tower.segments)
    if (z < s.z_to) return s.density;
  return model_.tower.segments.back().density;
}

double TowerGeometry::youngs_modulus(double z) const {
  for (const auto& s : model_.tower.segments)
    if (z < s.z_to) return s.youngs_modulus;
  return model_.tower.segments.back().youngs_modulus;
}

// Station values of one [tower.sections] column at z: linear between stations (a repeated z is a jump, the
// second row holds above it) or stepwise (station i holds on [z_i, z_{i+1})).
double TowerGeometry::table_value(const std::vector<double>& c, double z) const {
  const auto& s = model_.tower.sections;
  const auto& zs = s.z;
  std::size_t i = 0;  // the last station with zs[i] <= z, below the top one
  while (i + 2 < zs.size() && zs[i + 1] <= z) ++i;
  if (s.interpolation == SectionInterpolation::Stepwise) return c[i];
  const double h = zs[i + 1] - zs[i];
  if (h <= 0) return c[i + 1];
  const double x = std::min(std::max((z - zs[i]) / h, 0.0), 1.0);
  return c[i] + (c[i + 1] - c[i]) * x;
}

double TowerGeometry::mass_per_length(double z) const {
  if (model_.tower.sections.present) return table_value(model_.tower.sections.mass_per_length, z);
  return density(z) * beam_area(z);
}

double TowerGeometry::bending_stiffness(double z) const {
  if (model_.tower.sections.present) return table_value(model_.tower.sections.bending_stiffness, z);
  return youngs_modulus(z) * second_moment(z);
}

double TowerGeometry::rotary_inertia(double z) const {
  const auto& s = model_.tower.sections;
  if (s.present && !s.rotary_inertia.empty()) return table_value(s.rotary_inertia, z);
  const double re = outer_radius(z), ri = inner_radius(z);
  if (s.present) return mass_per_length(z) * 0.25 * (re * re + ri * ri);  // r_g^2 of the tube
  return density(z) * second_moment(z);
}

double TowerGeometry::point_mass_above(double z) const {
  double m = 0;
  for (const auto& p : model_.tower.point_masses)
    if (p.z >= z) m += p.mass;
  return m;
}

double TowerGeometry::beam_area(double z) const {
  const double re = outer_radius(z), ri = inner_radius(z);
  return kPi * (re * re - ri * ri);
}
double TowerGeometry::second_moment(double z) const {
  const double re = outer_radius(z), ri = inner_radius(z);
  return 0.25 * kPi * (re * re * re * re - ri * ri * ri * ri);
}
double TowerGeometry::inner_area(double z) const {
  const double ri = inner_radius(z);
  return kPi * ri * ri;
}
double TowerGeometry::outer_area(double z) const {
  const double re = outer_radius(z);
  return kPi * re * re;
}

// Effective axial compression at z (errata 2): the weight of everything above z (structure, top
// body, contained liquid) minus the buoyancy of the sea water displaced above z. By Archimedes on
// the part above a cut this equals the true wall force plus p_i S_i - p_e S_e, the quantity that
// governs the P-delta stiffness of a fluid-filled submerged column (effective tension).
double TowerGeometry::weight_above(double z) const {
  const auto& m = model_;
  const auto& t = m.tower;
  const double g = m.environment.gravity;
  double n = (m.top_body.mass + point_mass_above(z)) * g +
             g * integral_above(
                     mass_above_, t.length, [&](double s) { return mass_per_length(s); }, z);
  if (m.has_liquid() && z < t.inner_liquid_level) {
    const double a = std::max(z, t.shaft_bottom);
    n += g * t.liquid_density *
         integral_above(
             liquid_above_, t.inner_liquid_level, [&](double s) { return inner_area(s); }, a);
  }
  if (m.has_sea() && z < m.environment.sea_depth)
    n -= g * m.environment.water_density *
         integral_above(
             sea_above_, m.environment.sea_depth, [&](double s) { return outer_area(s); }, z);
  return n;
}

double TowerGeometry::axial_force(double z) const {
  const auto& m = model_;
  if (m.physics.axial_force == AxialForce::WeightAbove) return weight_above(z);
  // Eqs. (21)-(23) as printed: local section times the height above.
  const auto& t = m.tower;
  const double g = m.environment.gravity;
  double n = (m.top_body.mass + point_mass_above(z)) * g + mass_per_length(z) * g * (t.length - z);  // (21)
  if (m.has_liquid() && z >= t.shaft_bottom && z <= t.inner_liquid_level)
    n += t.liquid_density * inner_area(z) * g * (t.inner_liquid_level - z);  // (22)
  if (m.has_sea() && z <= m.environment.sea_depth)
    n -= m.environment.water_density * outer_area(z) * g * (m.environment.sea_depth - z);  // (23)
  return n;
}

}  // namespace monotower
