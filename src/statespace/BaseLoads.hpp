#pragma once
// State-space stage: the base shear and overturning moment of a time-domain run (/loads), from the soil
// reactions of eq. (3) at the foundation, as in loads/SectionLoads (frequency domain):
//   V_0(t) = k2 W(0) + c_x dW(0)/dt,   M_0(t) = k4 W'(0) + c_r dW'(0)/dt   (about the seabed point O),
// with W(0), W'(0) the output rows of the integrated DOFs and (c_x, c_r) the constant foundation dashpots of
// [damping] soil_dashpots (0 without). Not included: the internal-mass memory of soil_model =
// "veletsos-verbic" (its force lives in the radiation form with the hydrodynamic states): noted in the file.
// The same rows give the transfer functions V_0(omega) = (k2 - i omega c_x) W(0)(omega), etc.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "statespace/TimeDomainModel.hpp"
#include "structure/SoilSprings.hpp"
#include "timedomain/LinearIntegrator.hpp"

namespace monotower {

struct BaseLoadRows {
  bool available = false;                 // false on rigid soil (no soil reaction)
  Eigen::RowVectorXd shear_q, shear_v;    // V_0 = shear_q . q + shear_v . q'
  Eigen::RowVectorXd moment_q, moment_v;  // M_0 = moment_q . q + moment_v . q'
  std::string note;                       // what is left out, for the file
};

BaseLoadRows base_load_rows(const TimeDomainModel& td, const SoilSprings& soil);

struct BaseLoadRecord {
  std::vector<double> shear, moment;  // N, N m at the samples
};

/// The record one sample at a time (the integrator's callback: a run need not keep its samples).
class BaseLoadRecorder {
 public:
  BaseLoadRecorder(const BaseLoadRows& rows, std::size_t expected_samples);
  void add(const Sample& s);
  BaseLoadRecord finish() { return std::move(out_); }

 private:
  const BaseLoadRows& rows_;
  BaseLoadRecord out_;
};

/// V_0(omega), M_0(omega) from DOF amplitudes q(omega) (n x omega.size(), time factor e^{-i omega t}).
void base_load_transfer(const BaseLoadRows& rows, const Eigen::VectorXd& omega, const Eigen::MatrixXcd& q,
                        Eigen::VectorXcd& shear, Eigen::VectorXcd& moment);

}  // namespace monotower
