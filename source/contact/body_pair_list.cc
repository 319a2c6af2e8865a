#include <softpack/base/state_archive.h>
#include <softpack/base/input_error.h>
#include <softpack/contact/body_pair_list.h>
#include <softpack/scene/periodic_cell.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace softpack
{
  void BodyPairList::build(const std::vector<double> &x, const std::vector<double> &y,
                           const std::vector<double> &r, const Domain &domain, const double skin)
  {
    const std::size_t n     = x.size();
    const double      r_max = n ? *std::max_element(r.begin(), r.end()) : 0;
    skin_length             = skin;
    cutoff                  = 2 * r_max + skin;
    if (periodic)
      {
        build_periodic(x, y, r);
        return;
      }
    const int    nx = std::max(1, static_cast<int>(domain.width() / cutoff));
    const int    ny = std::max(1, static_cast<int>(domain.height() / cutoff));
    const double hx = domain.width() / nx, hy = domain.height() / ny;
    std::vector<int> cell(n);
    std::vector<std::uint32_t> start(std::size_t(nx) * ny + 1, 0), members(n);
    for (std::size_t i = 0; i < n; ++i)
      {
        const int cx = std::clamp(static_cast<int>((x[i] - domain.x_min) / hx), 0, nx - 1);
        const int cy = std::clamp(static_cast<int>((y[i] - domain.y_min) / hy), 0, ny - 1);
        ++start[(cell[i] = cy * nx + cx) + 1];
      }
    for (std::size_t c = 1; c < start.size(); ++c)
      start[c] += start[c - 1];
    {
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (std::size_t i = 0; i < n; ++i)
        members[fill[cell[i]]++] = i;
    }
    first.clear();
    second.clear();
    std::vector<std::uint32_t> candidates;
    for (std::size_t i = 0; i < n; ++i)
      {
        candidates.clear();
        const int cx = cell[i] % nx, cy = cell[i] / nx;
        for (int b = std::max(0, cy - 1); b <= std::min(ny - 1, cy + 1); ++b)
          for (int a = std::max(0, cx - 1); a <= std::min(nx - 1, cx + 1); ++a)
            for (std::uint32_t k = start[b * nx + a]; k < start[b * nx + a + 1]; ++k)
              {
                const std::uint32_t j = members[k];
                if (j <= i)
                  continue;
                const double dx = x[j] - x[i], dy = y[j] - y[i], d = r[i] + r[j] + skin;
                if (dx * dx + dy * dy < d * d)
                  candidates.push_back(j);
              }
        append_pairs(i, candidates);
      }
    finish_build(x, y, r);
  }

  void BodyPairList::append_pairs(const std::uint32_t i, std::vector<std::uint32_t> &partners)
  {
    std::sort(partners.begin(), partners.end());
    for (const auto j : partners)
      {
        first.push_back(i);
        second.push_back(j);
      }
  }

  void BodyPairList::finish_build(const std::vector<double> &x, const std::vector<double> &y,
                                  const std::vector<double> &r)
  {
    x_ref = x, y_ref = y, r_ref = r;
    affine_strain = 0;
    ++builds;
  }

  void BodyPairList::build_periodic(const std::vector<double> &x, const std::vector<double> &y,
                                    const std::vector<double> &r)
  {
    const PeriodicCell &c = *periodic;
    // Two images of one body within the cutoff of another would make the minimum image wrong.
    if (!(c.width_a() > 2 * cutoff && c.width_b() > 2 * cutoff))
      {
        std::ostringstream s;
        s << "the periodic cell has become too small for its bodies: its widths " << c.width_a() << " m and "
          << c.width_b() << " m across the faces must exceed twice (the largest bounding diameter + the skin) ("
          << 2 * cutoff << " m); use more bodies";
        throw InputError(s.str());
      }
    const std::size_t n  = x.size();
    const int         na = std::max(1, static_cast<int>(c.width_a() / cutoff));
    const int         nb = std::max(1, static_cast<int>(c.width_b() / cutoff));
    std::vector<int>  bin(n);
    std::vector<std::uint32_t> start(std::size_t(na) * nb + 1, 0), members(n);
    for (std::size_t i = 0; i < n; ++i)
      {
        double sa, sb;
        c.fractional(x[i] - c.origin_x(), y[i] - c.origin_y(), sa, sb);
        sa -= std::floor(sa), sb -= std::floor(sb);
        const int ba = std::clamp(static_cast<int>(sa * na), 0, na - 1);
        const int bb = std::clamp(static_cast<int>(sb * nb), 0, nb - 1);
        ++start[(bin[i] = bb * na + ba) + 1];
      }
    for (std::size_t k = 1; k < start.size(); ++k)
      start[k] += start[k - 1];
    {
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (std::size_t i = 0; i < n; ++i)
        members[fill[bin[i]]++] = i;
    }
    first.clear();
    second.clear();
    std::vector<std::uint32_t> candidates;
    std::vector<int>           near;
    for (std::size_t i = 0; i < n; ++i)
      {
        // The bins around i's, round the faces; fewer than three bins along an edge repeat.
        near.clear();
        const int ba = bin[i] % na, bb = bin[i] / na;
        for (int db = -1; db <= 1; ++db)
          for (int da = -1; da <= 1; ++da)
            near.push_back(((bb + db + nb) % nb) * na + (ba + da + na) % na);
        std::sort(near.begin(), near.end());
        near.erase(std::unique(near.begin(), near.end()), near.end());
        candidates.clear();
        for (const int k : near)
          for (std::uint32_t m = start[k]; m < start[k + 1]; ++m)
            {
              const std::uint32_t j = members[m];
              if (j <= i)
                continue;
              double dx = x[j] - x[i], dy = y[j] - y[i];
              c.minimum_image(dx, dy);
              const double d = r[i] + r[j] + skin_length;
              if (dx * dx + dy * dy < d * d)
                candidates.push_back(j);
            }
        append_pairs(i, candidates);
      }
    finish_build(x, y, r);
  }

  bool BodyPairList::needs_rebuild(const std::vector<double> &x, const std::vector<double> &y,
                                   const std::vector<double> &r) const
  {
    if (x_ref.size() != x.size())
      return true;
    double worst = 0;
    if (periodic) // a body wrapped by a cell vector has not moved
      for (std::size_t i = 0; i < x.size(); ++i)
        {
          double dx = x[i] - x_ref[i], dy = y[i] - y_ref[i];
          periodic->minimum_image(dx, dy);
          worst = std::max(worst, std::hypot(dx, dy) + std::max(0.0, r[i] - r_ref[i]));
        }
    else
      for (std::size_t i = 0; i < x.size(); ++i)
        worst = std::max(worst, std::hypot(x[i] - x_ref[i], y[i] - y_ref[i]) + std::max(0.0, r[i] - r_ref[i]));
    return 2 * worst + affine_strain * cutoff > skin_length;
  }

  void BodyPairList::apply_affine(const double s_x, const double s_y, const double c_x, const double c_y)
  {
    for (std::size_t i = 0; i < x_ref.size(); ++i)
      {
        x_ref[i] = c_x + (x_ref[i] - c_x) * s_x;
        y_ref[i] = c_y + (y_ref[i] - c_y) * s_y;
      }
    affine_strain += std::max(std::abs(1 - s_x), std::abs(1 - s_y));
  }

  void BodyPairList::apply_shear(const double g, const double c_y)
  {
    for (std::size_t i = 0; i < x_ref.size(); ++i)
      x_ref[i] += g * (y_ref[i] - c_y);
    affine_strain += std::abs(g); // a pair distance changes by at most |g| d_y ≤ |g| · cutoff
  }

  void BodyPairList::save(StateArchive &c, const std::string &prefix) const
  {
    c.put_integers(prefix + "first", first);
    c.put_integers(prefix + "second", second);
    c.put(prefix + "x_ref", x_ref);
    c.put(prefix + "y_ref", y_ref);
    c.put(prefix + "r_ref", r_ref);
    c.put(prefix + "scalars", std::vector<double>{skin_length, cutoff, affine_strain});
    c.put_integer(prefix + "builds", builds);
  }

  void BodyPairList::load(const StateArchive &c, const std::string &prefix)
  {
    first        = c.get_integers<std::uint32_t>(prefix + "first");
    second       = c.get_integers<std::uint32_t>(prefix + "second");
    x_ref        = c.get_reals(prefix + "x_ref");
    y_ref        = c.get_reals(prefix + "y_ref");
    r_ref        = c.get_reals(prefix + "r_ref");
    const auto s = c.get_reals(prefix + "scalars");
    skin_length = s.at(0), cutoff = s.at(1), affine_strain = s.at(2);
    builds = c.get_integer(prefix + "builds");
  }
} // namespace softpack
