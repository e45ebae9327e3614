// The energy balance of an earthquake run; see GroundCheck.hpp.
#include "spectral/GroundCheck.hpp"

#include <cmath>

#include "core/Errors.hpp"
#include "output/Hdf5File.hpp"

namespace monotower::spectral {

GroundCheckReport check_ground(const std::string& path) {
  const Hdf5Reader f(path);
  for (const char* name :
       {"/time", "/energy/ground_work", "/energy/kinetic", "/energy/potential", "/energy/radiated"})
    if (!f.exists(name)) throw InputError(path, name, "(missing)", "an earthquake run's file holds it");
  const auto t = f.read("/time"), w = f.read("/energy/ground_work"), k = f.read("/energy/kinetic"),
             v = f.read("/energy/potential"), d = f.read("/energy/radiated");
  if (w.size() != t.size() || k.size() != t.size() || v.size() != t.size() || d.size() != t.size())
    throw InputError(path, "/energy/ground_work", std::to_string(w.size()) + " samples",
                     "must have as many samples as /time and the other /energy datasets");
  GroundCheckReport r;
  double worst = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    r.peak_work = std::max(r.peak_work, std::abs(w[i]));
    const double e = std::abs(w[i] - k[i] - v[i] - d[i]);
    if (!(e <= worst)) worst = e, r.time = t[i];  // a NaN is the worst
  }
  r.residual = r.peak_work > 0 ? worst / r.peak_work : (worst == 0 ? 0 : INFINITY);
  r.passed = r.residual <= kGroundEnergyTolerance;
  return r;
}

}  // namespace monotower::spectral
