#include <softpack/base/parameters.h>
#include <softpack/contact/contact_law.h>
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

  TimeStepEstimate hard_disc_time_step(const ParticleParameters &particles,
                                       const std::vector<double> &mass,
                                       const ContactLaw          &law,
                                       const double               safety_factor)
  {
    const double d_min = particles.mean_diameter * (1 - particles.diameter_spread);
    const double m_min = std::min(particles.density * M_PI * d_min * d_min / 4, *std::min_element(mass.begin(), mass.end()));
    return estimate_time_step(m_min, law.normal_stiffness, law.tangential_stiffness, law.damping_ratio, safety_factor);
  }
} // namespace softpack
