#include <softpack/statistics/gamma_fit.h>

#include <boost/math/special_functions/digamma.hpp>
#include <boost/math/special_functions/trigamma.hpp>
#include <boost/math/tools/roots.hpp>

#include <cmath>

namespace softpack
{
  GammaFit fit_gamma_unit_mean(const std::vector<double> &x)
  {
    GammaFit fit;
    fit.n = x.size();
    fit.alpha = fit.alpha_low = fit.alpha_high = NAN;
    if (x.size() < 2)
      return fit;
    double sum = 0, sum_log = 0;
    for (const double v : x)
      {
        if (!(v > 0))
          return fit;
        sum += v;
        sum_log += std::log(v);
      }
    // s = ln x̄ − mean ln x ≥ 0 (Jensen); ln α − ψ(α) falls from ∞ to 0, so one root.
    const double s = std::log(sum / x.size()) - sum_log / x.size();
    if (!(s > 1e-14))
      return fit;
    const auto f = [s](const double a) { return std::log(a) - boost::math::digamma(a) - s; };
    // ln α − ψ(α) ≈ 1/(2α) for large α, ≈ 1/α for small: a bracket from both asymptotes.
    double lo = 0.25 / s, hi = 1.0 / s;
    while (f(lo) < 0)
      lo /= 2;
    while (f(hi) > 0)
      hi *= 2;
    std::uintmax_t iterations = 200;
    const auto root = boost::math::tools::toms748_solve(f, lo, hi, boost::math::tools::eps_tolerance<double>(50),
                                                        iterations);
    const double a     = 0.5 * (root.first + root.second);
    const double var   = a / (x.size() * (a * boost::math::trigamma(a) - 1));
    const double z     = 1.959963984540054;
    fit.alpha          = a;
    fit.alpha_low      = a - z * std::sqrt(var);
    fit.alpha_high     = a + z * std::sqrt(var);
    return fit;
  }
} // namespace softpack
