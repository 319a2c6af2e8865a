#pragma once

namespace softpack
{
  /**
   * @brief The power of the forces on the velocities, P = Σ F·v + T ω, and the two squared norms
   * in the mass metric, |v|² = Σ m v² + I ω² and |a|² = Σ F²/m + T²/I, that FIRE steers by
   * (fire_relaxation.h). Sums of parts add.
   */
  struct VelocityPower
  {
    double power         = 0;
    double velocity2     = 0;
    double acceleration2 = 0;

    VelocityPower &operator+=(const VelocityPower &o)
    {
      power += o.power;
      velocity2 += o.velocity2;
      acceleration2 += o.acceleration2;
      return *this;
    }
  };
} // namespace softpack
