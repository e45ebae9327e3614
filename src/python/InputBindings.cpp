// Model and Scenario for Python: loaded from a file or TOML text with overrides (the strings of --set),
// read-only, echoing their TOML.
#include <memory>

#include "model/ModelKeys.hpp"
#include "python/Bindings.hpp"
#include "scenario/Scenario.hpp"
#include "scenario/ScenarioText.hpp"

namespace monotower::python {

void bind_inputs(py::module_& m) {
  using Pairs = std::vector<std::pair<std::string, std::string>>;
  py::class_<Model, std::shared_ptr<Model>>(m, "Model", "A checked model (TOML); see monotower.load_model.")
      .def_readonly("name", &Model::name)
      .def_readonly("source", &Model::source_file, "the file (or label) it was read from")
      .def_readonly("toml", &Model::source_text, "the model's full TOML after the overrides")
      .def_readonly("warnings", &Model::warnings, "the loader's warnings (inputs outside their usual range)")
      .def_readonly("overridden", &Model::overridden, "the keys set over the file's values")
      .def_property_readonly(
          "tower_length", [](const Model& x) { return x.tower.length; }, "L, m")
      .def_property_readonly(
          "sea_depth", [](const Model& x) { return x.environment.sea_depth; }, "h, m")
      .def("__repr__",
           [](const Model& x) { return "<monotower.Model " + x.name + " from " + x.source_file + ">"; });
  py::class_<Scenario, std::shared_ptr<Scenario>>(m, "Scenario",
                                                  "A checked scenario (TOML); see monotower.load_scenario.")
      .def_readonly("name", &Scenario::name)
      .def_readonly("source", &Scenario::source_file)
      .def_readonly("toml", &Scenario::source_text, "the scenario's TOML after the overrides")
      .def_readonly("output_file", &Scenario::output_file, "where the command line would write the run")
      .def_property_readonly(
          "model", [](const Scenario& s) { return std::make_shared<Model>(s.model); },
          "the scenario's model (a copy)")
      .def_property_readonly(
          "duration", [](const Scenario& s) { return s.simulation.duration; }, "s")
      .def_property_readonly(
          "sample_interval", [](const Scenario& s) { return s.simulation.sample_interval; }, "s")
      .def("__repr__", [](const Scenario& s) {
        return "<monotower.Scenario " + s.name + " from " + s.source_file + ">";
      });
  m.def(
      "_load_model",
      [](const std::string& source, bool is_text, const std::string& label, const Pairs& overrides) {
        const auto o = to_overrides(overrides);
        return std::make_shared<Model>(is_text ? load_model_text(source, label, o) : load_model(source, o));
      },
      py::arg("source"), py::arg("is_text"), py::arg("label"), py::arg("overrides"));
  m.def(
      "_load_scenario",
      [](const std::string& source, bool is_text, const std::string& label, const Pairs& overrides) {
        const auto o = to_overrides(overrides);
        return std::make_shared<Scenario>(is_text ? load_scenario_text(source, label, o)
                                                  : load_scenario(source, o));
      },
      py::arg("source"), py::arg("is_text"), py::arg("label"), py::arg("overrides"));
  m.def("_suspects", [](const Model& x) { return suspect_inputs(x); });
}

}  // namespace monotower::python
