#pragma once

#include <softpack/scene/domain.h>

#include <cstdint>
#include <string>
#include <vector>

namespace softpack
{
  class StateArchive;

  /**
   * @brief Bounding-circle broad phase over bodies: the pairs (i < j) whose bounding circles
   * come within a skin, from a cell list in O(N), rebuilt only when some body may have moved or
   * grown (bounding radius) by more than half the skin since the last build, affine strain
   * included (as NeighbourList does for discs).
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
    std::size_t   n_pairs() const { return first.size(); }
    unsigned long n_builds() const { return builds; }

    void save(StateArchive &c, const std::string &prefix) const;
    void load(const StateArchive &c, const std::string &prefix);

  private:
    std::vector<double> x_ref, y_ref, r_ref;
    double              skin_length = 0, cutoff = 0, affine_strain = 0;
    unsigned long       builds = 0;
  };
} // namespace softpack
