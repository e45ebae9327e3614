#pragma once
// Where a command gets its HydroDatabase (issue 10):
//   --hydro FILE.h5   that file (a database written by `monotower hydro` or the cache); its content key
//                     must match the model's inputs (else exit 2 naming the first differing input);
//   otherwise         the cache entry <dir>/<content key>.h5, dir = $MONOTOWER_CACHE, else
//                     $XDG_CACHE_HOME/monotower, else $HOME/.cache/monotower; a missing entry is
//                     computed, an unreadable one recomputed with a one-line notice on stderr;
//   --no-cache        neither read nor write the cache.
// Entries are written to a temporary name and renamed (Hdf5File), so two processes filling the same
// entry at once both leave a complete file (the last rename wins; both hold the same numbers).
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "hydro/HydroDatabase.hpp"
#include "model/Model.hpp"

namespace monotower {

struct HydroSource {
  std::string file;       // --hydro
  bool no_cache = false;  // --no-cache
};

struct OpenedHydro {
  std::shared_ptr<HydroDatabase> database;
  std::string cache_path;  // the entry to (re)write after the run; empty: none
  std::string origin;      // "file FILE", "cache FILE", "computed"
};

/// The cache directory ("" when no variable gives one).
std::string hydro_cache_directory();

/// Opens or creates the model's database. InputError for a bad --hydro file.
OpenedHydro open_hydro(const Model& model, HydroLevel external, HydroLevel internal,
                       const HydroSource& source);

/// Writes the cache entry when this run computed anything new (fresh solves); a failure to write is a
/// one-line notice (the run's results do not depend on it). Returns true when written.
bool store_hydro(const OpenedHydro& opened);

/// The databases of many models (sweep, campaign): one per distinct set of canonical hydro inputs, opened
/// (file, cache or computed) the first time a model needs it, shared by every later model with the same
/// inputs (a soil, top-body or segment-E change reuses it). Thread safe.
class HydroDatabases {
 public:
  explicit HydroDatabases(HydroSource source = {}) : source_(std::move(source)) {}
  std::shared_ptr<const HydroDatabase> for_model(const Model& model, HydroLevel external,
                                                 HydroLevel internal);
  /// store_hydro of every database opened here; returns how many entries were written.
  int store_all() const;
  std::size_t size() const;

 private:
  HydroSource source_;
  mutable std::mutex mutex_;
  std::map<std::string, OpenedHydro> opened_;
};

}  // namespace monotower
