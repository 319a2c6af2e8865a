#include <softpack/dynamics/gas_compression.h>
#include <softpack/dynamics/packing_solver.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace softpack
{
  namespace gas_compression
  {
    unsigned long steps_to_first_contact(const DiscSystem &b, const Domain &domain, const double s)
    {
      // The largest contact ratio ρ = (r_i + r_j)/d_ij (or r_i/ℓ_i): contact once sⁿ ≤ ρ.
      const std::size_t n = b.size();
      double            rho = 0;
      for (std::size_t i = 0; i < n; ++i)
        for (const double l : {b.x[i] - domain.x_min, domain.x_max - b.x[i], b.y[i] - domain.y_min, domain.y_max - b.y[i]})
          rho = std::max(rho, l > 0 ? b.radius[i] / l : INFINITY);
      // Pairs, swept in x: a pair with ρ_ij > ρ is closer than (r_i + r_j)/ρ ≤ 2 r_max/ρ in x.
      std::vector<std::size_t> order(n);
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](std::size_t u, std::size_t v) { return b.x[u] < b.x[v]; });
      const double r_max = n ? *std::max_element(b.radius.begin(), b.radius.end()) : 0;
      for (std::size_t a = 0; a < n && std::isfinite(rho); ++a)
        for (std::size_t c = a + 1; c < n; ++c)
          {
            const std::size_t i = order[a], j = order[c];
            const double      dx = b.x[j] - b.x[i];
            if (dx * rho > 2 * r_max)
              break;
            const double dy = b.y[j] - b.y[i], d = std::sqrt(dx * dx + dy * dy);
            rho = std::max(rho, d > 0 ? (b.radius[i] + b.radius[j]) / d : INFINITY);
          }
      if (!(rho < 1))
        return 0;
      // The smallest n with sⁿ ≤ ρ.
      return static_cast<unsigned long>(std::ceil(std::log(rho) / std::log(s)));
    }

    unsigned long steps_to_first_contact(const DiscSystem &b, const PeriodicCell &cell, const double s)
    {
      // Pairs swept in x round the cell: each pair is met from the disc whose forward x distance
      // to the other, across the face if need be, is at most half the cell's x period.
      const std::size_t n = b.size();
      double            rho = 0;
      std::vector<std::size_t> order(n);
      std::vector<double>      x(n);
      for (std::size_t i = 0; i < n; ++i)
        {
          double sa, sb;
          cell.fractional(b.x[i] - cell.origin_x(), b.y[i] - cell.origin_y(), sa, sb);
          x[i] = sa - std::floor(sa); // fractional along a: the sweep axis
        }
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](std::size_t u, std::size_t v) { return x[u] < x[v]; });
      const double r_max = n ? *std::max_element(b.radius.begin(), b.radius.end()) : 0;
      const double width = cell.width_a(); // a fractional step ds along a is at least ds·width apart
      for (std::size_t a = 0; a < n && std::isfinite(rho); ++a)
        for (std::size_t k = 1; k < n; ++k)
          {
            const std::size_t i = order[a], j = order[(a + k) % n];
            const double      ds = x[j] - x[i] + (a + k >= n ? 1.0 : 0.0);
            if (ds > 0.5 || (rho > 0 && ds * width * rho > 2 * r_max))
              break;
            double dx = b.x[j] - b.x[i], dy = b.y[j] - b.y[i];
            cell.minimum_image(dx, dy);
            const double d = std::sqrt(dx * dx + dy * dy);
            rho = std::max(rho, d > 0 ? (b.radius[i] + b.radius[j]) / d : INFINITY);
          }
      if (!(rho < 1) || rho == 0)
        return 0;
      return static_cast<unsigned long>(std::ceil(std::log(rho) / std::log(s)));
    }

    bool at_rest_without_contact(const PackingSolver &solver)
    {
      if (!solver.network().contacts.empty())
        return false;
      for (const double ke : solver.kinetic_energies())
        if (ke != 0)
          return false;
      return true;
    }
  } // namespace gas_compression
} // namespace softpack
