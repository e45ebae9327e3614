#pragma once
// The Python module monotower._core (pybind11): the run stage (src/run/) and the campaign stage behind
// numpy arrays. The user-facing API, its docstrings and the conversions of dicts to TOML are in the
// package (src/python/monotower/*.py); this layer takes checked C++ inputs and returns arrays and dicts.
// Errors: InputError -> ValueError (the command line's one-line message), NumericalError ->
// monotower.NumericalError (a RuntimeError), CheckFailed -> monotower.CheckFailed (a RuntimeError).
// Long work runs with the GIL released; the integration's progress hook takes it back to call the
// user's callback and PyErr_CheckSignals, so Ctrl-C stops a run.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "core/Errors.hpp"
#include "model/ModelFile.hpp"
#include "model/ModelKeys.hpp"
#include "output/HydroCache.hpp"

namespace monotower::python {
namespace py = pybind11;

void bind_inputs(py::module_& m);    // InputBindings.cpp: Model, Scenario, load_model, load_scenario
void bind_analysis(py::module_& m);  // AnalysisBindings.cpp: eigen, hydro, rao
void bind_simulate(py::module_& m);  // SimulateBindings.cpp: simulate, Simulation
void bind_campaign(py::module_& m);  // SimulateBindings.cpp: campaign
void bind_errors(py::module_& m);    // Module.cpp

/// (key, TOML value text) pairs from Python (monotower/__init__.py formats the values).
std::vector<Override> to_overrides(const std::vector<std::pair<std::string, std::string>>& pairs);

/// Where the hydro database comes from: a database file, and whether the cache may be used.
HydroSource hydro_source(const std::string& file, bool cache);

/// The model's database as open_hydro (output/HydroCache.hpp) gives it, kept in this process between calls
/// (keyed by the canonical hydro inputs and the source), so that a warm call reads memory, not the cache
/// file; with the cache off (source.no_cache) every call opens a fresh one, as --no-cache. Thread safe.
OpenedHydro open_hydro_kept(const Model& model, HydroLevel external, HydroLevel internal,
                            const HydroSource& source);
/// store_hydro when the database solved anything since its last store (the cache entry is rewritten
/// only then).
void store_hydro_kept(const OpenedHydro& opened);
/// Forgets the databases kept in this process (monotower.forget_hydro()).
void forget_hydro_kept();

/// run() with the GIL released; a numerical failure gets the inputs most likely responsible appended, as
/// on the command line (cli/ModelOptions.hpp, naming_suspects).
template <class Run>
auto released(const Model& model, Run&& run) {
  py::gil_scoped_release nogil;
  try {
    return run();
  } catch (const NumericalError& e) {
    throw NumericalError(std::string(e.what()) + suspect_inputs(model));
  }
}

/// "strip" | "trefftz" as a HydroLevel (ValueError naming the argument otherwise).
HydroLevel level_argument(const std::string& argument, const std::string& text);

/// Every dataset of an HDF5 file as {name: numpy array (float64) or list of str}, and {name: units};
/// names without the leading "/" ("tip/displacement").
py::tuple read_datasets(const std::string& path);

/// The progress of a run with the GIL released: calls `callback(fraction, text)` (when not None) and
/// PyErr_CheckSignals under the GIL; on Ctrl-C or an exception of the callback it throws (stopping the
/// run) and keeps the Python error, which rethrow() raises once the GIL is held again.
class ProgressBridge {
 public:
  explicit ProgressBridge(py::object callback) : callback_(std::move(callback)) {}
  void operator()(double fraction, const std::string& text);
  /// With the GIL held: raises the kept Python error (KeyboardInterrupt, the callback's), if any.
  void rethrow();

 private:
  py::object callback_;
  std::exception_ptr error_;
};

}  // namespace monotower::python
