#pragma once

#include <softpack/dynamics/stress_servo.h>

namespace softpack
{
  /**
   * @brief The stress servo with an integral term, for walls whose stress a steady loading
   * elsewhere keeps driving: the side walls of the biaxial test, loaded through the packing by
   * the top and bottom walls' constant strain rate.
   *
   * The plain servo corrects a fraction g of the error per step, so a disturbance D per step
   * (the axial loading's share of σ_xx) leaves it a lag e = D/g, several σ₀ at the rates of a
   * dynamic test. Here the rate is the servo's plus a learned rate u, which integrates the
   * error, u += h (σ₀ − σ)/(K Δt) each step outside the dead band: it grows until it cancels D,
   * and the error's time mean goes to zero. With h = g²/4 the discrete loop
   * e' = (1 − g) e − h Σe − D is critically damped (a double root 1 − g/2 of
   * z² − (2 − g − h) z + 1 − g): u settles in about 2/g steps without overshoot on the affine
   * response. The total rate is capped at ε̇_max, and so is u.
   */
  struct IntegratingServo
  {
    StressServo servo;
    double      learned_rate = 0; // u: the rate the loading needs, compression positive

    /** Strain rate now (compression positive); updates the learned rate. */
    double strain_rate(double stress, double affine_stiffness, double time_step);
  };
} // namespace softpack
