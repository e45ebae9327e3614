// PYBIND11_MODULE(_core): the exception types and the translation of the C++ errors (Bindings.hpp).
#include <H5Cpp.h>

#include <filesystem>
#include <map>
#include <mutex>

#include "core/Errors.hpp"
#include "core/OptionNames.hpp"
#include "hydro/ExternalWater.hpp"
#include "hydro/HydroProblem.hpp"
#include "output/Hdf5File.hpp"
#include "python/Bindings.hpp"

namespace monotower::python {

std::vector<Override> to_overrides(const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::vector<Override> o;
  for (const auto& [key, value] : pairs) o.push_back({key, value});
  return o;
}

HydroSource hydro_source(const std::string& file, bool cache) {
  HydroSource s;
  s.file = file;
  s.no_cache = !cache;
  return s;
}

HydroLevel level_argument(const std::string& argument, const std::string& text) {
  HydroLevel level = HydroLevel::Trefftz;
  if (text == "none" || !parse_name(text, kHydroLevelNames, level))
    throw InputError(argument, argument, "\"" + text + "\"", "must be one of \"strip\", \"trefftz\"");
  return level;
}

namespace {
struct KeptHydro {
  std::mutex mutex;
  std::map<std::string, OpenedHydro> opened;    // by source and canonical inputs
  std::map<const HydroDatabase*, long> stored;  // fresh solves at the last store
};
KeptHydro& kept() {
  static KeptHydro k;
  return k;
}
}  // namespace

OpenedHydro open_hydro_kept(const Model& model, HydroLevel external, HydroLevel internal,
                            const HydroSource& source) {
  if (source.no_cache) return open_hydro(model, external, internal, source);
  const std::string key = source.file + "\n" + hydro_inputs_of(model, external, internal);
  KeptHydro& k = kept();
  std::lock_guard<std::mutex> lock(k.mutex);
  auto it = k.opened.find(key);
  if (it == k.opened.end()) it = k.opened.emplace(key, open_hydro(model, external, internal, source)).first;
  return it->second;
}

void store_hydro_kept(const OpenedHydro& opened) {
  if (!opened.database) return;
  KeptHydro& k = kept();
  std::lock_guard<std::mutex> lock(k.mutex);
  const long fresh = static_cast<long>(opened.database->fresh_solves());
  long& last = k.stored[opened.database.get()];
  if (fresh > last && store_hydro(opened)) last = fresh;
}

void forget_hydro_kept() {
  KeptHydro& k = kept();
  std::lock_guard<std::mutex> lock(k.mutex);
  k.opened.clear();
  k.stored.clear();
}

void ProgressBridge::operator()(double fraction, const std::string& text) {
  py::gil_scoped_acquire gil;
  try {
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!callback_.is_none()) callback_(fraction, text);
  } catch (py::error_already_set&) {
    error_ = std::current_exception();
    throw std::runtime_error("stopped from Python (Ctrl-C or the progress callback raised)");
  }
}

void ProgressBridge::rethrow() {
  if (error_) {
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void bind_errors(py::module_& m) {
  static py::exception<NumericalError> numerical(m, "NumericalError", PyExc_RuntimeError);
  static py::exception<CheckFailed> check(m, "CheckFailed", PyExc_RuntimeError);
  numerical.doc() =
      "A numerical failure (the command line's exit code 3): a solver that did not converge, "
      "a singular system, an integration that stopped early, a non-finite result.";
  check.doc() = "A check that ran and failed (the command line's exit code 1).";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const NumericalError& e) {
      PyErr_SetString(numerical.ptr(), e.what());
    } catch (const CheckFailed& e) {
      PyErr_SetString(check.ptr(), e.what());
    } catch (const H5::Exception& e) {
      PyErr_SetString(PyExc_ValueError, ("HDF5: " + e.getDetailMsg()).c_str());
    }
  });
}

}  // namespace monotower::python

PYBIND11_MODULE(_core, m) {
  using namespace monotower::python;
  m.doc() = "monotower's compiled core (use the package monotower, not this module)";
  m.attr("__version__") = MONOTOWER_VERSION;
  bind_errors(m);
  m.def("forget_hydro", &forget_hydro_kept,
        "Forgets the hydrodynamic databases this process keeps between calls (the cache files stay).");
  bind_inputs(m);
  bind_analysis(m);
  bind_simulate(m);
  bind_campaign(m);
}
