// Reading and checking [earthquake]; see EarthquakeSettings.hpp.
#include "scenario/EarthquakeSettings.hpp"

#include <cmath>
#include <filesystem>

#include "core/Errors.hpp"
#include "core/ValueText.hpp"
#include "model/TomlAccess.hpp"

namespace monotower {

const std::vector<EarthquakeKey>& earthquake_keys() {
  static const std::vector<EarthquakeKey> keys = {
      {"earthquake", "", "", "a table",
       "horizontal ground acceleration along the motion plane, from a record"},
      {"earthquake.file", "", "", "a file, relative to the scenario",
       "the record: PEER .AT2 (units of g, both header layouts), CSV (time, acceleration) or HDF5 (.h5)"},
      {"earthquake.units", "", "\"\" (the file says)", "g, m/s^2, cm/s^2",
       "acceleration units of a CSV or HDF5 record that does not state them"},
      {"earthquake.dt", "s", "0 (the file says)", "> 0", "time step of a one-column CSV record"},
      {"earthquake.dataset", "", "\"acceleration\"", "an HDF5 dataset path",
       "the acceleration of an HDF5 record"},
      {"earthquake.scale", "1", "1", "finite, not 0", "factor on the baseline-corrected acceleration"},
      {"earthquake.target_pga", "m/s^2", "0 (use scale)", ">= 0",
       "peak ground acceleration after scaling (replaces scale)"},
      {"earthquake.start", "s", "0", ">= 0", "simulation time of the record's first sample (at rest before)"},
      {"earthquake.baseline", "", "\"linear\"", "none, linear",
       "baseline correction: a line a0 + a1 t off the acceleration, least squares on the velocity"},
      {"earthquake.vertical_file", "", "", "(refused)",
       "vertical ground motion: not supported (heave through the soil and the water column is out of scope)"},
  };
  return keys;
}

EarthquakeSettings read_earthquake_settings(const TomlReader& r, const std::string& path) {
  EarthquakeSettings e;
  e.source_file = path;
  if (!r.has("earthquake")) return e;
  e.present = true;
  if (r.has("earthquake.vertical_file"))
    throw InputError(
        path, "earthquake.vertical_file", r.show_key("earthquake.vertical_file"),
        "vertical ground motion is not supported (heave through the soil and the water column's "
        "pressure on the caisson are out of scope of issue 20 here): give the horizontal record only");
  namespace fs = std::filesystem;
  const std::string rel = r.string("earthquake.file");
  const fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(path).parent_path() / rel;
  e.file = p.lexically_normal().string();
  e.units = r.string_or("earthquake.units", "");
  e.dt = r.number_or("earthquake.dt", 0.0, Rule::NonNegative);
  e.dataset = r.string_or("earthquake.dataset", "acceleration");
  e.scale = r.number_or("earthquake.scale", 1.0, Rule::Finite);
  if (e.scale == 0)
    throw InputError(path, "earthquake.scale", "0",
                     "must be finite and not 0 (leave [earthquake] out instead)");
  e.target_pga = r.number_or("earthquake.target_pga", 0.0, Rule::NonNegative);
  if (e.target_pga > 0 && r.has("earthquake.scale"))
    throw InputError(path, "earthquake.target_pga", number_text(e.target_pga),
                     "give either earthquake.scale or earthquake.target_pga, not both");
  e.start = r.number_or("earthquake.start", 0.0, Rule::NonNegative);
  e.baseline = r.choice_or("earthquake.baseline", "linear", {"none", "linear"}) == "none"
                   ? BaselineCorrection::None
                   : BaselineCorrection::Linear;
  return e;
}

}  // namespace monotower
