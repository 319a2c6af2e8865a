#pragma once

#include <cstddef>
#include <vector>

namespace softpack
{
  /**
   * @brief The wall seconds a compression to the jammed state has left, for its progress lines.
   *
   * While compressing: the strain still to go at the servo's rates (the loose rate to where a loose
   * stage ends, ε̇₀ from there to the expected jamming fraction φ_J), plus the relaxation still to
   * come, expected as a fraction r(κ, μ) of the whole compression's steps (what the study's runs
   * took). Once σ₀ is held: the decay of KE/KE* fitted over the last lines (a least-squares line of
   * ln(KE/KE*) against wall time) extrapolated to 1, and, while no decay is seen, the expected
   * relaxation less what has been spent on it. Never changes a run; only what it prints.
   */
  class JammingEta
  {
  public:
    /** @p initial_phi: φ where the compression starts (the relaxation is expected in proportion
     * to the whole compression from there). */
    JammingEta(double soft_fraction, double friction_coefficient, double initial_phi);

    struct Sample
    {
      bool          stress_control;       // false: fixed walls, steps_left alone
      bool          loose;                // in a loose stage
      double        pressure_over_sigma0; // mean wall stress / σ₀
      double        phi;
      double        loose_rate, max_rate; // ε̇ of the loose stage, ε̇₀ [1/s]
      double        dt;                   // time step [s]
      double        steps_per_second;     // wall-clock stepping rate
      unsigned long steps_left;           // to Maximum number of steps
      double        elapsed;              // wall seconds so far
      double        kinetic_energy, kinetic_energy_threshold;
    };

    /** Seconds left (negative: unknown); call once per progress line, in order. */
    double seconds(const Sample &s);

    /** φ at σ₀ = 1 MPa expected for this κ (the study's runs: nearly linear in κ). */
    double expected_jamming_fraction() const { return phi_jammed; }

    /** Steps of the relaxation over those of the compression to σ₀, expected for κ, μ. */
    double relaxation_fraction() const { return relax_fraction; }

    /** The relaxation share r the study's runs took at (κ, μ), interpolated between them. */
    static double expected_relaxation_fraction(double soft_fraction, double friction_coefficient);

  private:
    double compression_seconds(const Sample &s, double from_phi) const;

    const double phi_jammed, phi_loose_end, relax_fraction;
    const double phi_start;
    double       phi_last = -1, wall_last = 0;
    double       relax_start = -1, relax_budget = 0;
    std::vector<double> decay_time, decay_log; // ln(KE/KE*) against wall time since σ₀ is held
  };
} // namespace softpack
