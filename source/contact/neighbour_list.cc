#include <softpack/base/input_error.h>
#include <softpack/contact/neighbour_list.h>
#include <softpack/base/state_archive.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace softpack
{
  namespace
  {
    // Incidence lists: pairs of each disc in increasing pair order.
    void incidence_lists(const std::vector<std::uint32_t> &first,
                         const std::vector<std::uint32_t> &second,
                         const std::size_t                 n,
                         std::vector<std::uint32_t>       &incidence_offset,
                         std::vector<std::uint32_t>       &incidence)
    {
      incidence_offset.assign(n + 1, 0);
      for (std::size_t p = 0; p < first.size(); ++p)
        {
          ++incidence_offset[first[p] + 1];
          ++incidence_offset[second[p] + 1];
        }
      for (std::size_t i = 1; i <= n; ++i)
        incidence_offset[i] += incidence_offset[i - 1];
      incidence.resize(2 * first.size());
      std::vector<std::uint32_t> fill(incidence_offset.begin(), incidence_offset.end() - 1);
      for (std::size_t p = 0; p < first.size(); ++p)
        {
          incidence[fill[first[p]]++]  = 2 * p;
          incidence[fill[second[p]]++] = 2 * p + 1;
        }
    }

    /**
     * The discs sorted by bin (a counting sort, stable in disc order): on return @p start[c] ..
     * @p start[c + 1] index the discs of bin c in @p members. @p bin_of holds each disc's bin.
     */
    void sort_into_bins(const std::vector<std::uint32_t> &bin_of, std::vector<std::uint32_t> &start,
                        std::vector<std::uint32_t> &members)
    {
      for (const std::uint32_t c : bin_of)
        ++start[c + 1];
      for (std::size_t c = 1; c < start.size(); ++c)
        start[c] += start[c - 1];
      members.assign(bin_of.size(), 0);
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (std::size_t i = 0; i < bin_of.size(); ++i)
        members[fill[bin_of[i]]++] = i;
    }
  } // namespace

  void NeighbourList::walled_candidates(const DiscSystem &discs, const Domain &domain,
                                        std::vector<std::uint32_t> &new_first,
                                        std::vector<std::uint32_t> &new_second) const
  {
    const std::size_t n    = discs.size();
    const double      skin = skin_length;
    // Cell list over the domain (discs slightly past a wall go to the edge cells).
    const int    nx = std::max(1, static_cast<int>(domain.width() / cutoff));
    const int    ny = std::max(1, static_cast<int>(domain.height() / cutoff));
    const double hx = domain.width() / nx, hy = domain.height() / ny;
    auto         cell_of = [&](std::size_t i) {
      const int cx = std::clamp(static_cast<int>((discs.x[i] - domain.x_min) / hx), 0, nx - 1);
      const int cy = std::clamp(static_cast<int>((discs.y[i] - domain.y_min) / hy), 0, ny - 1);
      return cy * nx + cx;
    };
    std::vector<std::uint32_t> cell_start(static_cast<std::size_t>(nx) * ny + 1, 0), cell_of_disc(n), cell_discs;
    for (std::size_t i = 0; i < n; ++i)
      cell_of_disc[i] = cell_of(i);
    sort_into_bins(cell_of_disc, cell_start, cell_discs);

    std::vector<std::uint32_t> candidates;
    for (std::size_t i = 0; i < n; ++i)
      {
        candidates.clear();
        const int cx = cell_of_disc[i] % nx, cy = cell_of_disc[i] / nx;
        for (int b = std::max(0, cy - 1); b <= std::min(ny - 1, cy + 1); ++b)
          for (int a = std::max(0, cx - 1); a <= std::min(nx - 1, cx + 1); ++a)
            {
              const int c = b * nx + a;
              for (std::uint32_t k = cell_start[c]; k < cell_start[c + 1]; ++k)
                {
                  const std::uint32_t j = cell_discs[k];
                  if (j <= i)
                    continue;
                  const double dx = discs.x[j] - discs.x[i], dy = discs.y[j] - discs.y[i];
                  const double s  = discs.radius[i] + discs.radius[j] + skin;
                  if (dx * dx + dy * dy < s * s)
                    candidates.push_back(j);
                }
            }
        std::sort(candidates.begin(), candidates.end());
        for (const auto j : candidates)
          {
            new_first.push_back(i);
            new_second.push_back(j);
          }
      }
  }

  void NeighbourList::build(const DiscSystem &discs, const Domain &domain, const double skin)
  {
    const std::size_t n     = discs.size();
    const double      r_max = n ? *std::max_element(discs.radius.begin(), discs.radius.end()) : 0;
    skin_length             = skin;
    cutoff                  = 2 * r_max + skin;

    std::vector<std::uint32_t> new_first, new_second;
    new_first.reserve(first.size() + n);
    new_second.reserve(first.size() + n);
    if (periodic)
      periodic_candidates(discs, new_first, new_second);
    else
      walled_candidates(discs, domain, new_first, new_second);

    // Carry the history over: both lists are sorted by (first, second).
    std::vector<double> new_history(new_first.size(), 0.0);
    for (std::size_t a = 0, b = 0; a < first.size() && b < new_first.size();)
      {
        if (first[a] == new_first[b] && second[a] == new_second[b])
          new_history[b++] = history[a++];
        else if (first[a] < new_first[b] || (first[a] == new_first[b] && second[a] < new_second[b]))
          ++a;
        else
          ++b;
      }
    first.swap(new_first);
    second.swap(new_second);
    history.swap(new_history);

    incidence_lists(first, second, n, incidence_offset, incidence);

    x_ref         = discs.x;
    y_ref         = discs.y;
    affine_strain = 0;
    ++builds;
  }

  void NeighbourList::check_periodic_width(const PeriodicCell &cell, const double cutoff)
  {
    // The minimum image is the only image within the cutoff only if the cell is twice as wide.
    if (std::min(cell.width_a(), cell.width_b()) < 2 * cutoff)
      {
        std::ostringstream s;
        s << "the periodic cell (" << cell.width_a() << " by " << cell.width_b()
          << " across its faces) is narrower than twice the largest pair distance " << cutoff
          << " (the largest diameter plus the skin): use more particles or a smaller Neighbour skin";
        throw InputError(s.str());
      }
  }

  void NeighbourList::periodic_candidates(const DiscSystem &discs, std::vector<std::uint32_t> &new_first,
                                          std::vector<std::uint32_t> &new_second) const
  {
    const PeriodicCell &cell = *periodic;
    const std::size_t   n    = discs.size();
    check_periodic_width(cell, cutoff);

    // A cell list in fractional coordinates, wrapped across the faces: n_a × n_b bins at least
    // a cutoff wide; with fewer than three along an axis, the 3 × 3 stencil is made distinct.
    const int na = std::max(1, static_cast<int>(cell.width_a() / cutoff));
    const int nb = std::max(1, static_cast<int>(cell.width_b() / cutoff));
    std::vector<std::uint32_t> bin_start(static_cast<std::size_t>(na) * nb + 1, 0), bin_of(n);
    for (std::size_t i = 0; i < n; ++i)
      {
        double sa, sb;
        cell.fractional(discs.x[i] - cell.origin_x(), discs.y[i] - cell.origin_y(), sa, sb);
        sa -= std::floor(sa);
        sb -= std::floor(sb);
        const int a = std::clamp(static_cast<int>(sa * na), 0, na - 1);
        const int b = std::clamp(static_cast<int>(sb * nb), 0, nb - 1);
        bin_of[i]   = b * na + a;
      }
    std::vector<std::uint32_t> bin_discs;
    sort_into_bins(bin_of, bin_start, bin_discs);

    std::vector<std::uint32_t> candidates;
    std::vector<int>           stencil;
    for (std::size_t i = 0; i < n; ++i)
      {
        candidates.clear();
        stencil.clear();
        const int a0 = bin_of[i] % na, b0 = bin_of[i] / na;
        for (int db = -1; db <= 1; ++db)
          for (int da = -1; da <= 1; ++da)
            stencil.push_back(((b0 + db + nb) % nb) * na + (a0 + da + na) % na);
        std::sort(stencil.begin(), stencil.end());
        stencil.erase(std::unique(stencil.begin(), stencil.end()), stencil.end());
        for (const int c : stencil)
          for (std::uint32_t k = bin_start[c]; k < bin_start[c + 1]; ++k)
            {
              const std::uint32_t j = bin_discs[k];
              if (j <= i)
                continue;
              double dx = discs.x[j] - discs.x[i], dy = discs.y[j] - discs.y[i];
              cell.minimum_image(dx, dy);
              const double s = discs.radius[i] + discs.radius[j] + skin_length;
              if (dx * dx + dy * dy < s * s)
                candidates.push_back(j);
            }
        std::sort(candidates.begin(), candidates.end());
        for (const auto j : candidates)
          {
            new_first.push_back(i);
            new_second.push_back(j);
          }
      }
  }

  bool NeighbourList::needs_rebuild(const DiscSystem &discs) const
  {
    if (x_ref.size() != discs.size())
      return true;
    double max_d2 = 0;
    for (std::size_t i = 0; i < discs.size(); ++i)
      {
        // A disc wrapped across a face had its reference moved with it (shift_reference).
        const double dx = discs.x[i] - x_ref[i], dy = discs.y[i] - y_ref[i];
        max_d2          = std::max(max_d2, dx * dx + dy * dy);
      }
    return 2 * std::sqrt(max_d2) + affine_strain * cutoff > skin_length;
  }

  void NeighbourList::apply_affine(const double s_x, const double s_y, const double c_x, const double c_y)
  {
    for (std::size_t i = 0; i < x_ref.size(); ++i)
      {
        x_ref[i] = c_x + (x_ref[i] - c_x) * s_x;
        y_ref[i] = c_y + (y_ref[i] - c_y) * s_y;
      }
    affine_strain += std::max(std::abs(1 - s_x), std::abs(1 - s_y));
  }

  void NeighbourList::apply_shear(const double g, const double c_y)
  {
    for (std::size_t i = 0; i < x_ref.size(); ++i)
      x_ref[i] += g * (y_ref[i] - c_y);
    affine_strain += std::abs(g); // a pair distance changes by at most |g| d_y ≤ |g| · cutoff
  }

  void NeighbourList::set_history(const std::uint32_t i, const std::uint32_t j, const double xi)
  {
    const std::uint32_t a = std::min(i, j), b = std::max(i, j);
    const auto          begin = std::lower_bound(first.begin(), first.end(), a);
    for (auto it = begin; it != first.end() && *it == a; ++it)
      {
        const std::size_t p = it - first.begin();
        if (second[p] == b)
          {
            history[p] = (i < j) ? xi : -xi;
            return;
          }
      }
  }

  void NeighbourList::save(StateArchive &c, const std::string &prefix) const
  {
    c.put_integers(prefix + "first", first);
    c.put_integers(prefix + "second", second);
    c.put(prefix + "history", history);
    c.put_integers(prefix + "incidence_offset", incidence_offset);
    c.put_integers(prefix + "incidence", incidence);
    c.put(prefix + "x_ref", x_ref);
    c.put(prefix + "y_ref", y_ref);
    c.put(prefix + "scalars", std::vector<double>{skin_length, cutoff, affine_strain});
    c.put_integer(prefix + "builds", builds);
  }

  void NeighbourList::load(const StateArchive &c, const std::string &prefix)
  {
    first            = c.get_integers<std::uint32_t>(prefix + "first");
    second           = c.get_integers<std::uint32_t>(prefix + "second");
    history          = c.get_reals(prefix + "history");
    incidence_offset = c.get_integers<std::uint32_t>(prefix + "incidence_offset");
    incidence        = c.get_integers<std::uint32_t>(prefix + "incidence");
    x_ref            = c.get_reals(prefix + "x_ref");
    y_ref            = c.get_reals(prefix + "y_ref");
    const auto s     = c.get_reals(prefix + "scalars");
    if (s.size() != 3)
      throw InputError("the checkpoint's neighbour list '" + prefix + "' is damaged (not three scalars)");
    skin_length = s[0], cutoff = s[1], affine_strain = s[2];
    builds = c.get_integer(prefix + "builds");

    // A damaged checkpoint must not send the step loop out of its arrays: the list is what
    // build() makes of some positions (pairs in order within the discs, the incidence lists
    // that follow from them), or it is refused.
    const std::size_t n  = x_ref.size();
    bool              ok = y_ref.size() == n && second.size() == first.size() && history.size() == first.size() &&
                         skin_length > 0 && cutoff > 0;
    for (std::size_t p = 0; ok && p < first.size(); ++p)
      ok = first[p] < second[p] && second[p] < n &&
           (p == 0 || std::make_pair(first[p - 1], second[p - 1]) < std::make_pair(first[p], second[p]));
    if (ok)
      {
        std::vector<std::uint32_t> offset, inc;
        incidence_lists(first, second, n, offset, inc);
        ok = offset == incidence_offset && inc == incidence;
      }
    if (!ok)
      throw InputError("the checkpoint's neighbour list '" + prefix + "' is damaged (its pairs or incidence "
                       "lists are not those of " + std::to_string(n) + " discs)");
  }
} // namespace softpack
