// BEMIO .h5 writer and reader (output/ExchangeFiles.hpp; WEC-Sim source/functions/BEMIO/writeBEMIOH5.m and
// readBEMIOH5.m). MATLAB's h5write stores an array of MATLAB size (a, b, c) with C-order dimensions
// (c, b, a), and writeBEMIOH5 permutes A(m, N, Nf) to (Nf, N, m) first, so the C-order (h5py) layout is
// A(i, j, f) at [i][j][f]; vectors (MATLAB rows 1 x n) appear as n x 1.
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "output/ExchangeFiles.hpp"
#include "output/Hdf5File.hpp"

namespace monotower {
namespace {

using Stack = std::vector<Eigen::MatrixXd>;

// (rows, cols, count) in C order from count matrices, each entry scaled by factor(k).
template <class Factor>
std::vector<double> cube(const Stack& s, Eigen::Index rows, Eigen::Index cols, const Factor& factor) {
  std::vector<double> v;
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j)
      for (std::size_t k = 0; k < s.size(); ++k) v.push_back(s[k](i, j) * factor(k));
  return v;
}

std::vector<double> column(const std::vector<double>& x) { return x; }

}  // namespace

void write_bemio(const ExchangeTable& t, const std::string& path, const ExchangeFileInfo& info) {
  const auto n = static_cast<Eigen::Index>(t.dofs.size());
  const std::size_t nf = t.omega.size(), N = t.dofs.size();
  Hdf5File f(path);
  const double rg = t.rho * t.g;
  std::vector<double> period;
  for (double w : t.omega) period.push_back(2 * kPi / w);
  const std::string sp = "/simulation_parameters/";
  f.write_array(sp + "scaled", {1, 1}, {0.0}, "1",
                "0: the coefficients are not Froude-scaled (WEC-Sim bemioFlag)");
  f.write_array(sp + "g", {1, 1}, {t.g}, "m/s^2", "Gravitational acceleration");
  f.write_array(sp + "rho", {1, 1}, {t.rho}, "kg/m^3", "Water density");
  f.write_array(sp + "T", {nf, 1}, period, "s", "Wave periods");
  f.write_array(sp + "w", {nf, 1}, column(t.omega), "rad/s", "Wave frequencies");
  f.write_array(sp + "water_depth", {1, 1}, {t.depth}, "m", "Water depth");
  f.write_array(sp + "wave_dir", {1, 1}, {0.0}, "deg", "Wave direction (along the tower's motion plane)");
  f.write_strings("/bem_data/code", {info.software}, "BEM code: the exact axisymmetric Trefftz solution");
  f.attribute("/bem_data/code", "units", "");
  const std::string pr = "/body1/properties/";
  f.write_strings(pr + "name", {info.model_name}, "Body name (the model)");
  f.attribute(pr + "name", "units", "");
  f.write_array(pr + "body_number", {1, 1}, {1.0}, "1", "Number of the body");
  f.write_array(
      pr + "cg", {3, 1}, {0.0, 0.0, t.reference_z}, "m",
      "Reference point of the coefficients (the rotations' centre; not the tower's centre of gravity, "
      "which WEC-Sim's body(1).centerGravity must give)");
  f.write_array(pr + "cb", {3, 1}, {0.0, 0.0, t.buoyancy_centre_z}, "m",
                "Centre of buoyancy of the wetted tower");
  f.write_array(pr + "disp_vol", {1, 1}, {t.displaced_volume}, "m^3",
                "Displaced volume (pi R_e^2 below the still-water level)");
  f.write_array(pr + "dof", {1, 1}, {double(N)}, "1",
                "Degrees of freedom (6 rigid + generalised body modes)");
  f.write_array(pr + "dof_start", {1, 1}, {1.0}, "1", "First degree of freedom of the body");
  f.write_array(pr + "dof_end", {1, 1}, {double(N)}, "1", "Last degree of freedom of the body");
  const std::string hc = "/body1/hydro_coeffs/";
  f.write_array(
      hc + "linear_restoring_stiffness", {N, N},
      cube(Stack{t.hydrostatic}, n, n, [&](std::size_t) { return 1.0 / rg; }), "m^2, m^3, m^4",
      "Hydrostatic stiffness matrix / (rho g): heave only (buoyancy's effect on bending is in the beam)");
  f.write_array(hc + "added_mass/all", {N, N, nf},
                cube(t.added_mass, n, n, [&](std::size_t) { return 1 / t.rho; }), "m^3, m^4, m^5",
                "Added mass / rho, (i, j, omega)");
  f.write_array(hc + "added_mass/inf_freq", {N, N},
                cube(Stack{t.added_mass_infinity}, n, n, [&](std::size_t) { return 1 / t.rho; }),
                "m^3, m^4, m^5", "Infinite frequency added mass / rho");
  f.write_array(hc + "radiation_damping/all", {N, N, nf},
                cube(t.damping, n, n, [&](std::size_t k) { return 1 / (t.rho * t.omega[k]); }),
                "m^3, m^4, m^5", "Radiation damping / (rho omega), (i, j, omega)");
  if (!t.kernel.empty()) {
    f.write_array(hc + "radiation_damping/impulse_response_fun/K", {N, N, t.kernel.size()},
                  cube(t.kernel, n, n, [&](std::size_t) { return 1 / t.rho; }), "m^3/s^2, m^4/s^2, m^5/s^2",
                  "Impulse response function K(t) / rho = (2/pi) int B(omega)/rho cos(omega t) domega");
    f.write_array(hc + "radiation_damping/impulse_response_fun/t", {t.kernel_time.size(), 1}, t.kernel_time,
                  "s", "Time vector for the impulse response function");
    f.write_array(hc + "radiation_damping/impulse_response_fun/w", {t.kernel_omega.size(), 1}, t.kernel_omega,
                  "rad/s", "Frequencies used to compute the impulse response function");
  }
  // Excitation (m, Nh = 1, Nf), WAMIT's time factor e^{+i omega t}: conj of monotower's X.
  std::vector<double> re, im, mag, ph;
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t k = 0; k < nf; ++k) {
      const std::complex<double> x = std::conj(t.excitation[k](static_cast<Eigen::Index>(i))) / rg;
      re.push_back(x.real());
      im.push_back(x.imag());
      mag.push_back(std::abs(x));
      ph.push_back(std::arg(x));
    }
  const std::string units = "m^2 (force), m^3 (moment)";
  f.write_array(hc + "excitation/re", {N, 1, nf}, re, units,
                "Real component of excitation force / (rho g), e^{+i omega t}");
  f.write_array(hc + "excitation/im", {N, 1, nf}, im, units,
                "Imaginary component of excitation force / (rho g)");
  f.write_array(hc + "excitation/mag", {N, 1, nf}, mag, units, "Magnitude of excitation force / (rho g)");
  f.write_array(hc + "excitation/phase", {N, 1, nf}, ph, "rad",
                "Phase angle of excitation force (WAMIT's convention)");
  write_exchange_attributes(f, info, t.reference_z);
  f.commit();
}

void write_exchange_attributes(Hdf5File& f, const ExchangeFileInfo& info, double reference_z) {
  f.attribute("/", "software", info.software);
  f.attribute("/", "model_file", info.model_file);
  f.attribute("/", "body_name", info.model_name);
  f.attribute("/", "reference_point_z", reference_z);
}

ForeignHydro read_bemio(const std::string& path) {
  Hdf5Reader r(path);
  ForeignHydro f;
  f.format = "bemio";
  f.source = path;
  const double rho = r.read("/simulation_parameters/rho").at(0), g = r.read("/simulation_parameters/g").at(0);
  f.omega = r.read("/simulation_parameters/w");
  std::vector<std::size_t> d;
  const std::vector<double> A = r.read_array("/body1/hydro_coeffs/added_mass/all", d);
  const std::size_t nf = f.omega.size();
  if (d.size() != 3 || d[2] != nf || d[0] > d[1])
    throw InputError(path, "/body1/hydro_coeffs/added_mass/all", fmt::format("rank {}", d.size()),
                     fmt::format("need (m, N, Nf) with Nf = {} (writeBEMIOH5 layout)", nf));
  const std::size_t m = d[0], N = d[1];
  std::vector<std::size_t> db, dx, dinf;
  const std::vector<double> B = r.read_array("/body1/hydro_coeffs/radiation_damping/all", db);
  if (db != d)
    throw InputError(path, "/body1/hydro_coeffs/radiation_damping/all", "another shape", "as added_mass/all");
  for (std::size_t k = 0; k < m; ++k)
    f.dof_names.push_back(k < 6 ? rigid_dof_names()[k] : fmt::format("mode_{}", k + 1));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < nf; ++k) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Constant(m, m, nan), b = a;
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t j = 0; j < m; ++j) {
        a(i, j) = A[(i * N + j) * nf + k] * rho;
        b(i, j) = B[(i * N + j) * nf + k] * rho * f.omega[k];
      }
    f.added_mass.push_back(a);
    f.damping.push_back(b);
  }
  const std::vector<double> inf = r.read_array("/body1/hydro_coeffs/added_mass/inf_freq", dinf);
  if (dinf.size() == 2 && dinf[0] == m && dinf[1] == N) {
    f.added_mass_infinity.resize(m, m);
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t j = 0; j < m; ++j) f.added_mass_infinity(i, j) = inf[i * N + j] * rho;
  }
  const std::vector<double> re = r.read_array("/body1/hydro_coeffs/excitation/re", dx),
                            im = r.read_array("/body1/hydro_coeffs/excitation/im", dx);
  std::vector<std::size_t> dw;
  const std::vector<double> dir = r.read_array("/simulation_parameters/wave_dir", dw);
  std::size_t h = dir.size();
  for (std::size_t k = 0; k < dir.size(); ++k)
    if (std::abs(dir[k]) < 1e-9) h = k;
  if (dx.size() == 3 && dx[0] == m && dx[2] == nf && h < dx[1]) {
    const std::size_t nh = dx[1];
    for (std::size_t k = 0; k < nf; ++k) {
      Eigen::VectorXcd x(m);
      for (std::size_t i = 0; i < m; ++i) {
        const std::size_t at = (i * nh + h) * nf + k;
        x(i) = std::conj(std::complex<double>(re[at], im[at])) * (rho * g);  // to e^{-i omega t}
      }
      f.excitation.push_back(x);
    }
  }
  return f;
}

}  // namespace monotower
