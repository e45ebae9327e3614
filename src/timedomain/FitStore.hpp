#pragma once
// FitStore: state-space fits of retardation kernels kept between runs. A fit is a deterministic function of
// the kernel's samples and the FitOptions, so it is stored under a digest of exactly those bytes (fit_key)
// and a stored fit is the fit the run would compute, bit for bit. The time-domain stages see only this
// interface; output/FitStoreFile keeps the fits as files beside the hydrodynamic database's cache entries.
#include <memory>
#include <optional>
#include <string>

#include "timedomain/RadiationStateSpace.hpp"
#include "timedomain/RetardationKernel.hpp"

namespace monotower {

class FitStore {
 public:
  virtual ~FitStore() = default;
  /// The fit stored under key, if any (an unreadable entry is no entry).
  virtual std::optional<RadiationStateSpace> load(const std::string& key) const = 0;
  /// Keeps the fit under key; a failure to keep it is not an error of the run.
  virtual void save(const std::string& key, const RadiationStateSpace& fit) const = 0;
};

/// 16 hex digits: FNV-1a 64 of the kernel's dt, dimensions and samples and of every FitOptions field, with
/// a format version.
std::string fit_key(const RetardationKernel& kernel, const FitOptions& options);

/// fit_state_space through the store (nullptr: no store): a stored fit is returned, a computed one saved.
RadiationStateSpace fit_state_space(const RetardationKernel& kernel, const FitOptions& options,
                                    const FitStore* store);

}  // namespace monotower
