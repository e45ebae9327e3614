// The checks that fit a simulate output file; see RunVerification.hpp.
#include "spectral/RunVerification.hpp"

#include <filesystem>

#include "core/Errors.hpp"
#include "model/TomlAccess.hpp"
#include "output/Hdf5File.hpp"

namespace monotower::spectral {

RunChecks checks_for_run(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw InputError(path, "(file)", path, "does not exist: give a simulate output file (.h5)");
  const Hdf5Reader f(path);
  RunChecks c;
  c.waves = f.exists("/wave/elevation");
  // The scenario as run (after --set), stored by simulate: its release and its pulses.
  std::string initial = "rest";
  bool pulses = false;
  try {
    const toml::table scenario = parse_toml_text(f.attribute_string("/", "scenario"), path + "@scenario");
    initial = scenario["initial"]["kind"].value_or(std::string("rest"));
    const toml::array* loads = scenario["load"].as_array();
    pulses = loads && !loads->empty();
  } catch (const InputError&) {
    initial = "";  // no scenario stored (not written by simulate): the spectral check, as before
  }
  const bool released = initial != "rest";
  c.ground = f.exists("/energy/ground_work");  // [earthquake] (issue 20)
  c.spectral = (!c.waves && !c.ground) || released || pulses;
  std::string excited = pulses ? "a pulse ([[load]])" : "";
  if (released && !initial.empty())
    excited = "a release (initial " + initial + ")" + (excited.empty() ? "" : " and " + excited);
  if (c.ground)
    c.reason = excited.empty() ? "an earthquake run: the energy balance of the relative motion"
                               : excited + " under ground motion: the spectral check and the energy balance";
  else if (initial.empty())
    c.reason = "no scenario stored in the file: the spectral check";
  else if (c.waves)
    c.reason = excited.empty() ? "a wave run: the wave check"
                               : excited + " in waves: the spectral and the wave check";
  else
    c.reason = excited.empty() ? "no waves, no release, no pulse: the spectral check (nothing to find)"
                               : excited + ": the spectral check";
  return c;
}

bool RunVerification::passed() const {
  return (!checks.spectral || spectral.passed) && (!checks.waves || waves.passed()) &&
         (!checks.ground || ground.passed) && (checks.spectral || checks.waves || checks.ground);
}

RunVerification verify_run(const std::string& path, const RunChecks& checks, const VerifyRequest& request) {
  RunVerification v;
  v.checks = checks;
  if (checks.spectral) v.spectral = verify_file(path, request);
  if (checks.waves) v.waves = check_waves(path);
  if (checks.ground) v.ground = check_ground(path);
  return v;
}

}  // namespace monotower::spectral
