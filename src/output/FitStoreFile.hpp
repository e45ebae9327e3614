#pragma once
// The state-space fits of retardation kernels as files beside the hydrodynamic cache entries:
// <dir>/fit-<fit_key>.h5 (timedomain/FitStore.hpp). Written to a temporary name and renamed (Hdf5File), so
// concurrent runs leave complete files; an unreadable file counts as absent and is rewritten.
#include <string>

#include "timedomain/FitStore.hpp"

namespace monotower {

class FitStoreFile final : public FitStore {
 public:
  explicit FitStoreFile(std::string directory) : dir_(std::move(directory)) {}
  std::optional<RadiationStateSpace> load(const std::string& key) const override;
  void save(const std::string& key, const RadiationStateSpace& fit) const override;
  std::string path_of(const std::string& key) const { return dir_ + "/fit-" + key + ".h5"; }

 private:
  std::string dir_;
};

}  // namespace monotower
