#pragma once

#include <softpack/analysis/contact_network.h>
#include <softpack/dynamics/velocity_power.h>
#include <softpack/scene/packing_state.h>

#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace softpack
{
  class StateArchive;
  class PeriodicCell;

  /** @brief What a packing with soft bodies measures of them (none for hard discs). */
  struct SoftBodyMeasures
  {
    std::size_t         n_bodies       = 0;
    std::size_t         nodes_per_body = 0;
    std::vector<double> sphericities; // 4πA/L² of each soft body
  };

  /** @brief The explicit step the soft bodies allow in their current (deformed) state. */
  struct SoftStepLimit
  {
    double      step  = 0; // ∞ where no soft body limits it
    std::size_t body  = 0; // the body (index among all bodies) that sets it
    double      omega = 0; // that body's ω_max now [1/s], penalty included
  };

  /**
   * @brief What the compression protocol (app/compression_run.h) asks of a solver: a step under
   * an affine strain rate, the wall stresses and the affine stiffness for the servo, the kinetic
   * energies for the jamming criterion, the contact network for the measurements, its state in
   * and out of a StateArchive, and a view of it for snapshots. The hard-disc solver and the
   * mixture solver are two implementations; the loop does not know which it drives.
   */
  class PackingSolver
  {
  public:
    virtual ~PackingSolver() = default;

    /** One step; the scene is strained affinely about the domain centre (compression positive). */
    virtual void   step(double strain_rate_x, double strain_rate_y) = 0;
    virtual double time_step() const = 0;
    /**
     * The step the soft bodies allow as deformed now (their ω_max by a short power iteration):
     * the step set at the start is a bound of the undeformed bodies, and a body squeezed at its
     * contacts stiffens. No soft bodies: an infinite step.
     */
    virtual SoftStepLimit soft_step_limit() const { return {std::numeric_limits<double>::infinity(), 0, 0}; }
    /** Takes @p dt (smaller than time_step()) from the next step on. */
    virtual void lower_time_step(double /*dt*/) {}

    /**
     * σ_xx, σ_yy from the walls: mean wall force per unit wall length; in a periodic cell, from
     * the contacts (Love–Weber over the cell area): what the servo and the criterion read.
     */
    virtual double wall_stress_xx() const = 0;
    virtual double wall_stress_yy() const = 0;
    /** Affine stiffnesses dσ_xx/dε_x, dσ_yy/dε_y (for the stress servo). */
    virtual double affine_stiffness_xx() const = 0;
    virtual double affine_stiffness_yy() const = 0;

    /** The bodies (a soft one by its mass centroid, mean velocity and reference radius) and the walls. */
    virtual const DiscSystem &bodies() const = 0;
    virtual const Domain &    walls() const  = 0;
    /** The periodic cell, or null between walls (then walls() are walls; else its bounding box). */
    virtual const PeriodicCell *periodic_cell() const { return nullptr; }

    /**
     * Shears the scene at @p rate γ̇ from the next step on (the cell's b tilts, the positions get
     * the streaming velocity γ̇ (y − y_c) along x); false if this solver cannot (only hard discs
     * in a periodic cell can). 0 stops the shear.
     */
    virtual bool set_shear_rate(double /*rate*/) { return false; }
    /** σ_xy (compression positive, like wall_stress_xx()): the contacts' in a periodic cell; 0 between walls. */
    virtual double wall_stress_xy() const { return 0; }

    /** Kinetic energy of each body. */
    virtual std::vector<double> kinetic_energies() const = 0;
    /** The force-bearing contacts now, one per body pair or body–wall pair. */
    virtual ContactNetwork network() const = 0;

    /** A reason the state is not physical beyond what the network shows (an inverted element), or "". */
    virtual std::string instability() const { return ""; }

    /**
     * n steps of a contact-free compression in one go (a gas at rest): the body centres and the
     * walls scaled by @p scale about the domain centre, each body moved rigidly, then the lists and
     * forces rebuilt (gas_compression.h).
     */
    virtual void scale_gas(double scale) = 0;

    /**
     * P, |v|² and |a|² of every degree of freedom the step moves (disc translations and rotations,
     * soft nodes), with the forces of the last step (fire_relaxation.h).
     */
    virtual VelocityPower velocity_power() const = 0;
    /** v ← keep·v + toward·F/m for every degree of freedom (keep = toward = 0 stops everything). */
    virtual void steer_velocities(double keep, double toward) = 0;

    /** The whole state the next step needs; load() replaces initialisation on a restart. */
    virtual void save(StateArchive &archive) const = 0;
    virtual void load(const StateArchive &archive) = 0;

    /** The state a snapshot holds (bodies, walls, loaded springs, soft nodes). */
    virtual PackingState state() const = 0;

    /** The soft bodies' measures, if the packing has any. */
    virtual std::optional<SoftBodyMeasures> soft_measures() const { return std::nullopt; }
    /**
     * Deepest penetration of a soft boundary through another body (the no-pass-through check),
     * a length; 0 without soft bodies.
     */
    virtual double max_interpenetration() const { return 0; }

    virtual unsigned long n_list_builds() const = 0;
    /** Wall-clock seconds by part of the step (name, seconds), if the solver times them. */
    virtual std::vector<std::pair<std::string, double>> timings() const { return {}; }
  };
} // namespace softpack
