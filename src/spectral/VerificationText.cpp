// Text and JSON forms of the spectral-check report; see VerificationText.hpp.
#include "spectral/VerificationText.hpp"

#include <fmt/format.h>

#include <vector>

#include "output/Json.hpp"

namespace monotower::spectral {
namespace {

std::string period_or_dash(double t) { return t > 0 ? fmt::format("{:.6f}", t) : std::string("-"); }
std::string diff_or_dash(double d, bool have) { return have ? fmt::format("{:+.2e}", d) : std::string("-"); }

}  // namespace

void print_verification(std::ostream& os, const std::string& file, const VerificationReport& r) {
  os << fmt::format("monotower verify {}: /{} ({}), {:.2f} s at {:g} s, FFT bin {:.4e} Hz\n", file, r.channel,
                    r.units, r.record_length, r.dt, r.bin_width);
  if (!r.preprocessing.empty()) os << "record: " << r.preprocessing << "\n";
  os << fmt::format(
      "reference /eigen/{}; the verdict: high-resolution (matrix pencil) period within {:g} relative; the FFT "
      "a coarse check within its allowance (a quarter bin, widened by the decay and the leakage of other "
      "modes)\n\n",
      r.reference, r.tolerance);
  os << fmt::format("  {:<5} {:<12} {:>12} {:>12} {:>10} {:>6} {:>7} {:>12} {:>10} {:>10} {:>10}  {}\n",
                    "mode", "kind", "T_direct[s]", "T_fft[s]", "fft diff", "bins", "allowed", "T_pencil[s]",
                    "pencil dif", "zeta", "amplitude", "result");
  for (const ModeCheck& m : r.modes) {
    std::string result = m.passed ? "pass" : "FAIL";
    if (m.expected) result += " (expected)";
    if (!m.note.empty()) result += ": " + m.note;
    os << fmt::format("  {:<5} {:<12} {:>12.6f} {:>12} {:>10} {:>6} {:>7} {:>12} {:>10} {:>10} {:>10}  {}\n",
                      m.label, m.kind, m.direct_period, period_or_dash(m.fft_period),
                      diff_or_dash(m.fft_relative, m.found),
                      m.found ? fmt::format("{:.3f}", m.fft_bins) : std::string("-"),
                      m.found ? fmt::format("{:.3f}", m.fft_allowed_bins) : std::string("-"),
                      period_or_dash(m.pencil_period), diff_or_dash(m.pencil_relative, m.pencil_period > 0),
                      m.pencil_period > 0 ? fmt::format("{:.2e}", m.damping_ratio) : std::string("-"),
                      m.found ? fmt::format("{:.3e}", m.amplitude) : std::string("-"), result);
  }
  if (r.modes.empty()) os << "  (no spectral peak, no expected mode)\n";
  bool coupled = false;
  for (const ModeCheck& m : r.modes) coupled = coupled || (m.coupled_period > 0 && m.pencil_period > 0);
  if (coupled) {
    os << "\n  against the coupled periods (58):";
    for (const ModeCheck& m : r.modes)
      if (m.coupled_period > 0 && m.pencil_period > 0)
        os << fmt::format("  {} {:.6f} s ({:+.2e})", m.label, m.coupled_period, m.pencil_coupled_relative);
    os << "\n";
  }
  if (r.log_decrement_damping >= 0)
    os << fmt::format("\n  dominant mode, logarithmic decrement: zeta = {:.3e} (damped period {:.6f} s)\n",
                      r.log_decrement_damping, r.log_decrement_period);
  int expected = 0;
  for (const ModeCheck& m : r.modes) expected += m.expected ? 1 : 0;
  os << fmt::format("\nverify: {} ({} modes, {} expected, {} failed){}\n", r.passed ? "PASS" : "FAIL",
                    r.modes.size(), expected, r.failures(), r.note.empty() ? "" : ": " + r.note);
}

std::string verification_json(const std::string& file, const VerificationReport& r) {
  // JSON null where a quantity has no value (issue 24): no coupled period, no FFT peak, no pencil estimate,
  // no logarithmic decrement; the file's datasets keep their 0 / -1 markers (Verification.hpp).
  const auto given = [](bool has, double v) { return has ? JsonObject::number(v) : std::string("null"); };
  std::vector<JsonObject> modes;
  for (const ModeCheck& m : r.modes) {
    const bool fft = m.fft_period > 0, pencil = m.pencil_period > 0, coupled = m.coupled_period > 0;
    JsonObject o;
    o.add("label", m.label)
        .add("kind", m.kind)
        .add("direct_period", m.direct_period)
        .raw("coupled_period", given(coupled, m.coupled_period))
        .raw("fft_period", given(fft, m.fft_period))
        .raw("fft_relative_difference", given(fft, m.fft_relative))
        .raw("fft_bin_offset", given(fft, m.fft_bins))
        .raw("fft_allowed_bins", given(fft, m.fft_allowed_bins))
        .raw("pencil_period", given(pencil, m.pencil_period))
        .raw("pencil_relative_difference", given(pencil, m.pencil_relative))
        .raw("pencil_coupled_relative_difference", given(pencil && coupled, m.pencil_coupled_relative))
        .raw("damping_ratio", given(pencil, m.damping_ratio))
        .raw("amplitude", given(fft, m.amplitude))
        .add("expected", m.expected)
        .add("found", m.found)
        .add("passed", m.passed)
        .add("note", m.note);
    modes.push_back(o);
  }
  const bool decrement = r.log_decrement_damping >= 0;
  JsonObject o;
  o.add("file", file)
      .add("channel", r.channel)
      .add("units", r.units)
      .add("preprocessing", r.preprocessing)
      .add("reference", "/eigen/" + r.reference)
      .add("tolerance", r.tolerance)
      .add("record_length", r.record_length)
      .add("dt", r.dt)
      .add("bin_width", r.bin_width)
      .raw("log_decrement_damping", given(decrement, r.log_decrement_damping))
      .raw("log_decrement_period", given(decrement, r.log_decrement_period))
      .add("modes", modes)
      .add("passed", r.passed)
      .add("note", r.note);
  return o.str();
}

}  // namespace monotower::spectral
