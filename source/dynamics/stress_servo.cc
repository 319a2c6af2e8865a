#include <softpack/dynamics/stress_servo.h>

#include <algorithm>
#include <cmath>

namespace softpack
{
  double StressServo::strain_rate(const double stress, const double stiffness, const double dt) const
  {
    const double error = target_stress - stress;
    // Inside the dead band the walls stand still, so the packing can come to rest.
    if (std::abs(error) <= dead_band * target_stress)
      return 0;
    if (stiffness * dt * max_strain_rate < std::abs(gain * error))
      return std::copysign(max_strain_rate, error);
    return gain * error / (stiffness * dt);
  }
} // namespace softpack
