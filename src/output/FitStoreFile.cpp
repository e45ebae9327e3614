#include "output/FitStoreFile.hpp"

#include <array>
#include <filesystem>
#include <iostream>

#include "output/Hdf5File.hpp"

namespace monotower {

namespace {
// The scalars of a fit, in this order, as /fit/scalars (pointers to const to write them, to set to read).
template <class Fit>
auto scalars_of(Fit& f) {
  return std::array<decltype(&f.era_dt), 6>{&f.era_dt,          &f.fit_error,        &f.max_pole_real,
                                            &f.min_damping_eig, &f.max_damping_norm, &f.min_damping_omega};
}
}  // namespace

std::optional<RadiationStateSpace> FitStoreFile::load(const std::string& key) const {
  const std::string path = path_of(key);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  try {
    Hdf5Reader r(path);
    RadiationStateSpace f;
    f.A = r.read_matrix("/fit/A");
    f.B = r.read_matrix("/fit/B");
    f.C = r.read_matrix("/fit/C");
    const std::vector<double> s = r.read("/fit/scalars"), flags = r.read("/fit/flags");
    auto targets = scalars_of(f);
    if (s.size() != targets.size() || flags.size() != 3) return std::nullopt;
    for (std::size_t i = 0; i < s.size(); ++i) *targets[i] = s[i];
    f.order = static_cast<int>(flags[0]);
    f.stable = flags[1] != 0, f.passive = flags[2] != 0;
    if (f.A.rows() != f.order || f.A.cols() != f.order || f.B.rows() != f.order || f.C.cols() != f.order)
      return std::nullopt;
    if (r.exists("/fit/hankel_sv")) f.hankel_sv = r.read("/fit/hankel_sv");
    if (r.exists("/fit/report")) f.report = r.read_strings("/fit/report");
    return f;
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged entry: fitted again and rewritten
  }
}

void FitStoreFile::save(const std::string& key, const RadiationStateSpace& fit) const {
  try {
    Hdf5File f(path_of(key));
    std::vector<double> s;
    for (const double* v : scalars_of(fit)) s.push_back(*v);
    f.write("/fit/A", fit.A, "1/s", "state matrix of x' = A x + B v, f_r = C x (RadiationStateSpace)");
    f.write("/fit/B", fit.B, "1", "input matrix (mass-normalised modal velocities)");
    f.write("/fit/C", fit.C, "1/s", "output matrix (mass-normalised modal forces)");
    f.write("/fit/scalars", s, "mixed",
            "era_dt [s], fit_error [1], max_pole_real [1/s], min_damping_eig [1/s], max_damping_norm [1/s], "
            "min_damping_omega [rad/s]");
    f.write("/fit/flags",
            std::vector<double>{double(fit.order), fit.stable ? 1.0 : 0.0, fit.passive ? 1.0 : 0.0}, "1",
            "order, stable, passive");
    if (!fit.hankel_sv.empty()) f.write("/fit/hankel_sv", fit.hankel_sv, "1", "Hankel singular values / s_1");
    if (!fit.report.empty()) f.write_strings("/fit/report", fit.report, "candidates tried");
    f.commit();
  } catch (const std::exception& e) {
    std::cerr << "notice: state-space fit not cached (" << e.what() << ")\n";
  }
}

}  // namespace monotower
