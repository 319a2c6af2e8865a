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
