#pragma once
// Scenario stage: a simulation run (scenarios/*.toml) -> checked Scenario. The model it names (path
// relative to the scenario file) is loaded with [model_overrides] and `--set model.KEY=...`.
#include <string>
#include <vector>

#include "core/OptionNames.hpp"
#include "model/Model.hpp"
#include "model/ModelFile.hpp"
#include "scenario/EarthquakeSettings.hpp"
#include "scenario/WaveSettings.hpp"

namespace monotower {

enum class InitialKind { Rest, TipForce, TipDisplacement, Mode, Sloshing, Heave };
inline constexpr NameTable<InitialKind, 6> kInitialKindNames{
    {{InitialKind::Rest, "rest"},
     {InitialKind::TipForce, "tip_force"},
     {InitialKind::TipDisplacement, "tip_displacement"},
     {InitialKind::Mode, "mode"},
     {InitialKind::Sloshing, "sloshing"},
     {InitialKind::Heave, "heave"}}};
enum class PulseShape { HalfSine, Rectangular };
inline constexpr NameTable<PulseShape, 2> kPulseShapeNames{
    {{PulseShape::HalfSine, "half_sine"}, {PulseShape::Rectangular, "rectangular"}}};
enum class LoadDirection { Horizontal, Vertical };
inline constexpr NameTable<LoadDirection, 2> kLoadDirectionNames{
    {{LoadDirection::Horizontal, "horizontal"}, {LoadDirection::Vertical, "vertical"}}};
// Exact: the discrete propagator e^{A dt} of a linear time-invariant run (issue 10; not with convolution).
enum class IntegratorKind { CvodeBdf, CvodeAdams, Ida, Exact };
inline constexpr NameTable<IntegratorKind, 4> kIntegratorNames{{{IntegratorKind::CvodeBdf, "cvode-bdf"},
                                                                {IntegratorKind::CvodeAdams, "cvode-adams"},
                                                                {IntegratorKind::Ida, "ida"},
                                                                {IntegratorKind::Exact, "exact"}}};
enum class RadiationKind { Convolution, StateSpace, Frozen, None };
inline constexpr NameTable<RadiationKind, 4> kRadiationNames{{{RadiationKind::Convolution, "convolution"},
                                                              {RadiationKind::StateSpace, "state-space"},
                                                              {RadiationKind::Frozen, "frozen"},
                                                              {RadiationKind::None, "none"}}};

struct InitialState {
  InitialKind kind = InitialKind::Rest;
  double value = 0.0;  // N, m, or m (see README)
  int mode = 1;        // for kind = mode (coupled mode n) and sloshing (mode k), 1-based
};

struct Load {
  PulseShape kind = PulseShape::HalfSine;
  double z = 0.0;                                       // m, point of application
  LoadDirection direction = LoadDirection::Horizontal;  // +y | +z
  double start = 0.0, duration = 0.0;                   // s
  double peak = 0.0;                                    // N (computed from impulse when that is given)
};

struct SimulationSettings {
  double duration = 100.0;        // s
  double sample_interval = 0.05;  // s
  IntegratorKind integrator = IntegratorKind::CvodeBdf;
  double rtol = 1e-8;
  double atol = 0;        // m; 0 (key absent): derived per coordinate from rtol and its scale (README)
  double max_step = 0.0;  // s, 0: none
  RadiationKind radiation = RadiationKind::Convolution;
  double frozen_omega = 0.0;        // rad/s, 0: the first coupled eigenfrequency
  double mode_cutoff_period = 0.2;  // s: keep coupled modes with longer periods
  int mode_count = 0;               // > 0: keep exactly this many lowest modes instead
  double kernel_omega_max = 0.0;    // rad/s, 0: automatic
  double kernel_duration = 0.0;     // s, 0: automatic
  int kernel_frequencies = 0;       // B(omega) samples on (0, omega_max]; 0: d omega = pi / t_trunc
  bool allow_kernel_truncation = false;
};

/// Radiation damping of the foundation ([damping] soil_model; README, "Soil dashpots and foundation
/// impedances"; structure/FoundationImpedance.hpp):
///   Matched         constant dashpots Im S(omega) / omega of Veletsos & Verbic at omega_0 (heave: at the
///                   heave frequency), static springs;
///   Richart         Richart, Hall & Woods' lumped dashpots, B_psi = 1 / a0(omega_0)^2;
///   VeletsosVerbic  the frequency-dependent impedances, exactly, through their mechanical analog
///                   (internal masses: extra states in the time-domain model).
enum class SoilModel { Matched, Richart, VeletsosVerbic };

struct DampingSettings {
  double structural_ratio = 0.0;  // modal damping ratio of every retained mode
  bool soil_dashpots = false;     // radiation damping of the foundation (README)
  SoilModel soil_model = SoilModel::Matched;
};

/// [section_loads] heights: a bound on the count, so a typo cannot ask for millions of columns.
constexpr std::size_t kMaxSectionHeights = 1000;

struct Scenario {
  std::string name, source_file, source_text;
  std::string model_path;  // resolved
  Model model;
  InitialState initial;
  std::vector<Load> loads;
  std::vector<double> section_heights;  // [section_loads] heights, m, 0..L (wet ones: WetSectionHistory)
  WaveSettings waves;                   // [waves] (kind None when absent)
  EarthquakeSettings earthquake;        // [earthquake] (issue 20; present = false when absent)
  SimulationSettings simulation;
  DampingSettings damping;
  std::string output_file;  // default output/<name>.h5
  bool csv = false;
  std::vector<std::string> expect;  // [verify] expect = ["Tc1", ...]
  double verify_tolerance = 0.005;
  std::string verify_channel = "tip/displacement";  // [verify] channel: the time history `verify` reads
};

/// `--set` keys: scenario keys ("simulation.duration=600") and model keys under "model."
/// ("model.soil.shear_modulus=...").
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides = {});

}  // namespace monotower
