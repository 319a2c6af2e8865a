#include <softpack/base/input_error.h>
#include <softpack/statistics/cell_order_distribution.h>

#include <boost/math/tools/roots.hpp>

#include <cmath>

namespace softpack
{
  std::map<unsigned int, double> cell_order_distribution(const std::vector<unsigned int> &orders)
  {
    std::map<unsigned int, double> p;
    for (const auto n : orders)
      p[n] += 1.0;
    for (auto &e : p)
      e.second /= orders.size();
    return p;
  }

  namespace
  {
    /** P(k) ∝ e^{−λ(k − k₀)} with k₀ the end that keeps every exponent ≤ 0 (no overflow). */
    std::vector<double> weights(const double lambda, const unsigned int c)
    {
      std::vector<double> w;
      const double        k0 = lambda >= 0 ? 3.0 : double(c);
      double              sum = 0;
      for (unsigned int k = 3; k <= c; ++k)
        {
          w.push_back(std::exp(-lambda * (k - k0)));
          sum += w.back();
        }
      for (auto &v : w)
        v /= sum;
      return w;
    }

    double mean_of(const double lambda, const unsigned int c)
    {
      const auto w = weights(lambda, c);
      double     m = 0;
      for (unsigned int k = 3; k <= c; ++k)
        m += k * w[k - 3];
      return m;
    }
  } // namespace

  MaxEntropyDistribution max_entropy_distribution(const double mean_order, const unsigned int c)
  {
    if (!(c >= 3) || !std::isfinite(mean_order))
      throw InputError("the max-entropy cell-order distribution needs cells of order 3 or more");
    MaxEntropyDistribution d;
    if (c == 3 || mean_order <= 3 || mean_order >= c)
      {
        const unsigned int at = c == 3 || mean_order <= 3 ? 3 : c;
        d.lambda2             = c == 3 ? 0 : at == 3 ? INFINITY : -INFINITY;
        for (unsigned int k = 3; k <= c; ++k)
          d.p[k] = k == at ? 1.0 : 0.0;
        return d;
      }
    // Σ (k − n̄) e^{−λk} = 0 is ⟨k⟩_λ = n̄: ⟨k⟩_λ falls from C to 3, so the root is bracketed
    // by ±L once L is large enough; widen until it is.
    const auto f = [&](const double l) { return mean_of(l, c) - mean_order; };
    double     lo = -1, hi = 1;
    while (f(lo) < 0 && lo > -1e6)
      lo *= 2;
    while (f(hi) > 0 && hi < 1e6)
      hi *= 2;
    std::uintmax_t iterations = 200;
    const auto     root = boost::math::tools::toms748_solve(f, lo, hi, boost::math::tools::eps_tolerance<double>(50),
                                                        iterations);
    d.lambda2            = 0.5 * (root.first + root.second);
    const auto w         = weights(d.lambda2, c);
    for (unsigned int k = 3; k <= c; ++k)
      d.p[k] = w[k - 3];
    return d;
  }
} // namespace softpack
