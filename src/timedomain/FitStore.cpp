#include "timedomain/FitStore.hpp"

#include <fmt/format.h>

#include <cstdint>

#include "core/Fnv1a.hpp"

namespace monotower {

namespace {
// Raise when RadiationStateSpace or fit_state_space changes what a fit holds or how it is computed.
constexpr int kFitFormat = 1;

template <class T>
std::uint64_t mix(std::uint64_t h, const T& value) {
  return fnv1a64(&value, sizeof value, h);
}
}  // namespace

std::string fit_key(const RetardationKernel& kernel, const FitOptions& o) {
  std::uint64_t h = mix(kFnv1aBasis, kFitFormat);
  h = mix(h, kernel.dt());
  h = mix(h, static_cast<std::int64_t>(kernel.dim()));
  h = mix(h, static_cast<std::int64_t>(kernel.cols()));
  h = mix(h, static_cast<std::int64_t>(kernel.samples().size()));
  for (const auto& s : kernel.samples()) h = fnv1a64(s.data(), sizeof(double) * std::size_t(s.size()), h);
  h = mix(h, o.order);
  h = mix(h, o.sv_threshold);
  h = mix(h, o.max_order);
  h = mix(h, o.hankel_blocks);
  h = mix(h, o.era_dt);
  h = mix(h, o.require_passive);
  h = mix(h, o.passivity_tol);
  h = mix(h, static_cast<std::int64_t>(o.check_omega.size()));
  h = fnv1a64(o.check_omega.data(), sizeof(double) * o.check_omega.size(), h);
  return fmt::format("{:016x}", h);
}

RadiationStateSpace fit_state_space(const RetardationKernel& kernel, const FitOptions& options,
                                    const FitStore* store) {
  if (!store) return fit_state_space(kernel, options);
  const std::string key = fit_key(kernel, options);
  if (auto stored = store->load(key)) return std::move(*stored);
  RadiationStateSpace fit = fit_state_space(kernel, options);
  store->save(key, fit);
  return fit;
}

}  // namespace monotower
