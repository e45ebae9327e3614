// The breakpoint union of ExtraFields.hpp.
#include "hydro/ExtraFields.hpp"

#include <algorithm>

namespace monotower {

std::vector<double> with_breakpoints(std::vector<double> breaks, const ExtraFields* extra) {
  if (!extra || extra->breakpoints.empty()) return breaks;
  breaks.insert(breaks.end(), extra->breakpoints.begin(), extra->breakpoints.end());
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  return breaks;
}

}  // namespace monotower
