#pragma once

#include <softpack/scene/disc_system.h>
#include <softpack/scene/domain.h>
#include <softpack/scene/periodic_cell.h>

namespace softpack
{
  class PackingSolver;

  /**
   * @brief The contact-free start of an isotropic compression (doc/theory.md, "Skipping the
   * contact-free stage").
   *
   * While nothing touches and nothing moves, each step at the same strain rate ε̇ in x and y
   * only scales the body centres and the walls about the domain centre by s = 1 − ε̇Δt; n steps
   * scale them by sⁿ. The first contact comes at the smallest n with sⁿ d_ij ≤ r_i + r_j for a
   * pair of bounding circles at distance d_ij, or sⁿ ℓ_i ≤ r_i for a body at distance ℓ_i from a
   * wall. In a periodic cell the cell scales with the centres, so every minimum-image distance
   * scales by sⁿ too: the same count over pairs, without walls.
   */
  namespace gas_compression
  {
    /** The smallest such n (0 if something touches already); @p s in (0, 1). */
    unsigned long steps_to_first_contact(const DiscSystem &bodies, const Domain &domain, double s);
    /** The same in a periodic cell (pairs by their minimum image, no walls). */
    unsigned long steps_to_first_contact(const DiscSystem &bodies, const PeriodicCell &cell, double s);

    /** No contact and no kinetic energy at all: a gas at rest, which the skip may take in one go. */
    bool at_rest_without_contact(const PackingSolver &solver);
  } // namespace gas_compression
} // namespace softpack
