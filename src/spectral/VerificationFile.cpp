// The spectral check on a simulate output file; see VerificationFile.hpp.
#include "spectral/VerificationFile.hpp"

#include <cmath>
#include <complex>
#include <filesystem>

#include "core/Errors.hpp"
#include "core/ValueText.hpp"
#include "output/Hdf5File.hpp"
#include "output/SimulationOutput.hpp"
#include "spectral/WaveCheck.hpp"

namespace monotower::spectral {
namespace {

constexpr const char* kDefaultChannel = "tip/displacement";
constexpr const char* kExpectedModes = "/verification/expected_modes";

std::string strip_slash(std::string s) {
  while (!s.empty() && s.front() == '/') s.erase(s.begin());
  return s;
}

// n of a frozen label "Tc<n>", n >= 1 (simulate writes Tc0 for heave, Tc1, Tc2, ...).
std::size_t frozen_label_number(const std::string& path, const std::string& label) {
  const bool digits = label.size() > 2 && label.size() <= 6 && label.compare(0, 2, "Tc") == 0 &&
                      label.find_first_not_of("0123456789", 2) == std::string::npos;
  const std::size_t n = digits ? std::size_t(std::stoul(label.substr(2))) : 0;
  if (n == 0)
    throw InputError(path, "/eigen/frozen_labels", "\"" + label + "\"",
                     "labels must be Tc0 (heave) or Tc1, Tc2, ... (a file written by simulate)");
  return n;
}

struct FileInput {
  std::vector<double> time, record;
  std::string units, reference, preprocessing;
  std::vector<DirectMode> direct;
  std::vector<std::string> expected;
  double tolerance = 0.005;
  std::string channel;
};

// A release in waves: the record less the channel's steady wave response Re sum_j H_j c_j e^{-i omega_j t},
// from the end of the ramp on. For the linear system integrated (H is its transfer function) that is the
// free response to the release and to the ramp's start, a sum of its damped modes: the spectral check reads
// it as a free decay, and the wave check (WaveCheck.hpp) reads the forced part.
void remove_wave_response(const Hdf5Reader& f, const std::string& path, FileInput& in) {
  std::string name = in.channel;
  for (char& c : name)
    if (c == '/') c = '_';
  const std::string tf = "/wave/transfer_function/" + name;
  if (!f.exists(tf))
    throw InputError(path, "--channel", in.channel,
                     "a wave run: the spectral check removes the channel's wave response, and the file has "
                     "no transfer function for it (tip/displacement, heave/displacement)");
  const std::vector<double> omega = f.read("/wave/components/omega");
  const std::vector<std::complex<double>> c = read_complex_rows(f, "/wave/components/amplitude");
  const std::vector<std::complex<double>> h = read_complex_rows(f, tf);
  const double ramp = f.attribute_double("/wave/elevation", "ramp");
  std::size_t first = 0;
  while (first < in.time.size() && in.time[first] < ramp) ++first;
  for (std::size_t i = first; i < in.time.size(); ++i)
    for (std::size_t j = 0; j < omega.size() && j < c.size() && j < h.size(); ++j)
      in.record[i] -= std::real(h[j] * c[j] * std::exp(std::complex<double>(0.0, -omega[j] * in.time[i])));
  in.time.erase(in.time.begin(), in.time.begin() + std::ptrdiff_t(first));
  in.record.erase(in.record.begin(), in.record.begin() + std::ptrdiff_t(first));
  in.preprocessing = "the steady wave response (/wave/transfer_function/" + name +
                     ") removed, from t = " + number_text(ramp, 6) + " s (the end of the ramp)";
}

FileInput read_input(const std::string& path, const VerifyRequest& rq) {
  if (!std::filesystem::exists(path))
    throw InputError(path, "(file)", path, "does not exist: give a simulate output file (.h5)");
  const Hdf5Reader f(path);
  require_simulate_output(f, path, "verify");
  FileInput in;
  std::string scenario_channel = kDefaultChannel;
  if (f.exists(kExpectedModes)) {
    scenario_channel = strip_slash(f.attribute_string(kExpectedModes, "channel"));
    in.tolerance = f.attribute_double(kExpectedModes, "tolerance");
  }
  in.channel = strip_slash(rq.channel.empty() ? scenario_channel : rq.channel);
  if (rq.tolerance > 0) in.tolerance = rq.tolerance;
  if (!f.exists("/" + in.channel) || in.channel.rfind("verification", 0) == 0 ||
      in.channel.rfind("spectrum", 0) == 0 || in.channel.rfind("eigen", 0) == 0)
    throw InputError(path, "--channel", in.channel,
                     "no such time history in the file (e.g. tip/displacement, tip/rotation, "
                     "sloshing/wall_elevation, heave/displacement, base/displacement)");
  in.time = f.read("/time");
  in.record = f.read("/" + in.channel);
  if (in.record.size() != in.time.size())
    throw InputError(path, "--channel", in.channel,
                     "has " + std::to_string(in.record.size()) + " values, /time " +
                         std::to_string(in.time.size()) + ": not a time history");
  // A diverged run or a damaged file: refuse it (exit 2) before anything is written into it.
  for (std::size_t i = 0; i < in.time.size(); ++i)
    if (!std::isfinite(in.time[i]) || !std::isfinite(in.record[i]))
      throw InputError(path, std::isfinite(in.time[i]) ? "/" + in.channel : std::string("/time"),
                       std::to_string(std::isfinite(in.time[i]) ? in.record[i] : in.time[i]) + " at sample " +
                           std::to_string(i),
                       "every sample must be finite (a diverged run or a damaged file)");
  in.units = f.exists("/" + in.channel) ? f.units("/" + in.channel) : "";
  if (f.exists("/wave/elevation")) remove_wave_response(f, path, in);

  // Expected modes: the scenario's apply to the scenario's channel; --expect replaces them.
  if (rq.expect_given)
    in.expected = rq.expect;
  else if (f.exists(kExpectedModes) && in.channel == scenario_channel)
    in.expected = f.read_strings(kExpectedModes);

  std::vector<std::string> kinds;
  std::vector<double> coupled;
  if (f.exists("/eigen/coupled_periods")) coupled = f.read("/eigen/coupled_periods");
  if (f.exists("/eigen/coupled_kinds")) kinds = f.read_strings("/eigen/coupled_kinds");
  auto kind_of = [&](std::size_t i) { return i < kinds.size() ? kinds[i] : std::string("unclassified"); };

  if (in.channel == "heave/displacement") {
    in.reference = "heave_period";
    const std::vector<double> th = f.read("/eigen/heave_period");
    if (th.empty() || !(th[0] > 0) || !std::isfinite(th[0]))
      throw InputError(path, "/eigen/heave_period", th.empty() ? "(empty)" : std::to_string(th[0]),
                       "no heave period (rigid soil?): nothing to check the heave channel against");
    in.direct.push_back({"Tc0", th[0], "heave", 0.0});
    return in;
  }
  const std::string radiation = f.attribute_string("/", "radiation");
  if (radiation == "frozen" || radiation == "none") {
    // The run must reproduce the eigenvalues of the matrices it integrated.
    in.reference = "frozen_periods";
    const std::vector<double> tf = f.read("/eigen/frozen_periods");
    std::vector<std::string> labels;
    if (f.exists("/eigen/frozen_labels")) labels = f.read_strings("/eigen/frozen_labels");
    for (std::size_t i = 0; i < tf.size(); ++i) {
      const std::string label = i < labels.size() ? labels[i] : "Tc" + std::to_string(i + 1);
      if (label == "Tc0" || !(tf[i] > 0)) continue;  // heave is decoupled from the horizontal channels
      const std::size_t n = frozen_label_number(path, label);
      in.direct.push_back({label, tf[i], kind_of(n - 1), n - 1 < coupled.size() ? coupled[n - 1] : 0.0});
    }
  } else {
    in.reference = "coupled_periods";
    if (coupled.empty())
      throw InputError(path, "/eigen/coupled_periods", "(missing)", "needed for a run with radiation");
    for (std::size_t i = 0; i < coupled.size(); ++i)
      in.direct.push_back({"Tc" + std::to_string(i + 1), coupled[i], kind_of(i), 0.0});
  }
  return in;
}

std::vector<double> column(const VerificationReport& r, double ModeCheck::*field) {
  std::vector<double> v;
  for (const ModeCheck& m : r.modes) v.push_back(m.*field);
  return v;
}
std::vector<double> flags(const VerificationReport& r, bool ModeCheck::*field) {
  std::vector<double> v;
  for (const ModeCheck& m : r.modes) v.push_back(m.*field ? 1.0 : 0.0);
  return v;
}
std::vector<std::string> texts(const VerificationReport& r, std::string ModeCheck::*field) {
  std::vector<std::string> v;
  for (const ModeCheck& m : r.modes) v.push_back(m.*field);
  return v;
}

void write_report(const std::string& path, const VerificationReport& r) {
  Hdf5File f(path, Hdf5File::Mode::Amend);
  f.write("/spectrum/frequency", r.spectrum.frequency, "Hz", "frequency grid k / (M dt) of the spectrum");
  f.write("/spectrum/amplitude", r.spectrum.amplitude, r.units,
          "one-sided amplitude spectrum of /" + r.channel + " (mean removed, Hann, 4x zero padding)");
  f.attribute("/spectrum/amplitude", "channel", r.channel);
  f.attribute("/spectrum/amplitude", "bin_width", r.bin_width);
  f.write_strings("/verification/label", texts(r, &ModeCheck::label), "mode per row: Tc0 heave, Tc1, ...");
  f.write_strings("/verification/kind", texts(r, &ModeCheck::kind), "structural | sloshing | mixed | heave");
  f.write("/verification/direct_period", column(r, &ModeCheck::direct_period), "s",
          "the direct eigenperiod the mode is checked against (see the group's reference attribute)");
  f.write("/verification/coupled_period", column(r, &ModeCheck::coupled_period), "s",
          "the coupled period (58) of the mode when the reference is another one; 0: not given");
  f.write("/verification/fft_period", column(r, &ModeCheck::fft_period), "s",
          "refined FFT peak period; 0: no peak");
  f.write("/verification/pencil_period", column(r, &ModeCheck::pencil_period), "s",
          "matrix pencil undamped period 2 pi / |s|; 0: none");
  f.write("/verification/fft_relative_difference", column(r, &ModeCheck::fft_relative), "1",
          "(fft - direct) / direct");
  f.write("/verification/fft_bin_offset", column(r, &ModeCheck::fft_bins), "1",
          "|f_fft - f_direct sqrt(1 - zeta^2)| / bin width (must be <= fft_allowed_bins)");
  f.write("/verification/fft_allowed_bins", column(r, &ModeCheck::fft_allowed_bins), "1",
          "the FFT's allowance: a quarter bin widened by the mode's decay and its neighbours' leakage");
  f.write("/verification/pencil_relative_difference", column(r, &ModeCheck::pencil_relative), "1",
          "(pencil - direct) / direct (must be within the tolerance)");
  f.write("/verification/damping_ratio", column(r, &ModeCheck::damping_ratio), "1", "matrix pencil zeta");
  f.write("/verification/amplitude", column(r, &ModeCheck::amplitude), r.units, "FFT peak amplitude");
  f.write("/verification/expected", flags(r, &ModeCheck::expected), "1", "1: the scenario expects the mode");
  f.write("/verification/passed", flags(r, &ModeCheck::passed), "1", "1: pass, 0: fail");
  f.write_strings("/verification/note", texts(r, &ModeCheck::note), "why the mode failed");
  f.attribute("/verification", "channel", r.channel);
  f.attribute("/verification", "reference", "/eigen/" + r.reference);
  f.attribute("/verification", "tolerance", r.tolerance);
  f.attribute("/verification", "record_length", r.record_length);
  f.attribute("/verification", "bin_width", r.bin_width);
  f.attribute("/verification", "log_decrement_damping", r.log_decrement_damping);
  f.attribute("/verification", "passed", r.passed ? "true" : "false");
  f.attribute("/verification", "note", r.note);
  f.attribute("/verification", "preprocessing", r.preprocessing);
  f.commit();
}

}  // namespace

VerificationReport verify_file(const std::string& path, const VerifyRequest& rq) {
  const FileInput in = read_input(path, rq);
  VerificationOptions o;
  o.tolerance = in.tolerance;
  o.peak_threshold = rq.peak_threshold;
  VerificationReport r;
  try {
    r = verify_record(in.time, in.record, in.direct, in.expected, o);
  } catch (const InputError& e) {
    // The spectral stage does not know the file; every message of verify names it.
    const std::string what = e.what();
    if (what.find(path) != std::string::npos) throw;
    throw InputError(path + ": " + what);
  }
  r.channel = in.channel;
  r.reference = in.reference;
  r.units = in.units;
  r.preprocessing = in.preprocessing;
  if (rq.write) write_report(path, r);
  return r;
}

}  // namespace monotower::spectral
