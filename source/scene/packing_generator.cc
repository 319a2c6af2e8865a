#include <softpack/base/input_error.h>
#include <softpack/base/parameters.h>
#include <softpack/scene/packing_generator.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace softpack
{
  void generate_random_gas(const ParticleParameters &p, DiscSystem &discs, Domain &domain, const bool periodic)
  {
    const std::size_t n = p.n_particles;
    std::mt19937_64   rng(p.seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);

    discs.resize(n);
    const double d_min = p.mean_diameter * (1 - p.diameter_spread);
    const double d_max = p.mean_diameter * (1 + p.diameter_spread);
    for (std::size_t i = 0; i < n; ++i)
      discs.set_disc(i, 0.5 * (d_min + (d_max - d_min) * unit(rng)), p.density);

    const double side = std::sqrt(discs.total_area() / p.initial_fraction);
    domain            = Domain{0, side, 0, side};

    // Largest first: random sequential addition then rarely fails at φ ≤ 0.5.
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](auto a, auto b) { return discs.radius[a] > discs.radius[b]; });

    // A cell grid of side d_max: a new disc can only overlap discs in the 3x3 cells around it.
    const int n_cells = std::max(1, static_cast<int>(side / d_max));
    const double cell = side / n_cells;
    std::vector<std::vector<std::size_t>> grid(static_cast<std::size_t>(n_cells) * n_cells);

    const std::size_t max_tries = 100000;
    for (const std::size_t i : order)
      {
        const double r = discs.radius[i];
        bool         placed = false;
        for (std::size_t t = 0; t < max_tries && !placed; ++t)
          {
            const double x  = periodic ? side * unit(rng) : r + (side - 2 * r) * unit(rng);
            const double y  = periodic ? side * unit(rng) : r + (side - 2 * r) * unit(rng);
            const int    cx = std::min(n_cells - 1, static_cast<int>(x / cell));
            const int    cy = std::min(n_cells - 1, static_cast<int>(y / cell));
            bool         free = true;
            // Between walls the 3 × 3 cells around (cx, cy) that exist; periodic, all nine, wrapped
            // (a cell met twice in a small grid is only checked twice).
            const int lo = periodic ? -1 : 0, hi = periodic ? n_cells : n_cells - 1;
            for (int a = std::max(lo, cx - 1); a <= std::min(hi, cx + 1) && free; ++a)
              for (int b = std::max(lo, cy - 1); b <= std::min(hi, cy + 1) && free; ++b)
                for (const std::size_t j : grid[((a + n_cells) % n_cells) * n_cells + (b + n_cells) % n_cells])
                  {
                    double dx = x - discs.x[j], dy = y - discs.y[j];
                    if (periodic)
                      {
                        dx -= side * std::round(dx / side);
                        dy -= side * std::round(dy / side);
                      }
                    const double s = r + discs.radius[j];
                    if (dx * dx + dy * dy < s * s)
                      {
                        free = false;
                        break;
                      }
                  }
            if (free)
              {
                discs.x[i] = x;
                discs.y[i] = y;
                grid[cx * n_cells + cy].push_back(i);
                placed = true;
              }
          }
        if (!placed)
          throw InputError("could not place the discs at 'Particles/Initial packing fraction' = " +
                           std::to_string(p.initial_fraction) + ": choose a lower value");
      }

    // κ N soft particles, chosen at random (the same draw for a seed, whatever κ is).
    std::vector<std::size_t> ids(n);
    std::iota(ids.begin(), ids.end(), 0);
    std::shuffle(ids.begin(), ids.end(), rng);
    const auto n_soft = static_cast<std::size_t>(std::lround(p.soft_fraction * n));
    for (std::size_t k = 0; k < n_soft; ++k)
      discs.soft[ids[k]] = 1;

    // Numbering = spatial: the same gas numbered by x (y breaks a tie), so that a rank's share of
    // the domain, cut in x, is a run of whole chunks of bodies.
    if (p.spatial_numbering)
      {
        std::vector<std::size_t> by_x(n);
        std::iota(by_x.begin(), by_x.end(), 0);
        std::sort(by_x.begin(), by_x.end(), [&](const std::size_t a, const std::size_t b) {
          return discs.x[a] < discs.x[b] || (discs.x[a] == discs.x[b] && discs.y[a] < discs.y[b]);
        });
        discs.renumber(by_x);
      }
  }
} // namespace softpack
