// RadiationConvolution: trapezoid convolution over accepted steps. See the header.
#include "timedomain/RadiationConvolution.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "model/InputError.hpp"

namespace monotower {

RadiationConvolution::RadiationConvolution(std::shared_ptr<const RetardationKernel> kernel,
                                           bool truncate_history)
    : kernel_(std::move(kernel)), truncate_(truncate_history) {
  if (!kernel_) throw InputError("radiation convolution: no retardation kernel given");
}

void RadiationConvolution::reset(double t0, const Eigen::VectorXd& v0) {
  if (v0.size() != dim())
    throw InputError(fmt::format("radiation convolution: v0 has {} entries; the kernel is {}x{}", v0.size(),
                                 dim(), dim()));
  times_.clear();
  values_.clear();
  start_ = 0;
  accepted_ = 0;
  accept(t0, v0.data());
}

void RadiationConvolution::accept(double t, const double* v) {
  if (!times_.empty() && !(t > times_.back()))
    throw InputError(fmt::format(
        "radiation convolution: accepted time {} s does not follow the last one, {} s", t, times_.back()));
  const auto m = static_cast<std::size_t>(dim());
  times_.push_back(t);
  values_.insert(values_.end(), v, v + m);
  ++accepted_;
  if (!truncate_) return;
  // Keep the last point older than t - t_trunc: its segment reaches into the kernel's support.
  const double edge = t - kernel_->t_trunc();
  std::size_t s = start_;
  while (s + 1 < times_.size() && times_[s + 1] <= edge) ++s;
  start_ = s;
  if (start_ > 4096 && 2 * start_ > times_.size()) {  // compact now and then
    times_.erase(times_.begin(), times_.begin() + static_cast<long>(start_));
    values_.erase(values_.begin(), values_.begin() + static_cast<long>(start_ * m));
    start_ = 0;
  }
}

std::size_t RadiationConvolution::last_index_at_or_before(double t) const {
  // Usually t >= the last point: check it before searching.
  if (t >= times_.back()) return times_.size() - 1;
  auto it = std::upper_bound(times_.begin() + static_cast<long>(start_), times_.end(), t);
  if (it == times_.begin() + static_cast<long>(start_)) return start_;  // t before the window: use its start
  return static_cast<std::size_t>(it - times_.begin()) - 1;
}

void RadiationConvolution::force(double t, const double* v, double* out) const {
  const auto m = static_cast<std::size_t>(dim());
  std::fill(out, out + m, 0.0);
  if (times_.empty()) return;
  const std::size_t last = last_index_at_or_before(t);
  const RetardationKernel& K = *kernel_;
  // Trapezoid weights over the history start_..last, then the open segment [t_last, t].
  for (std::size_t j = start_; j <= last; ++j) {
    const double left = j > start_ ? times_[j] - times_[j - 1] : 0.0;
    const double right = j < last ? times_[j + 1] - times_[j] : std::max(t - times_[j], 0.0);
    const double w = 0.5 * (left + right);
    if (w != 0.0) K.accumulate(t - times_[j], values_.data() + j * m, w, out);
  }
  const double ws = std::max(t - times_[last], 0.0) * 0.5;
  if (ws != 0.0) K.accumulate(0.0, v, ws, out);
}

Eigen::VectorXd RadiationConvolution::force(double t, const Eigen::VectorXd& v) const {
  if (v.size() != dim())
    throw InputError(fmt::format("radiation convolution: v has {} entries; need {}", v.size(), dim()));
  Eigen::VectorXd out(dim());
  force(t, v.data(), out.data());
  return out;
}

double RadiationConvolution::segment_weight(double t) const {
  if (times_.empty()) return 0.0;
  return 0.5 * std::max(t - times_[last_index_at_or_before(t)], 0.0);
}

}  // namespace monotower
