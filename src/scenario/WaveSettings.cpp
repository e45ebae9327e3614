// Reading and checking [waves]; see WaveSettings.hpp.
#include "scenario/WaveSettings.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/Errors.hpp"
#include "core/ValueText.hpp"
#include "model/TomlAccess.hpp"

namespace monotower {
WaveSettings read_wave_settings(const TomlReader& r, const std::string& path) {
  WaveSettings w;
  w.source_file = path;
  if (!r.has("waves")) return w;
  const std::string kind = r.choice_or("waves.kind", "regular", {"regular", "irregular", "elevation"});
  w.kind = kind == "regular"     ? WaveKind::Regular
           : kind == "irregular" ? WaveKind::Irregular
                                 : WaveKind::Elevation;
  w.excitation = r.enum_or("waves.excitation", WaveExcitationKind::Trefftz, kWaveExcitationNames);
  w.ramp = r.number_or("waves.ramp", 0.0, Rule::NonNegative);
  if (w.kind == WaveKind::Regular) {
    w.height = r.number("waves.height", Rule::Finite);
    if (!(w.height > 0))
      throw InputError(path, "waves.height", number_text(w.height), "must be > 0 (m, crest to trough)");
    w.period = r.number("waves.period", Rule::Finite);
    if (!(w.period > 0)) throw InputError(path, "waves.period", number_text(w.period), "must be > 0 (s)");
    w.phase = r.number_or("waves.phase", 0.0, Rule::Finite);
  } else if (w.kind == WaveKind::Irregular) {
    const std::string sp =
        r.choice_or("waves.spectrum", "jonswap", {"jonswap", "pierson-moskowitz", "table"});
    w.spectrum = sp == "jonswap"             ? WaveSpectrumKind::Jonswap
                 : sp == "pierson-moskowitz" ? WaveSpectrumKind::PiersonMoskowitz
                                             : WaveSpectrumKind::Table;
    if (w.spectrum == WaveSpectrumKind::Table) {
      w.table_omega = r.number_array("waves.spectrum_omega");
      w.table_density = r.number_array("waves.spectrum_density");
      if (w.table_omega.size() < 3 || w.table_omega.size() != w.table_density.size())
        throw InputError(path, "waves.spectrum_density", r.show_key("waves.spectrum_density"),
                         "needs as many values as waves.spectrum_omega (at least 3)");
      for (std::size_t i = 1; i < w.table_omega.size(); ++i)
        if (!(w.table_omega[i] > w.table_omega[i - 1]))
          throw InputError(path, "waves.spectrum_omega", r.show_key("waves.spectrum_omega"),
                           "must be strictly ascending (rad/s)");
    } else {
      w.hs = r.number("waves.hs", Rule::Finite);
      if (!(w.hs > 0))
        throw InputError(path, "waves.hs", number_text(w.hs), "must be > 0 (significant wave height, m)");
      w.tp = r.number("waves.tp", Rule::Finite);
      if (!(w.tp > 0)) throw InputError(path, "waves.tp", number_text(w.tp), "must be > 0 (peak period, s)");
    }
    if (r.has("waves.gamma")) {
      if (w.spectrum != WaveSpectrumKind::Jonswap)
        throw InputError(path, "waves.gamma", r.show_key("waves.gamma"),
                         "applies to spectrum = \"jonswap\" only");
      w.gamma = r.number("waves.gamma", Rule::Finite);
      // DNV-RP-C205 (2010) 3.5.5.5: the JONSWAP form is reasonable for 1 <= gamma <= 7.
      if (!(w.gamma >= 1 && w.gamma <= 7))
        throw InputError(path, "waves.gamma", number_text(w.gamma), "must lie in [1, 7] (DNV-RP-C205 3.5.5)");
    }
    const int seed = r.integer_or("waves.seed", 1, 0, 2147483647);
    w.seed = static_cast<unsigned long long>(seed);
    w.synthesis = r.choice_or("waves.synthesis", "fft", {"fft", "components"}) == "fft"
                      ? WaveSynthesis::Fft
                      : WaveSynthesis::Components;
    w.components = r.integer_or("waves.components", 0, 0, 100000);
    if (w.synthesis == WaveSynthesis::Components && w.components < 10)
      throw InputError(path, "waves.components", std::to_string(w.components),
                       "synthesis = \"components\" needs at least 10 components");
    w.omega_max = r.number_or("waves.omega_max", 0.0, Rule::NonNegative);
  } else {
    const std::string rel = r.string("waves.file");
    namespace fs = std::filesystem;
    w.file = (fs::path(path).parent_path() / rel).lexically_normal().string();
    if (!fs::exists(w.file))
      throw InputError(path, "waves.file", "\"" + rel + "\"",
                       "no elevation file at " + w.file + " (the path is relative to the scenario)");
    w.dataset = r.string_or("waves.dataset", w.dataset);
    w.sample_rate = r.number_or("waves.sample_rate", 0.0, Rule::NonNegative);
  }
  return w;
}

}  // namespace monotower
