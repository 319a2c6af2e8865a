#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace softpack
{
  struct DiscSystem;
  class NeighbourList;

  /**
   * @brief What a step's disc–disc pair loop writes: per pair of the neighbour list, the force on
   * the pair's second disc (the first gets its opposite) and the torques on both (the solver's
   * own arrays, by reference), and the pairs' affine stiffness in partial sums.
   */
  struct DiscPairForces
  {
    std::vector<double> &fx, &fy, &torque_first, &torque_second;
    /**
     * Σ_p (k_p / k_n) d_p² n_x⁴ and the same with n_y over the pairs in contact, as partial
     * sums (one per chunk of pairs) that the solver adds in their order: k_p the pair's normal
     * tangent stiffness ∂f_n/∂δ, k_n the `Normal contact modulus`, d_p the centre distance.
     * The solver turns them into the affine stiffness its stress servo uses.
     */
    std::vector<std::array<double, 2>> stiffness_sums;
    /**
     * In a periodic cell only: Σ_p d_x f_x, d_y f_y, d_x f_y, d_y f_x over the pairs, per chunk
     * like stiffness_sums (d the minimum-image branch from the first disc to the second, f the
     * force on the second): the contacts' Love–Weber stress times the cell area.
     */
    std::vector<std::array<double, 4>> stress_sums;
  };

  /**
   * @brief The extension point of the contact law between rigid discs (`Contact/Contact law`).
   *
   * An implementation computes the forces of all pairs of a neighbour list at once: the DEM
   * solver calls pair_forces() once per step, so the virtual call is per step, never per pair,
   * and the law's force is inlined in the pair loop. A law is written as a small struct (see
   * disc_pair_loop.h for what it must provide) and wrapped by DiscContactLawOf<Law>
   * (disc_pair_loop.h), which instantiates the shared pair loop for it; register it by name in
   * contact_laws() (contact_laws.h). doc/extending-contact-laws.md shows a complete example.
   *
   * The walls stay a linear frictionless penalty k_n δ whatever the disc–disc law (they are
   * constraints, not bodies), and the mixture solver's contacts with soft bodies keep the
   * Hookean penalty.
   */
  class DiscContactLaw
  {
  public:
    virtual ~DiscContactLaw() = default;

    /**
     * Forces of every pair of @p list at the discs' current state (overwriting @p out, resized
     * to the pairs), updating the tangential history of each pair (and zeroing it for a pair
     * out of contact). Results must not depend on the number of threads. In a periodic cell
     * (@p list's periodic_cell() set) pair differences are minimum images and
     * DiscPairForces::stress_sums must be filled: disc_pair_loop() does both.
     */
    virtual void pair_forces(const DiscSystem &discs, NeighbourList &list, double time_step,
                             DiscPairForces &out) const = 0;

    /** The name it is registered under (for messages and summaries). */
    virtual std::string name() const = 0;
  };
} // namespace softpack
