#pragma once

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace softpack
{
  class BodyPairList;

  /**
   * @brief The keys of tangential springs: a disc–disc pair (i, j), or a contact point of a soft
   * body (a boundary node, or a point of a boundary segment) against another body or a wall.
   */
  namespace spring_key
  {
    inline std::uint64_t pair(const std::uint32_t i, const std::uint32_t j) { return (std::uint64_t(i) << 32) | j; }
    inline std::uint64_t point(const std::size_t point, const int other)
    {
      return (std::uint64_t(1) << 63) | (std::uint64_t(point) << 24) | std::uint64_t(other + 8);
    }
    inline bool          is_point(const std::uint64_t key) { return key >> 63; }
    /** Of a pair key: its two discs. */
    inline std::uint32_t first(const std::uint64_t key) { return std::uint32_t(key >> 32); }
    inline std::uint32_t second(const std::uint64_t key) { return std::uint32_t(key & 0xffffffffu); }
    /** Of a point key: the point and the other body. */
    inline std::size_t   point_of(const std::uint64_t key) { return (key >> 24) & ((std::uint64_t(1) << 39) - 1); }
    inline int           other_of(const std::uint64_t key) { return int(key & 0xffffff) - 8; }
  } // namespace spring_key

  /**
   * @brief The tangential springs ξ of a mixture's contact points, carried from step to step,
   * held pair after pair in the pair list's order: those of pair p are [begin(p), end(p)), so a
   * contact finds its spring by a short scan, with no search over all of them and no allocation
   * per contact.
   */
  class TangentialSprings
  {
  public:
    /** The spring of one contact point: its key names the point and the two bodies. */
    struct Spring
    {
      std::uint64_t key;
      double        xi;
    };

    /** Springs of pair @p p. */
    std::size_t   begin(const std::size_t p) const { return offsets[p]; }
    std::size_t   end(const std::size_t p) const { return offsets[p + 1]; }
    const Spring &operator[](const std::size_t k) const { return springs[k]; }
    std::size_t   size() const { return springs.size(); }

    /** No springs, for no pair. */
    void clear();

    /** This step's springs of the next pairs: @p ends[k] is where pair k's end in @p next. */
    void append(const std::vector<Spring> &next, const std::vector<std::uint32_t> &ends);

    /**
     * The pair list was rebuilt from (@p old_first, @p old_second): the springs of the pairs that
     * stay are carried over (both lists are sorted by (first, second); a pair that leaves the
     * list is not in contact and has none).
     */
    void carry_over(const std::vector<std::uint32_t> &old_first, const std::vector<std::uint32_t> &old_second,
                    const BodyPairList &list);

    /**
     * Back into pair order from (key, ξ) in any order (a checkpoint): @p pair_of gives the two
     * bodies a key names, lower first.
     */
    void regroup(const std::vector<std::pair<std::uint64_t, double>> &                    by_key,
                 const std::function<std::pair<std::uint32_t, std::uint32_t>(std::uint64_t)> &pair_of,
                 const BodyPairList &                                                    list);

    /** Every (key, ξ), pair after pair. */
    std::vector<std::pair<std::uint64_t, double>> all() const;

  private:
    std::vector<Spring>        springs;
    std::vector<std::uint32_t> offsets{0};
  };
} // namespace softpack
