// verify --waves; see WaveCheck.hpp.
#include "spectral/WaveCheck.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "output/Hdf5File.hpp"
#include "output/SimulationOutput.hpp"

namespace monotower::spectral {
namespace {
using cd = std::complex<double>;

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};

// One-sided Welch PSD in omega (m^2 s/rad for m): Hann segments of length n, 50 % overlap.
std::vector<double> welch(const std::vector<double>& y, std::size_t first, std::size_t n, double dt,
                          int& segments) {
  std::unique_ptr<double, FftwFree> in(static_cast<double*>(fftw_malloc(sizeof(double) * n)));
  std::unique_ptr<fftw_complex, FftwFree> out(
      static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * (n / 2 + 1))));
  fftw_plan plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), in.get(), out.get(), FFTW_ESTIMATE);
  std::vector<double> window(n), psd(n / 2 + 1, 0.0);
  double w2 = 0;
  for (std::size_t k = 0; k < n; ++k) {
    window[k] = 0.5 * (1 - std::cos(2 * kPi * static_cast<double>(k) / static_cast<double>(n)));
    w2 += window[k] * window[k];
  }
  segments = 0;
  for (std::size_t s = first; s + n <= y.size(); s += n / 2) {
    double mean = 0;
    for (std::size_t k = 0; k < n; ++k) mean += y[s + k];
    mean /= static_cast<double>(n);
    for (std::size_t k = 0; k < n; ++k) in.get()[k] = window[k] * (y[s + k] - mean);
    fftw_execute(plan);
    for (std::size_t j = 0; j <= n / 2; ++j)
      psd[j] += out.get()[j][0] * out.get()[j][0] + out.get()[j][1] * out.get()[j][1];
    ++segments;
  }
  fftw_destroy_plan(plan);
  // sum_j PSD_j d_omega = variance: PSD = 2 |Y|^2 dt / (2 pi sum w^2) per segment (j = 0, n/2 once).
  for (std::size_t j = 0; j <= n / 2; ++j)
    psd[j] *= (j == 0 || j == n / 2 ? 1.0 : 2.0) * dt / (2 * kPi * w2 * std::max(segments, 1));
  return psd;
}

void check_regular(const std::string& path, WaveCheckReport& rep, const std::vector<double>& t, double w,
                   cd c, const std::string& channel, const std::vector<double>& y, cd h) {
  const double period = 2 * kPi / w, end = t.back();
  const double periods = std::floor(end / 3 / period);
  if (periods < 3)
    throw InputError(path, "/time", std::to_string(end) + " s",
                     "too short for a steady state: run at least 9 wave periods");
  const double start = end - periods * period;
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < start - 1e-9) continue;
    const Eigen::Vector3d a(std::cos(w * t[i]), std::sin(w * t[i]), 1.0);
    ata += a * a.transpose();
    atb += a * y[i];
  }
  const Eigen::Vector3d x = ata.ldlt().solve(atb);
  // y = Re{Y e^{-i w t}} = Re Y cos + Im Y sin.
  const cd measured(x[0], x[1]), expected = h * c;
  const double amp_err = std::abs(measured) / std::abs(expected) - 1;
  const double phase = std::arg(measured / expected) * 180 / kPi;
  rep.rows.push_back({channel, "amplitude", std::abs(measured), std::abs(expected), amp_err, 0.005, "m",
                      std::abs(amp_err) <= 0.005});
  rep.rows.push_back({channel, "phase (deg)", std::arg(measured) * 180 / kPi, std::arg(expected) * 180 / kPi,
                      phase, 1.0, "deg", std::abs(phase) <= 1.0});
  rep.notes.push_back(channel + ": steady state fitted over t = " + std::to_string(start) + " .. " +
                      std::to_string(end) + " s (" + std::to_string(static_cast<int>(periods)) + " periods)");
}

void check_irregular(WaveCheckReport& rep, const std::vector<double>& t, const std::vector<double>& om,
                     const std::vector<cd>& c, const std::string& channel, const std::vector<double>& y,
                     const std::vector<cd>& h, double skip) {
  const double dt = t[1] - t[0];
  const std::size_t first = static_cast<std::size_t>(std::ceil(skip / dt));
  if (first + 64 >= y.size()) return;
  // Response line spectrum e_j = |H_j c_j|^2 / 2 (m^2 per component).
  std::vector<double> e(om.size());
  double var = 0;
  for (std::size_t j = 0; j < om.size(); ++j) var += e[j] = 0.5 * std::norm(h[j] * c[j]);
  double mean = 0, s2 = 0;
  const double count = static_cast<double>(y.size() - first);
  for (std::size_t i = first; i < y.size(); ++i) mean += y[i];
  mean /= count;
  for (std::size_t i = first; i < y.size(); ++i) s2 += (y[i] - mean) * (y[i] - mean);
  s2 /= count;
  // Var(s^2) = (2 pi / T) int S_y^2 d omega with S_y = e_j / d omega_j.
  double int_s2 = 0;
  for (std::size_t j = 0; j < om.size(); ++j) {
    const double dw = j + 1 < om.size() ? om[j + 1] - om[j] : om[j] - om[j - 1];
    int_s2 += e[j] * e[j] / dw;
  }
  const double window = count * dt;
  const double rel_std = 0.5 * std::sqrt(2 * kPi / window * int_s2) / var;  // of s, not s^2
  const double std_err = std::sqrt(s2) / std::sqrt(var) - 1;
  rep.rows.push_back({channel, "standard deviation", std::sqrt(s2), std::sqrt(var), std_err, 3 * rel_std, "m",
                      std::abs(std_err) <= 3 * rel_std});
  // Welch over segments of ~ window / 12 (a power of two in samples).
  std::size_t n = 256;
  while (static_cast<double>(2 * n) * dt < window / 6) n *= 2;
  int segments = 0;
  const std::vector<double> psd = welch(y, first, n, dt, segments);
  const double d_omega = 2 * kPi / (static_cast<double>(n) * dt);
  // Bands of >= 10 % of the response variance; each band's Welch integral against its components.
  double acc = 0, band_lo = 0;
  std::size_t j0 = 0;
  int bands = 0;
  double worst = 0, worst_limit = 1;
  for (std::size_t j = 0; j < om.size(); ++j) {
    acc += e[j];
    // A band holds >= 10 % of the variance and spans >= 8 Welch bins (so that leakage stays at its edges).
    if ((acc < 0.1 * var || om[j] - band_lo < 8 * d_omega) && j + 1 < om.size()) continue;
    const double band_hi = j + 1 < om.size() ? 0.5 * (om[j] + om[j + 1]) : om[j] + d_omega;
    double welch_sum = 0;
    int bins = 0;
    for (std::size_t b = 1; b < psd.size(); ++b) {
      const double wb = static_cast<double>(b) * d_omega;
      if (wb >= band_lo && wb < band_hi) welch_sum += psd[b] * d_omega, ++bins;
    }
    if (bins >= 2) {
      // Leakage: a Hann window spreads each line over +-2 bins; at each band edge the share of the band's
      // variance within 2 bins of it can move across (bounded by the edge lines' share).
      double edge = 0;
      for (std::size_t k = j0; k <= j; ++k)
        if (om[k] - band_lo < 2 * d_omega || band_hi - om[k] < 2 * d_omega) edge += e[k];
      // Chi-square scatter of K averaged periodograms over the band's effective number of bins
      // B_eff = (sum P_b)^2 / sum P_b^2 of the expected spectrum binned to the Welch grid (a resonant
      // peak one bin wide has B_eff ~ 1 however wide the band).
      std::vector<double> binned(psd.size(), 0.0);
      for (std::size_t k = j0; k <= j; ++k) {
        const std::size_t b = static_cast<std::size_t>(std::llround(om[k] / d_omega));
        if (b < binned.size()) binned[b] += e[k];
      }
      double sum = 0, sum2 = 0;
      for (double v : binned) sum += v, sum2 += v * v;
      const double b_eff = sum2 > 0 ? std::min<double>(bins, sum * sum / sum2) : bins;
      const double limit = 3.0 / std::sqrt(static_cast<double>(segments) * b_eff) + 0.5 * edge / acc;
      const double err = welch_sum / acc - 1;
      if (std::abs(err) / limit > std::abs(worst) / worst_limit) worst = err, worst_limit = limit;
      ++bands;
    }
    band_lo = band_hi, acc = 0, j0 = j + 1;
  }
  rep.rows.push_back({channel, "Welch band variance (worst band)", 1 + worst, 1, worst, worst_limit, "1",
                      std::abs(worst) <= worst_limit});
  rep.notes.push_back(
      channel + ": " + std::to_string(bands) + " bands (>= 10 % of the variance, >= 8 bins), Welch " +
      std::to_string(segments) + " Hann segments of " + std::to_string(n) + " samples (" +
      std::to_string(static_cast<double>(n) * dt) + " s), from t = " + std::to_string(skip) + " s");
}
}  // namespace

std::vector<cd> read_complex_rows(const Hdf5Reader& f, const std::string& name) {
  const Eigen::MatrixXd m = f.read_matrix(name);
  std::vector<cd> v;
  for (Eigen::Index i = 0; i < m.rows(); ++i) v.emplace_back(m(i, 0), m.cols() > 1 ? m(i, 1) : 0.0);
  return v;
}

bool WaveCheckReport::passed() const {
  return std::all_of(rows.begin(), rows.end(), [](const WaveCheckRow& r) { return r.passed; }) &&
         !rows.empty();
}

WaveCheckReport check_waves(const std::string& path) {
  Hdf5Reader f(path);
  require_simulate_output(f, path, "verify --waves");
  if (!f.exists("/wave/elevation"))
    throw InputError(path, "/wave/elevation", "(missing)",
                     "verify --waves needs the output of a run with [waves]");
  WaveCheckReport rep;
  rep.kind = f.attribute_string("/wave/elevation", "kind");
  const std::vector<double> t = f.read("/time");
  const std::vector<double> om = f.read("/wave/components/omega");
  const std::vector<cd> c = read_complex_rows(f, "/wave/components/amplitude");
  const double ramp = f.attribute_double("/wave/elevation", "ramp");
  std::vector<std::pair<std::string, std::string>> channels = {{"tip_displacement", "/tip/displacement"}};
  // Heave only where the run moves in heave (the transfer function is zero on rigid soil).
  const std::vector<cd> hh = read_complex_rows(f, "/wave/transfer_function/heave_displacement");
  if (std::any_of(hh.begin(), hh.end(), [](cd v) { return std::abs(v) > 0; }))
    channels.push_back({"heave_displacement", "/heave/displacement"});
  // The base loads from the soil reactions (/loads, elastic soil) against their transfer functions.
  if (f.exists("/loads/base_shear") && f.exists("/wave/transfer_function/base_shear")) {
    channels.push_back({"base_shear", "/loads/base_shear"});
    channels.push_back({"overturning_moment", "/loads/overturning_moment"});
  }
  for (const auto& [name, dataset] : channels) {
    const std::vector<double> y = f.read(dataset);
    const std::vector<cd> h = read_complex_rows(f, "/wave/transfer_function/" + name);
    if (rep.kind == "regular")
      check_regular(path, rep, t, om[0], c[0], name, y, h[0]);
    else
      check_irregular(rep, t, om, c, name, y, h, ramp + 0.1 * t.back());
  }
  return rep;
}

}  // namespace monotower::spectral
