#include "model/RotorNacelle.hpp"

#include <algorithm>
#include <cmath>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "core/ValueText.hpp"
#include "model/DeckText.hpp"

namespace monotower {
namespace {

// A point mass m at p: m (|p|^2 1 - p p^T) about the origin.
Eigen::Matrix3d point_inertia(double m, const Eigen::Vector3d& p) {
  return m * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
}

double linear_in(const std::vector<double>& x, const std::vector<double>& y, double v) {
  if (v <= x.front()) return y.front();
  if (v >= x.back()) return y.back();
  const auto k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), v) - x.begin());
  const double t = (v - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + t * (y[k] - y[k - 1]);
}

}  // namespace

BladeMass elastodyn_blade(const std::string& file, double hub_radius, double tip_radius, int nodes,
                          double tip_mass) {
  const Deck d(file);
  if (d.has("NTwInpSt") || d.has("TowerHt"))
    throw InputError(file, "NBlInpSt", "(missing)",
                     std::string("this is an ElastoDyn ") + (d.has("TowerHt") ? "main" : "tower") +
                         " file where a blade file (NBlInpSt, DISTRIBUTED BLADE PROPERTIES) is expected");
  const double n = d.number("NBlInpSt", true);
  if (n < 2 || n != std::floor(n) || n > 1e6)
    throw InputError(file, Deck::line_key(d.find("NBlInpSt")->line) + " NBlInpSt", d.find("NBlInpSt")->text,
                     "must be an integer >= 2");
  const double adjust = d.non_negative("AdjBlMs", false, 1.0);
  const std::size_t head = d.find_line("DISTRIBUTED BLADE PROPERTIES");
  if (head == d.lines().size())
    throw InputError(file, "DISTRIBUTED BLADE PROPERTIES", "(missing)",
                     "the table section line, two header lines and NBlInpSt rows must follow");
  std::vector<double> fraction, density;
  for (std::size_t i = head + 3; fraction.size() < static_cast<std::size_t>(n); ++i) {
    const auto c = d.row(i, 4, "a blade row: BlFract PitchAxis StrcTwst BMassDen ...");
    if (!fraction.empty() && c[0] < fraction.back())
      throw InputError(file, Deck::line_key(i), number_text(c[0]), "BlFract must not decrease");
    if (c[3] < 0) throw InputError(file, Deck::line_key(i), number_text(c[3]), "BMassDen must be >= 0");
    fraction.push_back(c[0]);
    density.push_back(adjust * c[3]);
  }
  if (std::abs(fraction.front()) > 1e-9 || std::abs(fraction.back() - 1) > 1e-6)
    throw InputError(file, "BlFract", number_text(fraction.front()) + " .. " + number_text(fraction.back()),
                     "must run from 0 (root) to 1 (tip)");
  BladeMass b;
  const double span = tip_radius - hub_radius, dr = span / nodes;
  for (int i = 0; i < nodes; ++i) {
    const double r = (i + 0.5) * dr;  // ElastoDyn's RNodes: element mid-points from the root
    b.r.push_back(r);
    b.m.push_back(linear_in(fraction, density, r / span) * dr);
  }
  b.r.push_back(span);
  b.m.push_back(tip_mass);
  for (std::size_t i = 0; i < b.r.size(); ++i) {
    b.mass += b.m[i];
    b.first_moment += b.m[i] * b.r[i];
    b.second_moment += b.m[i] * b.r[i] * b.r[i];
  }
  return b;
}

RigidBody elastodyn_rotor_nacelle(const std::string& f) {
  const Deck d(f);
  if (d.has("NTwInpSt") || d.has("NBlInpSt"))
    throw InputError(f, "TowerHt", "(missing)",
                     std::string("this is an ElastoDyn ") + (d.has("NTwInpSt") ? "tower" : "blade") +
                         " file where the main file (TowerHt, BldFile(1), ...) is expected for --main");
  const double deg = kPi / 180.0;
  const double blades = d.number("NumBl", true);
  if (blades != 2 && blades != 3)
    throw InputError(f, Deck::line_key(d.find("NumBl")->line) + " NumBl", d.find("NumBl")->text,
                     "must be 2 or 3");
  const double tip = d.non_negative("TipRad", true), hub_r = d.non_negative("HubRad", true);
  if (!(tip > hub_r))
    throw InputError(f, Deck::line_key(d.find("TipRad")->line) + " TipRad", d.find("TipRad")->text,
                     "must exceed HubRad = " + number_text(hub_r));
  const double nodes = d.number("BldNodes", true);
  if (nodes < 1 || nodes != std::floor(nodes) || nodes > 1e5)
    throw InputError(f, Deck::line_key(d.find("BldNodes")->line) + " BldNodes", d.find("BldNodes")->text,
                     "must be an integer >= 1");
  const double tilt = d.number("ShftTilt", true) * deg;
  RigidBody body;
  const Eigen::Vector3d c1(std::cos(tilt), 0.0, std::sin(tilt));
  body.shaft_axis = c1;
  const Eigen::Vector3d apex =
      d.number("OverHang", true) * c1 + Eigen::Vector3d(0, 0, d.number("Twr2Shft", true));
  // The rotor plane: n_up perpendicular to c1 in the x-z plane (blade 1 up at azimuth 0), n_side = y.
  const Eigen::Vector3d up(-std::sin(tilt), 0.0, std::cos(tilt)), side = Eigen::Vector3d::UnitY();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero(), rotor = Eigen::Matrix3d::Zero();
  const auto add = [&](double m, const Eigen::Vector3d& p, bool is_rotor) {
    body.mass += m;
    moment += m * p;
    inertia += point_inertia(m, p);
    if (is_rotor) rotor += point_inertia(m, p), body.rotor_mass += m;
  };
  add(d.non_negative("YawBrMass", true), Eigen::Vector3d::Zero(), false);
  const double nac = d.non_negative("NacMass", true);
  const Eigen::Vector3d nac_p(d.number("NacCMxn", true), d.number("NacCMyn", false),
                              d.number("NacCMzn", true));
  add(nac, nac_p, false);
  // NacYIner is about the yaw axis through the tower top: its own part about the nacelle c.m. is
  // NacYIner - NacMass (x^2 + y^2) (ElastoDyn's Nacd2Iner), about the vertical only.
  const double own_yaw =
      d.non_negative("NacYIner", true) - nac * (nac_p.x() * nac_p.x() + nac_p.y() * nac_p.y());
  if (own_yaw < -1e-9 * std::max(1.0, nac))
    throw InputError(f, Deck::line_key(d.find("NacYIner")->line) + " NacYIner", d.find("NacYIner")->text,
                     "must be at least NacMass (NacCMxn^2 + NacCMyn^2) (it is about the yaw axis)");
  inertia(2, 2) += own_yaw;
  add(d.non_negative("HubMass", true), apex + d.number("HubCM", false) * c1, true);
  const double hub_iner = d.non_negative("HubIner", true);
  inertia += hub_iner * c1 * c1.transpose();
  rotor += hub_iner * c1 * c1.transpose();
  body.rotor_shaft_inertia = hub_iner;
  for (int k = 0; k < static_cast<int>(blades); ++k) {
    const std::string id = "(" + std::to_string(k + 1) + ")";
    const double cone = d.number("PreCone" + id, true) * deg;
    const double tip_mass = d.non_negative("TipMass" + id, true);
    BladeMass b = elastodyn_blade(d.file_name("BldFile" + id), hub_r, tip, static_cast<int>(nodes), tip_mass);
    const double psi = 2 * kPi * k / blades;
    const Eigen::Vector3d n = std::cos(psi) * up + std::sin(psi) * side;
    const Eigen::Vector3d e = std::cos(cone) * n + std::sin(cone) * c1;
    for (std::size_t i = 0; i < b.r.size(); ++i) add(b.m[i], apex + (hub_r + b.r[i]) * e, true);
    // about the shaft: (r cos PreCone)^2 per mass (ED.sum "Rotor Inertia")
    for (std::size_t i = 0; i < b.r.size(); ++i)
      body.rotor_shaft_inertia += b.m[i] * std::pow((hub_r + b.r[i]) * std::cos(cone), 2);
    body.blades.push_back(std::move(b));
  }
  body.centre = body.mass > 0 ? Eigen::Vector3d(moment / body.mass) : Eigen::Vector3d::Zero();
  body.inertia = inertia;
  body.rotor_inertia = rotor;
  return body;
}

}  // namespace monotower
