#pragma once
// Run stage: the `transfer` pipeline (cli/TransferCommand.cpp writes its files): the frequency-domain transfer
// functions to a unit horizontal ground acceleration (response/FrequencyResponse.hpp, ResponseOptions::ground),
// one channel per output.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "eigen/EigenAnalysis.hpp"

namespace monotower {

/// One transfer function per m/s^2 of a_g = Re{exp(-i omega t)}.
struct TransferChannel {
  std::string name, units;
  Eigen::VectorXcd H;
};

struct TransferRequest {
  bool soil_dashpots = false;   // the Veletsos-Verbic foundation dashpots
  std::vector<double> heights;  // dry section heights, m
};

/// tip, tip_acceleration (relative to the ground), tip_absolute_acceleration, wall_elevation; on elastic soil
/// base_shear and overturning_moment; section_shear_z<z> and section_moment_z<z> per height.
std::vector<TransferChannel> transfer_run(const EigenAnalysis& analysis, const Eigen::VectorXd& omega,
                                          const TransferRequest& request);

/// What the channels mean (the files' `convention`).
inline constexpr const char* kTransferConvention =
    "per m/s^2 of horizontal ground acceleration a_g = Re{exp(-i omega t)}; displacements and the tip "
    "acceleration relative to the ground except tip_absolute_acceleration";

}  // namespace monotower
