#pragma once
// Model file stage: the rotor-nacelle assembly of an ElastoDyn main file as one rigid body on the tower top
// (issue 19; README, "Importing BModes and ElastoDyn towers"). Frame of the tower top (yaw bearing): x
// downwind, y lateral, z up. As ElastoDyn builds it (ElastoDyn.f90, its mass and inertia set-up; the numbers
// of its summary file ED.sum):
//   yaw bearing  YawBrMass at the origin;
//   nacelle      NacMass at (NacCMxn, NacCMyn, NacCMzn), NacYIner about the yaw axis (z), no tilt inertia;
//   rotor apex   OverHang c1 + Twr2Shft z, shaft axis c1 = (cos ShftTilt, 0, sin ShftTilt) (downwind);
//   hub          HubMass at the apex + HubCM c1, HubIner about the shaft;
//   blades       NumBl blades, equally spaced in azimuth, each along cos(PreCone) n + sin(PreCone) c1 from the
//                apex: BldNodes elements of length (TipRad - HubRad) / BldNodes between HubRad and TipRad,
//                each of mass BMassDen (linear in BlFract at its mid-point, times AdjBlMs) times its length,
//                plus TipMass at TipRad; blades are rigid lines.
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace monotower {

struct BladeMass {
  double mass = 0;           // kg, one blade with its tip mass
  double first_moment = 0;   // kg m about the blade root (ED.sum "First Mass Moment")
  double second_moment = 0;  // kg m^2 about the blade root (ED.sum "Second Mass Moment")
  std::vector<double> r, m;  // element mid-points from the root (m) and their masses (kg), then the tip mass
};

struct RigidBody {
  double mass = 0;                                          // kg
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();         // m, from the tower top
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();        // kg m^2 about the tower top
  Eigen::Matrix3d rotor_inertia = Eigen::Matrix3d::Zero();  // the hub and blades' part, about the top
  double rotor_mass = 0;                                    // kg, hub + blades (ED.sum "Rotor Mass")
  double rotor_shaft_inertia = 0;                           // kg m^2 about the shaft (ED.sum "Rotor Inertia")
  Eigen::Vector3d shaft_axis = Eigen::Vector3d::UnitX();    // c1
  std::vector<BladeMass> blades;
};

/// One ElastoDyn blade file over the main file's blade span: reads NBlInpSt, AdjBlMs and the distributed
/// table; InputError naming the blade file and line otherwise.
BladeMass elastodyn_blade(const std::string& blade_file, double hub_radius, double tip_radius, int nodes,
                          double tip_mass);

/// The assembly of the main file `main_file` (blade files relative to it).
RigidBody elastodyn_rotor_nacelle(const std::string& main_file);

}  // namespace monotower
