#pragma once

#include <softpack/scene/domain.h>

#include <cstdint>
#include <string>
#include <vector>

namespace softpack
{
  class StateArchive;
  class PeriodicCell;

  /**
   * @brief Bounding-circle broad phase over bodies: the pairs (i < j) whose bounding circles
   * come within a skin, from a cell list in O(N), rebuilt only when some body may have moved or
   * grown (bounding radius) by more than half the skin since the last build, affine strain
   * included (as NeighbourList does for discs).
   *
   * In a periodic cell (set_periodic()) the grid lies over fractional coordinates and wraps
   * across the faces, a pair is kept by the minimum image of its centres (the narrow phase takes
   * the image shift from the centres again, PeriodicCell::image_shift), and a displacement is a
   * minimum image too, so a body wrapped back into the cell by a cell vector has not moved.
   */
  class BodyPairList
  {
  public:
    std::vector<std::uint32_t> first, second;

    void build(const std::vector<double> &x, const std::vector<double> &y, const std::vector<double> &r,
               const Domain &domain, double skin);
    bool needs_rebuild(const std::vector<double> &x, const std::vector<double> &y,
                       const std::vector<double> &r) const;
    void apply_affine(double s_x, double s_y, double c_x, double c_y);
    /** A simple shear of the references: x += g (y − c_y) (the cell's, PeriodicCell::shear). */
    void apply_shear(double g, double c_y);
    /** Pairs by the minimum image in @p cell (owned by the caller, strained in place); null: walls. */
    void set_periodic(const PeriodicCell *cell) { periodic = cell; }
    std::size_t   n_pairs() const { return first.size(); }
    unsigned long n_builds() const { return builds; }

    void save(StateArchive &c, const std::string &prefix) const;
    void load(const StateArchive &c, const std::string &prefix);

  private:
    std::vector<double> x_ref, y_ref, r_ref;
    double              skin_length = 0, cutoff = 0, affine_strain = 0;
    unsigned long       builds = 0;
    const PeriodicCell *periodic = nullptr;

    void build_periodic(const std::vector<double> &x, const std::vector<double> &y, const std::vector<double> &r);
    /** Body i's partners (sorted here) appended as pairs (i, j): the order both builds give. */
    void append_pairs(std::uint32_t i, std::vector<std::uint32_t> &partners);
    /** The end of a build: the reference positions and radii for needs_rebuild(). */
    void finish_build(const std::vector<double> &x, const std::vector<double> &y, const std::vector<double> &r);
  };
} // namespace softpack
