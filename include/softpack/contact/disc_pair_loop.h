#pragma once

#include <softpack/base/parallel.h>
#include <softpack/contact/contact_law.h>
#include <softpack/contact/disc_contact_law.h>
#include <softpack/contact/neighbour_list.h>
#include <softpack/scene/disc_system.h>

#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace softpack
{
  /**
   * @brief The disc–disc pair loop of a DEM step, for any law: one instantiation per law, with the
   * law's force inlined (no virtual call per pair).
   *
   * A `Law` provides
   * ```
   *   ContactLaw::Force force(double overlap, double v_n, double v_t, double m_eff,
   *                           double r_i, double r_j, double dt, double &xi) const;
   *   double relative_stiffness(double overlap, double r_i, double r_j) const; // (∂f_n/∂δ) / k_n
   * ```
   * with @p overlap δ > 0, @p v_n and @p v_t the second disc's contact-point velocity relative to
   * the first along the normal n (from the first to the second) and the tangent t = (−n_y, n_x),
   * @p m_eff the reduced mass, r_i, r_j the radii, and @p xi the pair's tangential history
   * (a length along t, zeroed by the loop when the pair parts). Force::normal (≥ 0, along n) and
   * Force::tangential (along t) act on the second disc.
   *
   * In a periodic cell (the list's periodic_cell()) each pair's difference is its minimum image
   * and the loop also sums the contacts' stress (DiscPairForces::stress_sums); between walls the
   * loop is the plain one, compiled apart. In a sheared cell (a shear rate γ̇ ≠ 0, `sheared`) the
   * velocities are peculiar, so the affine part γ̇ d_y of the relative velocity along x is added;
   * that loop too is compiled apart, so that unsheared runs keep their bits.
   */
  /**
   * @brief What disc_pair_loop_in() hands on per pair besides its forces and chunk sums: here
   * nothing, compiled away (the serial solvers). A sink with `wanted = true` gets
   * `stiffness(p, k d² n_x⁴, k d² n_y⁴)` for every pair p, zeros for a pair out of contact: the
   * very terms of the chunk sums stiffness_sums (the distributed solver sums them by global pair);
   * in a periodic cell also `stress(p, d_x f_x, d_y f_y, d_x f_y, d_y f_x)`, the terms of
   * stress_sums (zeros out of contact).
   */
  struct NoPairTerms
  {
    static constexpr bool wanted = false;
    void stiffness(std::size_t, double, double) const {}
    void stress(std::size_t, double, double, double, double) const {}
  };

  template <typename Law, bool periodic, bool sheared = false, typename Terms = NoPairTerms>
  void disc_pair_loop_in(const Law &law, const DiscSystem &discs, NeighbourList &list, const double dt,
                         DiscPairForces &out, const Terms &terms = {})
  {
    constexpr std::size_t chunk_size = 512;
    const std::size_t     n_pairs    = list.n_pairs();
    out.fx.resize(n_pairs);
    out.fy.resize(n_pairs);
    out.torque_first.resize(n_pairs);
    out.torque_second.resize(n_pairs);

    // Pair forces, with the affine stiffness summed per chunk (then in chunk order).
    auto &chunk_stiffness = out.stiffness_sums;
    chunk_stiffness.assign(parallel::n_chunks(n_pairs, chunk_size), {{0.0, 0.0}});
    if constexpr (periodic)
      out.stress_sums.assign(chunk_stiffness.size(), {{0.0, 0.0, 0.0, 0.0}});
    const PeriodicCell cell_of_list = list.periodic_cell() ? *list.periodic_cell() : PeriodicCell();
    parallel::for_each_chunk(n_pairs, chunk_size, [&](std::size_t c, std::size_t b, std::size_t e) {
      // A copy of the cell local to the chunk, which no store to the force arrays can alias:
      // its numbers stay in registers.
      const PeriodicCell cell = cell_of_list;
      double kxx = 0, kyy = 0;
      [[maybe_unused]] double sxx = 0, syy = 0, sxy = 0, syx = 0;
      for (std::size_t p = b; p < e; ++p)
        {
          const std::uint32_t i = list.first[p], j = list.second[p];
          double dx = discs.x[j] - discs.x[i], dy = discs.y[j] - discs.y[i];
          if constexpr (periodic)
            cell.minimum_image(dx, dy);
          const double r_sum = discs.radius[i] + discs.radius[j];
          const double d2    = dx * dx + dy * dy;
          if (d2 >= r_sum * r_sum)
            {
              list.history[p] = 0;
              out.fx[p] = out.fy[p] = out.torque_first[p] = out.torque_second[p] = 0;
              if constexpr (Terms::wanted)
                {
                  terms.stiffness(p, 0.0, 0.0);
                  if constexpr (periodic)
                    terms.stress(p, 0.0, 0.0, 0.0, 0.0);
                }
              continue;
            }
          const double d = std::sqrt(d2), nx = dx / d, ny = dy / d;
          const double tx = -ny, ty = nx;
          const double overlap = r_sum - d;
          const double a_i = discs.radius[i] - 0.5 * overlap, a_j = discs.radius[j] - 0.5 * overlap;
          // Velocity of j's contact point relative to i's.
          const double spin = discs.omega[i] * a_i + discs.omega[j] * a_j;
          double rvx = discs.vx[j] - discs.vx[i] - spin * tx;
          if constexpr (sheared)
            rvx += cell.shear_rate() * dy;
          const double rvy = discs.vy[j] - discs.vy[i] - spin * ty;
          const double m_eff = discs.mass[i] * discs.mass[j] / (discs.mass[i] + discs.mass[j]);
          const auto f = law.force(overlap, rvx * nx + rvy * ny, rvx * tx + rvy * ty, m_eff, discs.radius[i],
                                   discs.radius[j], dt, list.history[p]);
          out.fx[p]            = f.normal * nx + f.tangential * tx;
          out.fy[p]            = f.normal * ny + f.tangential * ty;
          out.torque_first[p]  = -a_i * f.tangential;
          out.torque_second[p] = -a_j * f.tangential;
          const double k = law.relative_stiffness(overlap, discs.radius[i], discs.radius[j]);
          const double k_xx = k * d2 * nx * nx * nx * nx, k_yy = k * d2 * ny * ny * ny * ny;
          kxx += k_xx;
          kyy += k_yy;
          if constexpr (Terms::wanted)
            terms.stiffness(p, k_xx, k_yy);
          if constexpr (periodic)
            {
              const double s_xx = dx * out.fx[p], s_yy = dy * out.fy[p], s_xy = dx * out.fy[p], s_yx = dy * out.fx[p];
              sxx += s_xx;
              syy += s_yy;
              sxy += s_xy;
              syx += s_yx;
              if constexpr (Terms::wanted)
                terms.stress(p, s_xx, s_yy, s_xy, s_yx);
            }
        }
      chunk_stiffness[c] = {{kxx, kyy}};
      if constexpr (periodic)
        out.stress_sums[c] = {{sxx, syy, sxy, syx}};
    });
  }

  /** The pair loop of a step (see disc_pair_loop_in): periodic or between walls, as the list is. */
  template <typename Law>
  void disc_pair_loop(const Law &law, const DiscSystem &discs, NeighbourList &list, const double dt,
                      DiscPairForces &out)
  {
    if (list.periodic_cell() && list.periodic_cell()->shear_rate() != 0)
      disc_pair_loop_in<Law, true, true>(law, discs, list, dt, out);
    else if (list.periodic_cell())
      disc_pair_loop_in<Law, true>(law, discs, list, dt, out);
    else
      disc_pair_loop_in<Law, false>(law, discs, list, dt, out);
  }

  /**
   * @brief A DiscContactLaw made of a `Law` struct (see disc_pair_loop()): what a law registers.
   */
  template <typename Law>
  class DiscContactLawOf : public DiscContactLaw
  {
  public:
    DiscContactLawOf(std::string law_name, const Law &l)
      : registered_name(std::move(law_name))
      , law(l)
    {}

    void pair_forces(const DiscSystem &discs, NeighbourList &list, const double dt,
                     DiscPairForces &out) const override
    {
      disc_pair_loop(law, discs, list, dt, out);
    }

    std::string name() const override { return registered_name; }

    const Law &pair_law() const { return law; }

  private:
    std::string registered_name;
    Law         law;
  };
} // namespace softpack
