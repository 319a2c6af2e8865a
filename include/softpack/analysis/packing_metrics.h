#pragma once

#include <softpack/analysis/contact_network.h>

#include <array>
#include <vector>

namespace softpack
{
  /**
   * @brief Packing properties of SPEC §3 from a contact network: φ, rattlers, rattler-free z̄,
   * η, the macroscopic stress (Love–Weber, compression positive) and its principal values.
   */
  struct PackingMetrics
  {
    double phi = 0;             // solid area over domain area
    unsigned int n_rattlers = 0;
    double eta = 0;             // N_r / N_p
    double z = 0;               // mean contacts per non-rattler, wall contacts included
    double phi_prime = 0;       // (1 − η) φ
    double mean_overlap = 0;    // δ̄ over force-bearing contacts
    double mean_diameter = 0;   // of all bodies (2 × bounding radius)
    std::array<double, 3> stress{}; // σ_xx, σ_yy, σ_xy
    double stress_major = 0, stress_minor = 0;
    std::vector<char> rattler;  // per body
    unsigned int n_force_bearing = 0;
  };

  /**
   * Rattlers are removed repeatedly: a body with fewer than two force-bearing contacts (normal
   * force > @p force_threshold; a wall contact counts as one) is a rattler, and its contacts no
   * longer count for its neighbours.
   */
  PackingMetrics compute_packing_metrics(const ContactNetwork &network, double force_threshold = 0.0);

  /**
   * σ = (1/A) Σ_c ℓ_c ⊗ f_c, ℓ from i to j (to the contact point for a wall; the minimum image in
   * a periodic box, A then the box's area).
   */
  std::array<double, 3> love_weber_stress(const ContactNetwork &network);

  /** Principal values (major, minor) of a symmetric 2×2 tensor {xx, yy, xy}. */
  std::array<double, 2> principal_values(const std::array<double, 3> &s);
} // namespace softpack
