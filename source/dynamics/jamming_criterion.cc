#include <softpack/dynamics/jamming_criterion.h>

#include <cmath>

namespace softpack
{
  JammingCriterion::State JammingCriterion::evaluate(const PackingMetrics &     m,
                                                     const std::vector<double> &ke,
                                                     const double               wall_xx,
                                                     const double               wall_yy) const
  {
    double       sum = 0;
    std::size_t  count = 0;
    for (std::size_t i = 0; i < ke.size(); ++i)
      if (!exclude_rattlers || !m.rattler[i])
        {
          sum += ke[i];
          ++count;
        }
    State s;
    s.kinetic_energy_per_particle = count ? sum / count : 0;
    s.kinetic_energy_threshold =
      kinetic_energy_factor * normal_stiffness * m.mean_overlap * m.mean_overlap;
    s.stress_reached = std::abs(wall_xx / target_stress - 1) <= stress_tolerance &&
                       std::abs(wall_yy / target_stress - 1) <= stress_tolerance;
    s.jammed = s.stress_reached && count > 0 &&
               s.kinetic_energy_per_particle < s.kinetic_energy_threshold;
    return s;
  }
} // namespace softpack
