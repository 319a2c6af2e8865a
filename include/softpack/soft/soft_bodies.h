#pragma once

#include <softpack/material/material_law.h>
#include <softpack/material/neo_hookean.h>
#include <softpack/scene/domain.h>
#include <softpack/soft/soft_body_template.h>

#include <array>

#include <cstddef>
#include <memory>
#include <vector>

namespace softpack
{
  class NeoHookeanLaw;

  /**
   * @brief All soft bodies of one template: nodal state only, stored node after node, body after
   * body. Internal forces of the neo-Hookean bodies with selective reduced integration
   * (deviatoric part G(F − F⁻ᵀ) with the full rule, volumetric part λ ln J F⁻ᵀ with the reduced
   * rule): the forces are the exact gradient of that discrete energy. Another MaterialLaw runs
   * through the generic path (internal_forces_generic()), with its own split of the energy.
   */
  class SoftBodies
  {
  public:
    /** @p selective_integration false integrates the whole energy with the full rule (locks at ν → 0.5). */
    SoftBodies(const SoftBodyTemplate &t, const NeoHookean &material, double density,
               bool selective_integration = true);

    /**
     * Bodies of any material law: the built-in neo-Hookean one (NeoHookeanLaw) keeps the batched
     * kernel, any other goes through internal_forces_generic().
     */
    SoftBodies(const SoftBodyTemplate &t, std::shared_ptr<const MaterialLaw> material, double density,
               bool selective_integration = true);

    /** Adds an undeformed disc of radius r centred at (x, y); returns its index. */
    std::size_t add_body(double x, double y, double r);

    std::size_t n_bodies() const { return radius.size(); }
    std::size_t n_nodes() const { return x.size(); }
    std::size_t first_node(std::size_t b) const { return b * tpl.n_nodes(); }
    const SoftBodyTemplate &shape() const { return tpl; }
    const MaterialLaw      &material_law() const { return *law; }
    /** Whether the law is the built-in neo-Hookean one, with its batched kernel and tangents. */
    bool is_neo_hookean() const { return neo_hookean != nullptr; }
    /** The neo-Hookean law with its tangents (the implicit solver's); throws for another law. */
    const NeoHookean &material() const;
    /** Whether the volumetric energy is integrated with the reduced rule. */
    bool selective_integration() const { return selective; }

    /**
     * Sets f to minus the internal forces. Returns the smallest J met at a quadrature point and
     * writes the body it was in to @p body_of_min_j (an inverted element has J ≤ 0; the first
     * such body if several share the smallest J). Batched across bodies with SIMD and run in
     * parallel over the batches (soft_force_kernel.h); the forces do not depend on the number of
     * threads, bit for bit.
     */
    double internal_forces(std::vector<double> &fx, std::vector<double> &fy, std::size_t &body_of_min_j) const;

    /**
     * The same, one body at a time, scalar and serial: the original kernel, kept as the
     * reference for the tests and the benchmark (agrees with internal_forces() to round-off).
     */
    double internal_forces_scalar(std::vector<double> &fx, std::vector<double> &fy, std::size_t &body_of_min_j) const;

    /**
     * The same for any MaterialLaw: one body at a time (in parallel over bodies, the same bits on
     * any number of threads), one virtual call of the law per quadrature point and part of the
     * energy. internal_forces() takes it for every law but the built-in neo-Hookean one;
     * bench/material_law_paths.cc measures what it costs against the batched kernel.
     */
    double internal_forces_generic(std::vector<double> &fx, std::vector<double> &fy, std::size_t &body_of_min_j) const;

    /**
     * Adds the penalty of four rigid frictionless walls to f: k_wall (force per unit boundary
     * length per unit overlap) times the overlap, integrated along every body's boundary faces
     * with the current length element and spread to the face's nodes by the shape functions.
     * Adds each wall's total force (left, right, bottom, top) to @p wall_force and returns the
     * penalty energy ½ Σ f d.
     */
    double add_wall_penalty(const Domain &box, double k_wall, std::vector<double> &fx, std::vector<double> &fy,
                            std::array<double, 4> &wall_force) const;

    /**
     * The deepest overlap of any body's boundary with any wall, over the face quadrature points
     * add_wall_penalty() integrates on and the boundary nodes (0 if none touches). Either can go
     * deepest: a face can bulge past its nodes, and a node can sink between quadrature points.
     */
    double deepest_wall_overlap(const Domain &box) const;

    /** The discrete strain energy whose gradient internal_forces() returns. */
    double strain_energy() const;

    /** Deformed area ∫ J dA (full rule) and length of the curved boundary (face Gauss rule). */
    double area(std::size_t b) const;
    double perimeter(std::size_t b) const;

    /**
     * Largest natural frequency of an undeformed body of radius r (lumped mass), by power
     * iteration on M⁻¹K with K from differences of the internal force: the explicit step limit
     * is 2/ω_max. With @p k_wall > 0, K includes the wall penalty (per unit boundary length per
     * unit overlap, as add_wall_penalty() applies it) on the whole boundary in both directions,
     * k_wall ∫ N_a N_b ds ⊗ I: larger than the penalty of any set of wall contacts, so 2/ω_max
     * bounds the step whatever touches (in the undeformed state). The former estimate, ω² of the
     * body plus max_i k_wall ∫N_i ds / m_i, is no bound in general (Q2 face shape functions change
     * sign, so that row sum is not Gershgorin's); it came out above this one, by 29 % at the
     * default wall and 4 % at a 100× stiffer one.
     */
    double max_frequency(double r, double k_wall = 0) const;

    /**
     * The same for every body in its current (deformed) state, with its current masses: ω_max of
     * each body after @p iterations of the power iteration from a fixed start. A body squeezed
     * at its contacts stiffens (the neo-Hookean volumetric tangent grows as J falls) and its
     * small elements shrink: ω_max can double the undeformed one (doc/theory.md, "The soft step
     * in the deformed state"), which is what the run's step check watches.
     */
    std::vector<double> max_frequencies(double k_wall, unsigned int iterations) const;

    std::vector<double> x, y, vx, vy; // node positions and velocities
    std::vector<double> mass;         // lumped nodal masses
    std::vector<double> radius;       // reference radius of each body

  private:
    /** Position and tangent dx/ds of body @p b's boundary face @p f at its quadrature point @p q. */
    struct FacePoint
    {
      double x, y, tx, ty;
    };
    FacePoint face_point(std::size_t b, unsigned int f, unsigned int q) const;

    const SoftBodyTemplate            &tpl;
    std::shared_ptr<const MaterialLaw> law;
    const NeoHookeanLaw               *neo_hookean; // law, if it is the built-in neo-Hookean one
    double                  density;
    bool                    selective;
  };
} // namespace softpack
