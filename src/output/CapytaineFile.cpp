// Capytaine-style NetCDF-4 (HDF5 with dimension scales) writer and reader (output/ExchangeFiles.hpp;
// capytaine src/capytaine/io/xarray.py: separate_complex_values puts the `complex` dimension first,
// coordinates ['re', 'im']; dof names are strings; g, rho, water_depth, forward_speed scalar coordinates).
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "output/ExchangeFiles.hpp"
#include "output/Hdf5File.hpp"

namespace monotower {
namespace {
// Non-dimension coordinates, as xarray records them on each variable.
constexpr const char* kCoordinates = "period wavenumber wavelength freq g rho water_depth forward_speed";
}  // namespace

void write_capytaine(const ExchangeTable& t, const std::string& path, const ExchangeFileInfo& info) {
  const std::size_t nf = t.omega.size(), N = t.dofs.size();
  Hdf5File f(path);
  std::vector<std::string> names;
  for (const auto& d : t.dofs) names.push_back(d.name);
  f.write_array("/omega", {nf}, t.omega, "rad/s", "Angular frequency");
  f.write_strings("/radiating_dof", names, "Radiating degree of freedom");
  f.write_strings("/influenced_dof", names, "Influenced degree of freedom");
  f.write_array("/wave_direction", {1}, {0.0}, "rad", "Direction of the incoming waves (along x)");
  f.write_strings("/complex", {"re", "im"}, "Real and imaginary parts");
  for (const char* dim : {"omega", "radiating_dof", "influenced_dof", "wave_direction", "complex"})
    f.make_dimension_scale(std::string("/") + dim, dim);
  std::vector<double> period, wavelength, freq;
  for (std::size_t k = 0; k < nf; ++k) {
    period.push_back(2 * kPi / t.omega[k]);
    wavelength.push_back(2 * kPi / t.wavenumber[k]);
    freq.push_back(t.omega[k] / (2 * kPi));
  }
  f.write_array("/period", {nf}, period, "s", "Wave period");
  f.write_array("/wavenumber", {nf}, t.wavenumber, "rad/m", "Wave number (finite depth)");
  f.write_array("/wavelength", {nf}, wavelength, "m", "Wave length");
  f.write_array("/freq", {nf}, freq, "Hz", "Frequency");
  for (const char* v : {"/period", "/wavenumber", "/wavelength", "/freq"}) f.attach_dimension(v, "/omega", 0);
  f.write_array("/g", {}, {t.g}, "m/s^2", "Gravity acceleration");
  f.write_array("/rho", {}, {t.rho}, "kg/m^3", "Water density");
  f.write_array("/water_depth", {}, {t.depth}, "m", "Water depth");
  f.write_array("/forward_speed", {}, {0.0}, "m/s", "Forward speed");

  std::vector<double> a, b;  // (omega, radiating_dof j, influenced_dof i) = A(i, j)
  for (std::size_t k = 0; k < nf; ++k)
    for (std::size_t j = 0; j < N; ++j)
      for (std::size_t i = 0; i < N; ++i) {
        a.push_back(t.added_mass[k](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
        b.push_back(t.damping[k](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
      }
  f.write_array("/added_mass", {nf, N, N}, a, "kg, kg m, kg m^2", "Added mass");
  f.write_array("/radiation_damping", {nf, N, N}, b, "kg/s, kg m/s, kg m^2/s", "Radiation damping");
  std::vector<double> x;  // (complex, omega, wave_direction, influenced_dof), e^{-i omega t}
  for (int part = 0; part < 2; ++part)
    for (std::size_t k = 0; k < nf; ++k)
      for (std::size_t i = 0; i < N; ++i) {
        const std::complex<double> v = t.excitation[k](static_cast<Eigen::Index>(i));
        x.push_back(part == 0 ? v.real() : v.imag());
      }
  f.write_array(
      "/excitation_force", {2, nf, 1, N}, x, "N/m, N m/m",
      "Excitation force per metre of wave amplitude (Haskind relation), time factor e^{-i omega t}");
  std::vector<double> c;  // (influenced_dof, radiating_dof)
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j)
      c.push_back(t.hydrostatic(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
  f.write_array(
      "/hydrostatic_stiffness", {N, N}, c, "N/m, N, N m",
      "Hydrostatic stiffness: heave only (buoyancy's effect on bending is in the beam's axial force)");
  for (const char* v : {"/added_mass", "/radiation_damping"}) {
    f.attach_dimension(v, "/omega", 0);
    f.attach_dimension(v, "/radiating_dof", 1);
    f.attach_dimension(v, "/influenced_dof", 2);
    f.attribute(v, "coordinates", kCoordinates);
  }
  f.attach_dimension("/excitation_force", "/complex", 0);
  f.attach_dimension("/excitation_force", "/omega", 1);
  f.attach_dimension("/excitation_force", "/wave_direction", 2);
  f.attach_dimension("/excitation_force", "/influenced_dof", 3);
  f.attribute("/excitation_force", "coordinates", kCoordinates);
  f.attach_dimension("/hydrostatic_stiffness", "/influenced_dof", 0);
  f.attach_dimension("/hydrostatic_stiffness", "/radiating_dof", 1);
  f.attribute("/hydrostatic_stiffness", "coordinates", "g rho water_depth forward_speed");
  write_exchange_attributes(f, info, t.reference_z);
  f.attribute("/", "time_convention",
              "Re{X e^{-i omega t}} (Capytaine's), the wave elevation Re{e^{-i omega t}} at x = 0");
  f.commit();
}

ForeignHydro read_capytaine(const std::string& path) {
  Hdf5Reader r(path);
  ForeignHydro f;
  f.format = "capytaine";
  f.source = path;
  const std::vector<double> omega = r.read("/omega");
  const std::vector<std::string> rad = r.read_labels("/radiating_dof"),
                                 infl = r.read_labels("/influenced_dof");
  if (rad != infl)
    throw InputError(path, "/radiating_dof", "differs from /influenced_dof", "the same DOFs both ways");
  f.dof_names = rad;
  const std::size_t N = rad.size(), nf = omega.size();
  auto axes = [&](const std::string& v, const std::vector<std::string>& want) {
    const std::vector<std::string> have = r.dimension_names(v);
    std::vector<std::size_t> at;
    for (const auto& w : want) {
      std::size_t k = 0;
      while (k < have.size() && have[k] != w) ++k;
      if (k == have.size())
        throw InputError(path, v, "dimensions without " + w, "Capytaine's layout (dimension scales by name)");
      at.push_back(k);
    }
    return at;
  };
  std::vector<std::size_t> d;
  const std::vector<double> A = r.read_array("/added_mass", d), B = r.read_array("/radiation_damping", d);
  const auto ax = axes("/added_mass", {"omega", "radiating_dof", "influenced_dof"});
  std::vector<std::size_t> stride(d.size(), 1);
  for (std::size_t k = d.size(); k-- > 1;) stride[k - 1] = stride[k] * d[k];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::size_t> keep;
  for (std::size_t k = 0; k < nf; ++k)
    if (omega[k] > 0 && std::isfinite(omega[k])) keep.push_back(k);
  for (std::size_t k : keep) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Constant(N, N, nan), b = a;
    for (std::size_t j = 0; j < N; ++j)
      for (std::size_t i = 0; i < N; ++i) {
        const std::size_t at = k * stride[ax[0]] + j * stride[ax[1]] + i * stride[ax[2]];
        a(i, j) = A[at];
        b(i, j) = B[at];
      }
    f.omega.push_back(omega[k]);
    f.added_mass.push_back(a);
    f.damping.push_back(b);
  }
  if (r.exists("/excitation_force")) {
    std::vector<std::size_t> dx;
    const std::vector<double> X = r.read_array("/excitation_force", dx);
    const auto xa = axes("/excitation_force", {"complex", "omega", "wave_direction", "influenced_dof"});
    std::vector<std::size_t> sx(dx.size(), 1);
    for (std::size_t k = dx.size(); k-- > 1;) sx[k - 1] = sx[k] * dx[k];
    const std::vector<double> dir = r.read("/wave_direction");
    std::size_t h = dir.size();
    for (std::size_t k = 0; k < dir.size(); ++k)
      if (std::abs(dir[k]) < 1e-9) h = k;
    if (h < dir.size())
      for (std::size_t k : keep) {
        Eigen::VectorXcd x(N);
        for (std::size_t i = 0; i < N; ++i) {
          const std::size_t at = k * sx[xa[1]] + h * sx[xa[2]] + i * sx[xa[3]];
          x(i) = {X[at], X[at + sx[xa[0]]]};  // complex = [re, im]
        }
        f.excitation.push_back(x);
      }
  }
  return f;
}

ForeignHydro read_foreign_hydro(const std::string& path, double rho, double g, double ulen) {
  {  // NetCDF-3 (classic, 64-bit offset) starts with "CDF\1" or "CDF\2" (Capytaine writes it without netCDF4)
    std::ifstream in(path, std::ios::binary);
    char magic[4] = {0, 0, 0, 0};
    if (in.read(magic, 4) && magic[0] == 'C' && magic[1] == 'D' && magic[2] == 'F' &&
        (magic[3] == 1 || magic[3] == 2))
      throw InputError(
          path, "(file)", "NetCDF-3 (classic)",
          "need NetCDF-4 (HDF5): convert it with `nccopy -k nc4 FILE OUT.nc` (Debian netcdf-bin) or "
          "xarray.open_dataset(FILE).to_netcdf(OUT, engine=\"h5netcdf\")");
  }
  const bool h5 =
      path.size() > 3 && (path.rfind(".h5") == path.size() - 3 || path.rfind(".nc") == path.size() - 3);
  if (!h5) return read_wamit(path, rho, g, ulen);
  Hdf5Reader r(path);
  if (r.exists("/simulation_parameters")) return read_bemio(path);
  if (r.exists("/added_mass")) return read_capytaine(path);
  throw InputError(path, "(file)", "an HDF5 file",
                   "neither BEMIO (/simulation_parameters) nor Capytaine (/added_mass)");
}

}  // namespace monotower
