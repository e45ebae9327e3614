#pragma once
// Geometry stage: Model -> R_e(z), R_i(z) (linear spline with C1 smoothing at interior kinks,
// Appendix C), rho_b(z), E(z), the section properties S_b, I, S_i, S_e (section 2.1) and the
// effective axial force N(z) of eqs. (20)-(23). Pure functions of z; no basis, no hydrodynamics.
#include <functional>
#include <string>
#include <vector>

#include "model/Model.hpp"

namespace monotower {

/// Breakpoints closer than this times L are one element end (TowerGeometry::element_ends).
inline constexpr double kStepMergeTolerance = 1e-3;
/// element_max_length = 0: elements of at most L / kAutomaticElementsPerLength.
inline constexpr double kAutomaticElementsPerLength = 10.0;

/// Which one-sided limit to take at a jump (of R_e, R_i; e.g. R_e at l2, R_i at h1).
enum class Side { Below, Above };

/// A piecewise quadratic c0 + c1 (z - za) + c2 (z - za)^2 on consecutive pieces [za, zb].
class PiecewiseQuadratic {
 public:
  struct Piece {
    double za, zb, c0, c1, c2;
  };
  double value(double z, Side side = Side::Above) const;
  double slope(double z, Side side = Side::Above) const;
  const std::vector<Piece>& pieces() const { return pieces_; }
  std::vector<Piece>& pieces() { return pieces_; }

 private:
  const Piece& piece(double z, Side side) const;
  std::vector<Piece> pieces_;
};

class TowerGeometry {
 public:
  /// Throws InputError (naming tower.smoothing) when a smoothing interval overlaps a neighbour.
  explicit TowerGeometry(const Model& model);

  double outer_radius(double z, Side side = Side::Above) const { return re_.value(z, side); }  // R_e
  double inner_radius(double z, Side side = Side::Above) const { return ri_.value(z, side); }  // R_i
  double outer_slope(double z, Side side = Side::Above) const { return re_.slope(z, side); }   // R_e'
  double inner_slope(double z, Side side = Side::Above) const { return ri_.slope(z, side); }   // R_i'
  double density(double z) const;         // rho_b, kg/m^3 (segment above at a boundary)
  double youngs_modulus(double z) const;  // E, N/m^2
  double beam_area(double z) const;       // S_b = pi (R_e^2 - R_i^2)
  double second_moment(double z) const;   // I = pi/4 (R_e^4 - R_i^4)
  double inner_area(double z) const;      // S_i = pi R_i^2 (the shaft)
  double outer_area(double z) const;      // S_e = pi R_e^2
  /// The structural properties of the beam: the section table's when the model has one ([tower.sections],
  /// linear or stepwise between stations), else the tube's rho_b S_b, E I and rho_b I. Above a jump.
  double mass_per_length(double z) const;    // kg/m
  double bending_stiffness(double z) const;  // N m^2
  double rotary_inertia(double z) const;     // rho I per length, kg m (table without it: m (R_e^2 + R_i^2)/4)

  /// Effective axial compression N(z) = N_b + N_i + N_e, eqs. (20)-(23), with the variant of
  /// model.physics.axial_force ("weight-above" integrates what lies above z; "local-section" is (21)-(23)).
  double axial_force(double z) const;

  /// Every z in [0, L] where a property or its slope is not smooth (profile points, smoothing
  /// interval ends, segment ends, section stations, point masses, h1, l2, d, h1+h) and, with the
  /// "elements" basis, every element end: sorted and unique. Every quadrature of every stage splits here.
  const std::vector<double>& breakpoints() const { return breaks_; }
  /// The element ends z_0 = 0 < ... < z_E = L of the "elements" basis (empty for "paper"): the breakpoints,
  /// a cluster of them within kStepMergeTolerance L merged into one end at its middle (a step written as two
  /// stations 1 mm apart is one end: a 1-mm element between them would carry a stiffness (L / h)^3 times
  /// that of the long elements and take every digit of the low modes with it), then cut to at most
  /// element_max_length (automatic: L / 10) (README, "Choosing the basis").
  const std::vector<double>& element_ends() const { return element_ends_; }
  /// One line on the breakpoints merged into steps ("" when none was).
  const std::string& mesh_note() const { return mesh_note_; }

  /// Named radii of the paper: r1 = R_e(l2+), r2 = R_e(l2-) = R_e(0), r3 = R_e(d), R0 = R_i(h1+),
  /// r0 = R_i(h1 + h).
  double r1() const { return outer_radius(model_.tower.caisson_height, Side::Above); }
  double r2() const { return outer_radius(model_.tower.caisson_height, Side::Below); }
  double r3() const { return outer_radius(model_.environment.sea_depth); }
  double R0() const { return inner_radius(model_.tower.shaft_bottom, Side::Above); }
  double r0() const { return inner_radius(model_.tower.inner_liquid_level, Side::Below); }

  /// M_b, kg: the distributed mass int m dz plus the point masses of [[tower.point_mass]].
  double beam_mass() const { return beam_mass_; }
  double liquid_mass() const { return liquid_mass_; }  // M_l, kg
  /// The mass that heaves, eq. (40): M_p + M_b + M_l (+ the base support's mass of [soil] base_mass).
  double heave_mass() const {
    return model_.top_body.mass + beam_mass_ + liquid_mass_ + model_.soil.base.mass;
  }
  const Model& model() const { return model_; }

 private:
  double weight_above(double z) const;  // the "weight-above" N(z)
  /// int_z^top f over the composite rule of [z, top] split at the breakpoints (that of composite_gauss),
  /// from `from`, the integrals over [breaks_[j], top] tabled once: N(z) is asked at every node of the
  /// structural quadrature, and integrating from z each time made the assembly quadratic in the nodes.
  double integral_above(const std::vector<double>& from, double top, const std::function<double(double)>& f,
                        double z) const;
  std::vector<double> table_above(double top, const std::function<double(double)>& f) const;
  double point_mass_above(double z) const;  // sum of the point masses at heights >= z, kg
  double table_value(const std::vector<double>& column, double z) const;
  const Model& model_;
  PiecewiseQuadratic re_, ri_;
  std::vector<double> breaks_, element_ends_;
  std::string mesh_note_;
  std::vector<double> mass_above_, liquid_above_, sea_above_;  // integral_above's tables
  double beam_mass_ = 0.0, liquid_mass_ = 0.0;
};

}  // namespace monotower
