#pragma once

#include <softpack/analysis/packing_metrics.h>

#include <vector>

namespace softpack
{
  /**
   * @brief SPEC §2's jammed equilibrium: kinetic energy per particle below f · k_n δ̄² and both
   * principal stresses within a relative tolerance of σ₀.
   *
   * The principal stresses are those the walls impose, σ_xx and σ_yy (mean force per unit
   * length of each pair of walls): frictionless walls carry no tangential traction, so these
   * are the stresses the servo can control. The full boundary average (1/A)∮ x ⊗ t, equal to the
   * Love–Weber tensor in equilibrium, also has a shear part from the moment of the wall forces
   * about the wall centres, O(N^-1/2) (about 2 % of σ₀ at N = 1000), which no rigid wall can
   * control; it is reported, not required to vanish (doc/theory.md).
   *
   * The kinetic energy is averaged over the non-rattlers by default: rattlers are caged, touched
   * by nothing most of the time and damped only by α, so they keep most of the energy that is
   * left long after the force-bearing skeleton is still (see doc/theory.md).
   */
  struct JammingCriterion
  {
    double target_stress;
    double stress_tolerance;
    double kinetic_energy_factor;
    double normal_stiffness;
    bool   exclude_rattlers;

    struct State
    {
      bool   jammed;
      double kinetic_energy_per_particle;
      double kinetic_energy_threshold;
      bool   stress_reached;
    };

    State evaluate(const PackingMetrics &     metrics,
                   const std::vector<double> &kinetic_energies,
                   double                     wall_stress_xx,
                   double                     wall_stress_yy) const;
  };
} // namespace softpack
