#include "statespace/IntegratorChoice.hpp"

#include <algorithm>
#include <cmath>

namespace monotower {

Method integration_method(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::Ida:
      return Method::Ida;
    case IntegratorKind::CvodeAdams:
      return Method::CvodeAdams;
    case IntegratorKind::Exact:
      return Method::Exact;
    case IntegratorKind::CvodeBdf:
      break;
  }
  return Method::CvodeBdf;
}

Eigen::VectorXd coordinate_scale(const TimeDomainModel& td) {
  const Eigen::Index n = td.q0.size();
  Eigen::VectorXd s = td.q0.cwiseAbs();
  if (td.v0.size() == n && td.atol_scale.size() == 2 * n)
    s = s.cwiseMax(td.v0.cwiseAbs().cwiseQuotient(td.atol_scale.tail(n)));
  const auto& sys = td.system;
  if (sys.F.cols() > 0) {
    // Static response to each load at its largest value over its pieces (|a| + |b| span + |c| + |d|).
    const Eigen::MatrixXd stat = sys.K.ldlt().solve(sys.F);
    for (Eigen::Index k = 0; k < sys.F.cols(); ++k) {
      const LoadSignal& u = sys.u[static_cast<std::size_t>(k)];
      s = s.cwiseMax(stat.col(k).cwiseAbs() * u.peak());  // a general load: |u(0)| is all we know
    }
  }
  const double smax = s.size() ? s.maxCoeff() : 0.0;
  if (!(smax > 0)) return Eigen::VectorXd::Ones(n);
  return s.cwiseMax(1e-3 * smax);
}

IntegratorSettings integrator_settings(const SimulationSettings& sim, const TimeDomainModel& td) {
  IntegratorSettings set;
  set.method = integration_method(sim.integrator);
  set.rtol = sim.rtol;
  set.max_step = td.max_step;
  set.sample_interval = sim.sample_interval;
  set.duration = sim.duration;
  set.atol_scale = td.atol_scale;
  if (sim.atol > 0) {
    set.atol = sim.atol;
  } else {
    const Eigen::VectorXd s = coordinate_scale(td);
    const Eigen::Index n = s.size();
    const double smax = s.maxCoeff();
    set.atol = sim.rtol * smax;  // m; the radiation states take it as their velocity-like scale
    if (set.atol_scale.size() == 2 * n) {
      set.atol_scale.head(n).array() *= s.array() / smax;
      set.atol_scale.tail(n).array() *= s.array() / smax;
    }
  }
  return set;
}

}  // namespace monotower
