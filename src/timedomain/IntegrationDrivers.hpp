#pragma once
// Internal to src/timedomain: what the drivers of integrate() share. Sink stores and forwards the
// samples; sample_times is the output grid k * sample_interval (and duration); run_cvode and run_ida
// (SundialsDrivers.cpp) step CVODE and IDA through it (LinearIntegrator.hpp for the methods).
#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "timedomain/LinearIntegrator.hpp"

namespace monotower::detail {

inline std::vector<double> sample_times(const IntegratorSettings& o) {
  std::vector<double> t;
  const auto count = static_cast<long>(std::floor(o.duration / o.sample_interval * (1.0 + 1e-12)));
  for (long k = 0; k <= count; ++k)
    t.push_back(std::min(static_cast<double>(k) * o.sample_interval, o.duration));
  if (t.back() < o.duration * (1.0 - 1e-12)) t.push_back(o.duration);
  return t;
}

/// Stores and forwards samples; a throwing callback stops the run (the samples are kept).
struct Sink {
  IntegrationResult& result;
  const SampleCallback& callback;
  bool store;
  std::string failure;
  bool put(Sample&& s) {
    if (callback) {
      try {
        callback(s);
      } catch (const std::exception& e) {
        failure = fmt::format("the sample callback threw at t = {} s: {}", s.t, e.what());
      }
    }
    result.last_good_time = s.t;
    if (store) result.samples.push_back(std::move(s));
    return failure.empty();
  }
};

/// CVODE BDF or Adams (settings.method) on [0, o.duration]; samples into `sink`.
void run_cvode(const LinearSystem& sys, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
               const IntegratorSettings& o, Sink& sink);
/// IDA on the residual form; samples into `sink`.
void run_ida(const LinearSystem& sys, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
             const IntegratorSettings& o, Sink& sink);

}  // namespace monotower::detail
