#include <softpack/dynamics/time_step.h>

#include <algorithm>
#include <cmath>

namespace softpack
{
  TimeStepEstimate estimate_time_step(const double m,
                                      const double k_n,
                                      const double k_t,
                                      const double zeta,
                                      const double safety)
  {
    TimeStepEstimate e;
    e.omega_normal     = std::sqrt(2 * k_n / m);
    e.omega_tangential = std::sqrt(6 * k_t / m);
    // The dashpot acts on the normal mode only.
    e.critical = std::min(2 / e.omega_normal * (std::sqrt(1 + zeta * zeta) - zeta),
                          2 / e.omega_tangential);
    e.step             = safety * e.critical;
    return e;
  }
} // namespace softpack
