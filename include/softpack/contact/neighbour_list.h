#pragma once

#include <softpack/scene/disc_system.h>
#include <softpack/scene/domain.h>
#include <softpack/scene/periodic_cell.h>

#include <cstdint>
#include <string>
#include <vector>

namespace softpack
{
  class StateArchive;

  /**
   * @brief Verlet list of disc pairs within contact distance plus a skin, built from a cell list
   * in O(N), with the tangential history of each pair carried across rebuilds.
   *
   * Pairs are kept sorted by (first, second), first < second. The incidence lists give, for each
   * disc, its pairs in increasing order, so that forces are gathered per disc in a fixed order
   * (identical results for any number of threads).
   *
   * Between walls, pairs are plain differences. In a periodic cell (set_periodic()), the cell
   * list wraps across the faces and every distance is a minimum image: the pair loops ask
   * periodic_cell() and take the minimum image of each pair's difference.
   */
  class NeighbourList
  {
  public:
    std::vector<std::uint32_t> first, second; // pair (first < second)
    std::vector<double>        history;       // tangential spring ξ of each pair
    std::vector<std::uint32_t> incidence_offset; // size N+1
    std::vector<std::uint32_t> incidence;        // 2·pair + (disc is the pair's second)

    /**
     * Disc @p i's share of its pairs' forces (the force by first on second is +f) and torques,
     * added in the incidence order: the one order of additions every solver uses, so that the
     * threaded, the serial and the distributed runs give the same bits.
     */
    void gather(const std::size_t i, const std::vector<double> &pair_fx, const std::vector<double> &pair_fy,
                const std::vector<double> &tq_first, const std::vector<double> &tq_second, double &fx, double &fy,
                double &tq) const
    {
      for (std::uint32_t k = incidence_offset[i]; k < incidence_offset[i + 1]; ++k)
        {
          const std::uint32_t entry = incidence[k], p = entry >> 1;
          if (entry & 1)
            {
              fx += pair_fx[p];
              fy += pair_fy[p];
              tq += tq_second[p];
            }
          else
            {
              fx -= pair_fx[p];
              fy -= pair_fy[p];
              tq += tq_first[p];
            }
        }
    }

    /**
     * Makes the list periodic in @p cell (before the first build; the caller keeps the cell and
     * strains it in place). Throws InputError at a build if the cell is narrower than twice the
     * largest pair distance (the minimum image would be ambiguous).
     */
    void set_periodic(const PeriodicCell *cell) { periodic = cell; }
    const PeriodicCell *periodic_cell() const { return periodic; }

    /**
     * Throws InputError if @p cell is narrower than twice @p cutoff (what a periodic build
     * checks with its own cutoff): a list over part of the discs checks with the whole packing's.
     */
    static void check_periodic_width(const PeriodicCell &cell, double cutoff);

    /**
     * Builds the list for the current positions, keeping the history of pairs that persist;
     * @p domain is ignored in a periodic cell.
     */
    void build(const DiscSystem &discs, const Domain &domain, double skin);

    /**
     * Whether some pair may have come within contact distance unseen: twice the largest
     * non-affine displacement plus the affine approach over the cutoff exceeds the skin.
     */
    bool needs_rebuild(const DiscSystem &discs) const;

    /**
     * Moves disc @p i's reference position by (s_x, s_y): what wrapping it into the periodic cell
     * moved it by, so that the displacement since the build stays the true one.
     */
    void shift_reference(const std::size_t i, const double s_x, const double s_y)
    {
      if (i < x_ref.size())
        {
          x_ref[i] += s_x;
          y_ref[i] += s_y;
        }
    }

    /** Records an affine strain of the positions about (c_x, c_y): scale factors s_x, s_y. */
    void apply_affine(double s_x, double s_y, double c_x, double c_y);

    /** Records a simple shear of the positions by @p g about the height @p c_y: x += g (y − c_y). */
    void apply_shear(double g, double c_y);

    std::size_t n_pairs() const { return first.size(); }
    unsigned long n_builds() const { return builds; }

    /** Sets the history of pair (i, j) if it is in the list (for restarts). */
    void set_history(std::uint32_t i, std::uint32_t j, double xi);

    /** Everything, under @p prefix, so that a restart rebuilds at the same steps. */
    void save(StateArchive &c, const std::string &prefix) const;
    void load(const StateArchive &c, const std::string &prefix);

  private:
    /** The candidate pairs (i < j, sorted) from a cell list over the walls' box. */
    void walled_candidates(const DiscSystem &discs, const Domain &domain, std::vector<std::uint32_t> &new_first,
                           std::vector<std::uint32_t> &new_second) const;
    /** The candidate pairs (i < j, sorted) from a cell list over the periodic cell. */
    void periodic_candidates(const DiscSystem &discs, std::vector<std::uint32_t> &new_first,
                             std::vector<std::uint32_t> &new_second) const;

    const PeriodicCell *periodic = nullptr;
    std::vector<double> x_ref, y_ref; // positions at the last build, strained affinely since
    double              skin_length     = 0;
    double              cutoff          = 0; // largest pair distance of the list
    double              affine_strain   = 0; // largest |ε| accumulated since the last build
    unsigned long       builds          = 0;
  };
} // namespace softpack
