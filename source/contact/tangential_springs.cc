#include <softpack/contact/body_pair_list.h>
#include <softpack/contact/tangential_springs.h>

#include <algorithm>
#include <tuple>

namespace softpack
{
  void TangentialSprings::clear()
  {
    springs.clear();
    offsets.assign(1, 0);
  }

  void TangentialSprings::append(const std::vector<Spring> &next, const std::vector<std::uint32_t> &ends)
  {
    const std::uint32_t offset = springs.size();
    springs.insert(springs.end(), next.begin(), next.end());
    for (const auto e : ends)
      offsets.push_back(offset + e);
  }

  void TangentialSprings::carry_over(const std::vector<std::uint32_t> &old_first,
                                     const std::vector<std::uint32_t> &old_second, const BodyPairList &list)
  {
    // Walk both sorted lists side by side.
    std::vector<Spring>        carried;
    std::vector<std::uint32_t> begin{0};
    std::size_t                q = 0;
    for (std::size_t p = 0; p < list.n_pairs(); ++p)
      {
        const auto key = std::make_pair(list.first[p], list.second[p]);
        while (q < old_first.size() && std::make_pair(old_first[q], old_second[q]) < key)
          ++q;
        if (q < old_first.size() && std::make_pair(old_first[q], old_second[q]) == key && q + 1 < offsets.size())
          carried.insert(carried.end(), springs.begin() + offsets[q], springs.begin() + offsets[q + 1]);
        begin.push_back(carried.size());
      }
    springs.swap(carried);
    offsets.swap(begin);
  }

  void TangentialSprings::regroup(const std::vector<std::pair<std::uint64_t, double>> &                    by_key,
                                  const std::function<std::pair<std::uint32_t, std::uint32_t>(std::uint64_t)> &pair_of,
                                  const BodyPairList &                                                    list)
  {
    std::vector<std::tuple<std::uint32_t, std::uint32_t, Spring>> by_pair;
    for (const auto &[key, xi] : by_key)
      {
        const auto [a, b] = pair_of(key);
        by_pair.emplace_back(a, b, Spring{key, xi});
      }
    std::stable_sort(by_pair.begin(), by_pair.end(), [](const auto &u, const auto &v) {
      return std::tie(std::get<0>(u), std::get<1>(u)) < std::tie(std::get<0>(v), std::get<1>(v));
    });
    clear();
    std::size_t e = 0;
    for (std::size_t p = 0; p < list.n_pairs(); ++p)
      {
        const auto pair = std::make_pair(list.first[p], list.second[p]);
        while (e < by_pair.size() && std::make_pair(std::get<0>(by_pair[e]), std::get<1>(by_pair[e])) < pair)
          ++e; // not in the list: not in contact
        for (; e < by_pair.size() && std::make_pair(std::get<0>(by_pair[e]), std::get<1>(by_pair[e])) == pair; ++e)
          springs.push_back(std::get<2>(by_pair[e]));
        offsets.push_back(springs.size());
      }
  }

  std::vector<std::pair<std::uint64_t, double>> TangentialSprings::all() const
  {
    std::vector<std::pair<std::uint64_t, double>> h;
    h.reserve(springs.size());
    for (const auto &sp : springs)
      h.emplace_back(sp.key, sp.xi);
    return h;
  }
} // namespace softpack
