#pragma once

#include <softpack/scene/disc_system.h>
#include <softpack/scene/domain.h>
#include <softpack/dynamics/velocity_power.h>

#include <cstdint>
#include <vector>

namespace softpack
{
  /**
   * @brief The integration of rigid discs, shared by the hard-disc and the mixture solver:
   * the two half kicks and the drift of velocity Verlet, and the affine strain of a step.
   *
   * The discs moved are those listed (every disc of a hard packing; the rigid ones of a mixture,
   * whose soft bodies move with their nodes). Each disc writes only its own entries, so the loops
   * run in parallel with the same bits on any number of threads.
   */
  namespace disc_integration
  {
    /** v += ½Δt F/m, ω += ½Δt T/I, then x += Δt v, θ += Δt ω. */
    void kick_and_drift(DiscSystem &discs, const std::vector<std::uint32_t> &moved, double dt);

    /** v += ½Δt F/m, ω += ½Δt T/I. */
    void kick(DiscSystem &discs, const std::vector<std::uint32_t> &moved, double dt);

    /** P, |v|², |a|² of the listed discs (summed chunk by chunk in a fixed order). */
    VelocityPower velocity_power(const DiscSystem &discs, const std::vector<std::uint32_t> &moved);

    /** v ← keep·v + toward·F/m, ω ← keep·ω + toward·T/I. */
    void steer(DiscSystem &discs, const std::vector<std::uint32_t> &moved, double keep, double toward);

    /** Every disc index 0..n−1. */
    std::vector<std::uint32_t> all(std::size_t n);
  } // namespace disc_integration

  /**
   * @brief One step of affine strain about the domain centre at the rates ε̇_x, ε̇_y
   * (compression positive): x → c + (x − c)(1 − ε̇ Δt). Velocities are peculiar (relative to the
   * affine flow), as with LAMMPS' `remap x`: they are not strained.
   */
  struct AffineStep
  {
    double sx = 1, sy = 1, cx = 0, cy = 0;

    AffineStep(const Domain &domain, double rate_x, double rate_y, double dt);

    /** A scaling by @p s in x and y about the domain centre. */
    static AffineStep scaling(const Domain &domain, double s);

    /** Positions x[k], y[k] of the listed points. */
    void apply(std::vector<double> &x, std::vector<double> &y, const std::vector<std::uint32_t> &moved) const;
    /** All points. */
    void apply(std::vector<double> &x, std::vector<double> &y) const;
    /** The four walls. */
    void apply(Domain &domain) const;
  };
} // namespace softpack
