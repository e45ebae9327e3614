#pragma once
// Test support: a model with the geometry and basis built from it (the geometry refers to the model, so the
// holder is not copyable). Shared by the hydrodynamic tests.
#include <memory>
#include <utility>

#include "basis/BeamBasis.hpp"
#include "geometry/TowerGeometry.hpp"
#include "model/Model.hpp"

namespace test_models {

struct ModelSetup {
  monotower::Model model;
  std::unique_ptr<monotower::TowerGeometry> geometry;
  std::unique_ptr<monotower::BeamBasis> basis;
  explicit ModelSetup(monotower::Model m) : model(std::move(m)) {
    geometry = std::make_unique<monotower::TowerGeometry>(model);
    basis = std::make_unique<monotower::BeamBasis>(model);
  }
  ModelSetup(const ModelSetup&) = delete;
};

}  // namespace test_models
