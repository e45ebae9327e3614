#include "run/TransferRun.hpp"

#include <fmt/format.h>

#include "response/FrequencyResponse.hpp"

namespace monotower {

std::vector<TransferChannel> transfer_run(const EigenAnalysis& an, const Eigen::VectorXd& omega,
                                          const TransferRequest& request) {
  ResponseOptions ro;
  ro.ground = true;
  ro.soil_dashpots = request.soil_dashpots;
  ro.heights = request.heights;
  const FrequencyResponse r = frequency_response(an, omega, ro);
  std::vector<TransferChannel> c = {
      {"tip", "m/(m/s^2)", r.tip},
      {"tip_acceleration", "1", r.tip_acceleration},
      {"tip_absolute_acceleration", "1", (r.tip_acceleration.array() + 1.0).matrix()},
      {"wall_elevation", "m/(m/s^2)", r.wall_elevation}};
  if (r.base_loads) {
    c.push_back({"base_shear", "N/(m/s^2)", r.base_shear});
    c.push_back({"overturning_moment", "N m/(m/s^2)", r.overturning_moment});
  }
  for (std::size_t h = 0; h < request.heights.size(); ++h) {
    c.push_back({fmt::format("section_shear_z{:g}", request.heights[h]), "N/(m/s^2)",
                 r.section_shear.col(Eigen::Index(h))});
    c.push_back({fmt::format("section_moment_z{:g}", request.heights[h]), "N m/(m/s^2)",
                 r.section_moment.col(Eigen::Index(h))});
  }
  return c;
}

}  // namespace monotower
