#pragma once
// Scenario stage: the [waves] table of a scenario (README, "Waves"), read and checked before any heavy
// work. Elevation convention of the whole wave chain: a linear wave along +y, elevation at the tower axis
// eta(t) = Re{ a e^{-i omega t} } (the time factor of hydro/WaveExcitation.hpp).
#include <string>
#include <vector>

#include "core/OptionNames.hpp"

namespace monotower {

class TomlReader;

enum class WaveKind { None, Regular, Irregular, Elevation };
enum class WaveSpectrumKind { Jonswap, PiersonMoskowitz, Table };
enum class WaveSynthesis { Fft, Components };
/// The producer of X(omega): strip MacCamy-Fuchs (hydro/StripExcitation) or the Trefftz radiation solution
/// through the Haskind relation (hydro/TrefftzExcitation, the X that `rao` uses).
enum class WaveExcitationKind { Strip, Trefftz };
inline constexpr NameTable<WaveExcitationKind, 2> kWaveExcitationNames{
    {{WaveExcitationKind::Strip, "strip"}, {WaveExcitationKind::Trefftz, "trefftz"}}};

struct WaveSettings {
  WaveKind kind = WaveKind::None;
  WaveExcitationKind excitation = WaveExcitationKind::Trefftz;  ///< producer of X(omega) (README, "Waves")
  double ramp = 0.0;  ///< s: half-cosine ramp of elevation and force over [0, ramp]
  // regular: eta = H/2 cos(omega t - phase)
  double height = 0.0;  ///< H, m (crest to trough)
  double period = 0.0;  ///< T, s
  double phase = 0.0;   ///< deg
  // irregular
  WaveSpectrumKind spectrum = WaveSpectrumKind::Jonswap;
  double hs = 0.0, tp = 0.0;  ///< m, s
  double gamma = 0.0;         ///< JONSWAP peak enhancement; 0: DNV-RP-C205 default from Tp / sqrt(Hs)
  std::vector<double> table_omega, table_density;  ///< rad/s, m^2 s/rad (one-sided S(omega))
  unsigned long long seed = 1;
  WaveSynthesis synthesis = WaveSynthesis::Fft;
  int components = 0;      ///< Components: number of frequencies
  double omega_max = 0.0;  ///< rad/s, highest component; 0: automatic (variance above < 1e-4 m0)
  // elevation record
  std::string file;                    ///< resolved path (relative to the scenario)
  std::string dataset = "/elevation";  ///< HDF5 dataset
  double sample_rate = 0.0;            ///< Hz; 0: from the CSV time column or the HDF5 attribute
  std::string source_file;             ///< the scenario, for messages
};

/// Reads [waves] (absent: kind None). Throws InputError naming the key for any value out of range.
WaveSettings read_wave_settings(const TomlReader& r, const std::string& scenario_path);

}  // namespace monotower
