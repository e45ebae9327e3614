#include "output/HydroCache.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "core/Errors.hpp"
#include "hydro/HydroInputs.hpp"
#include "hydro/HydroProblem.hpp"
#include "output/Hdf5File.hpp"
#include "output/HydroDatabaseFile.hpp"

namespace monotower {

std::string hydro_cache_directory() {
  auto env = [](const char* k) {
    const char* v = std::getenv(k);
    return v && *v ? std::string(v) : std::string();
  };
  if (auto d = env("MONOTOWER_CACHE"); !d.empty()) return d;
  if (auto d = env("XDG_CACHE_HOME"); !d.empty()) return d + "/monotower";
  if (auto d = env("HOME"); !d.empty()) return d + "/.cache/monotower";
  return "";
}

OpenedHydro open_hydro(const Model& model, HydroLevel external, HydroLevel internal,
                       const HydroSource& source) {
  const std::string inputs = hydro_inputs_of(model, external, internal);
  OpenedHydro o;
  if (!source.file.empty()) {
    o.database = read_hydro_database(source.file, inputs, hydro_solver_factory(model, external, internal));
    o.origin = "file " + source.file;
    return o;
  }
  const std::string dir = source.no_cache ? "" : hydro_cache_directory();
  if (!dir.empty()) {
    o.cache_path = dir + "/" + hydro_content_key(inputs) + ".h5";
    std::error_code ec;
    if (std::filesystem::exists(o.cache_path, ec)) {
      try {
        o.database =
            read_hydro_database(o.cache_path, inputs, hydro_solver_factory(model, external, internal));
        o.origin = "cache " + o.cache_path;
        return o;
      } catch (const InputError& e) {
        std::cerr << fmt::format("monotower: hydro cache entry unreadable, recomputing: {}\n", e.what());
      }
    }
  }
  o.database = make_hydro_database(model, external, internal);
  o.origin = "computed";
  return o;
}

bool store_hydro(const OpenedHydro& o) {
  if (o.cache_path.empty() || !o.database || o.database->fresh_solves() == 0) return false;
  try {
    Hdf5File f(o.cache_path);
    write_hydro_database(f, *o.database);
    f.commit();
    return true;
  } catch (const std::exception& e) {
    std::cerr << fmt::format("monotower: could not write the hydro cache entry {}: {}\n", o.cache_path,
                             e.what());
    return false;
  }
}

std::shared_ptr<const HydroDatabase> HydroDatabases::for_model(const Model& model, HydroLevel external,
                                                               HydroLevel internal) {
  const std::string inputs = hydro_inputs_of(model, external, internal);
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = opened_.find(inputs);
  if (it == opened_.end()) it = opened_.emplace(inputs, open_hydro(model, external, internal, source_)).first;
  return it->second.database;
}

int HydroDatabases::store_all() const {
  std::lock_guard<std::mutex> lock(mutex_);
  int n = 0;
  for (const auto& kv : opened_) n += store_hydro(kv.second) ? 1 : 0;
  return n;
}

std::size_t HydroDatabases::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return opened_.size();
}

}  // namespace monotower
