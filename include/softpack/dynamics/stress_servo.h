#pragma once

namespace softpack
{
  /**
   * @brief Strain-rate servo that brings a wall stress to σ₀.
   *
   * Each step the scene is strained affinely by Δε = g (σ₀ − σ)/K, K the affine stiffness
   * dσ/dε of the contacts now: an affine strain changes every contact at once, so K is the
   * immediate response and g is the fraction of the error corrected per step (g < 1 cannot
   * overshoot on the affine response). The rate is capped at ε̇₀, which is what a gas (K ≈ 0)
   * is compressed at.
   * Within a dead band around σ₀ (half the jamming tolerance) the servo rests: chasing the
   * stress fluctuations of a vibrating packing would keep feeding it energy.
   */
  struct StressServo
  {
    double target_stress;   // σ₀
    double max_strain_rate; // ε̇₀
    double gain;            // g
    double dead_band;       // |σ/σ₀ − 1| below which the walls stand still

    /** Strain rate, compression positive. */
    double strain_rate(double stress, double affine_stiffness, double time_step) const;
  };
} // namespace softpack
