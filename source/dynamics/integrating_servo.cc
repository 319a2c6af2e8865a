#include <softpack/dynamics/integrating_servo.h>

#include <algorithm>
#include <cmath>

namespace softpack
{
  double IntegratingServo::strain_rate(const double stress, const double stiffness, const double dt)
  {
    const double cap   = servo.max_strain_rate;
    const double error = servo.target_stress - stress;
    // In the dead band the learned rate stays as it is: it is what holds the stress there.
    if (std::abs(error) > servo.dead_band * servo.target_stress && stiffness > 0)
      {
        const double h = 0.25 * servo.gain * servo.gain;
        learned_rate   = std::clamp(learned_rate + h * error / (stiffness * dt), -cap, cap);
      }
    return std::clamp(servo.strain_rate(stress, stiffness, dt) + learned_rate, -cap, cap);
  }
} // namespace softpack
