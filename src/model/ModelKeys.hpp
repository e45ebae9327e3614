#pragma once
// THE table of model-file keys (issue 18 item 6, issue 24 item 4): every key a model file may hold, with its
// SI unit and, for a physical quantity, the range its values usually lie in. The loader's unknown-key check,
// the plausibility warnings, the unit in sweep's CSV header and HDF5 `/parameter`, and a campaign
// parameter's default unit all read it, so a key has one unit everywhere.
//
// Adding a key: one row in kModelKeys (ModelKeys.cpp) — its dotted path ("[]" for an entry of an array of
// tables), its unit, and its usual range (or none); the loader then accepts it, warns outside the range and
// every output names its unit. Reading its value stays in ModelFile.cpp.
#include <set>
#include <string>
#include <vector>

#include "model/Model.hpp"

namespace monotower {

struct ModelKey {
  enum class Kind {
    Table,   // a [table] or [[array of tables]] of the file
    Value,   // a key of the file
    Column,  // a column of an array of rows (tower.profile's [z, R_e, R_i]): named in messages, not a key
  };
  const char* key;  // dotted path; "[]" stands for an index into an array of tables
  Kind kind;
  const char* unit;        // SI unit; "1" for a ratio or a count, "" for tables, strings and booleans
  double low, high;        // usual range of a physical value (both NaN: none)
  bool zero_ok;            // 0 is a legal special value below the range (gravity 0: a dry tower)
  const char* usual;       // what the range covers, e.g. "sea water 1000-1030" (shown in the warning)
  int column;              // Kind::Column: index in the row
  bool has_range() const;  // low and high are numbers
};

/// Every row of the table, in the order of README's model-file section.
const std::vector<ModelKey>& model_keys();

/// "tower.segment[3].density" -> "tower.segment[].density" (the table's form of a key).
std::string normalised_key(const std::string& key);

/// The row of `key` (any index form), nullptr when it is not a key of the table.
const ModelKey* find_model_key(const std::string& key);

/// The keys a model file may hold (tables and values), for the loader's unknown-key check.
std::set<std::string> model_schema();

/// The SI unit of a model key ("" when the key is unknown or has none).
std::string model_key_unit(const std::string& key);

/// The known key nearest to `key` by edit distance ("" when none is within a few edits), for
/// "did you mean ...?" in an unknown-key message.
std::string nearest_model_key(const std::string& key);

/// An input outside its usual range: the key as written ("tower.segment[1].density"), its value and row
/// (an entry of an array of numbers, "tower.sections.z[4]", has the row of its array).
struct ImplausibleInput {
  std::string key;
  double value = 0;
  const ModelKey* row = nullptr;
  double factor = 1;  // how far outside: the factor beyond the nearer bound (1e30: a sign or zero slip)
  int more = 0;       // an entry of an array: how many later entries lie outside the range too
  /// "soil.shear_modulus = 500 N/m^2 (usual 1e+06..1e+10 N/m^2: soft clay to rock)"
  std::string text() const;
};

/// The value of `key` checked against its usual range; appends to `out` when it lies outside.
void check_plausible(const std::string& key, double value, std::vector<ImplausibleInput>& out);

/// One-line warning for an implausible input of the file `label`.
std::string plausibility_warning(const std::string& label, const ImplausibleInput& input);

/// For a numerical failure: the inputs most likely responsible, as "; most likely responsible: ...",
/// (the implausible inputs, farthest from their range first, else the keys `changed` by --set or a
/// sweep/campaign), or "" when there is nothing to name.
std::string suspect_inputs(const Model& model);

}  // namespace monotower
