// Reading and checking [earthquake]; see EarthquakeSettings.hpp.
#include "scenario/EarthquakeSettings.hpp"

#include <cmath>
#include <filesystem>

#include "core/Errors.hpp"
#include "core/ValueText.hpp"
#include "model/TomlAccess.hpp"

namespace monotower {

EarthquakeSettings read_earthquake_settings(const TomlReader& r, const std::string& path) {
  EarthquakeSettings e;
  e.source_file = path;
  if (!r.has("earthquake")) return e;
  e.present = true;
  if (r.has("earthquake.vertical_file"))
    throw InputError(path, "earthquake.vertical_file", r.show_key("earthquake.vertical_file"),
                     "vertical ground motion is not supported (heave through the soil and the water column's "
                     "pressure on the caisson are out of scope): give the horizontal record only");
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
  // The file last: a value of another key of the wrong type is named before a missing file.
  namespace fs = std::filesystem;
  const std::string rel = r.string("earthquake.file");
  const fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(path).parent_path() / rel;
  e.file = p.lexically_normal().string();
  return e;
}

}  // namespace monotower
