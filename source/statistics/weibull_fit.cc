#include <softpack/statistics/weibull_fit.h>

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>

namespace softpack
{
  WeibullFit fit_weibull(const std::vector<double> &samples)
  {
    WeibullFit fit;
    fit.m = fit.m_low = fit.m_high = fit.v = fit.v_low = fit.v_high = NAN;
    std::vector<double> x;
    for (const double v : samples)
      if (v > 0 && std::isfinite(v))
        x.push_back(v);
    fit.n = x.size();
    if (x.size() < 2)
      return fit;
    // Scaled by the largest sample, so x^m stays in (0, 1] for any m > 0.
    const double scale = *std::max_element(x.begin(), x.end());
    std::vector<double> y, ly;
    double mean_log = 0;
    for (const double v : x)
      {
        y.push_back(v / scale);
        ly.push_back(std::log(v / scale));
        mean_log += ly.back() / x.size();
      }
    if (!(mean_log < -1e-14))
      return fit; // all equal
    const auto g = [&](const double m) {
      double s0 = 0, s1 = 0;
      for (std::size_t i = 0; i < y.size(); ++i)
        {
          const double t = std::exp(m * ly[i]);
          s0 += t;
          s1 += t * ly[i];
        }
      return s1 / s0 - 1 / m - mean_log;
    };
    // g rises from −∞ (m → 0) to −mean ln y > 0 (m → ∞): widen a bracket until it holds the root.
    double lo = 0.5, hi = 2;
    while (g(lo) > 0 && lo > 1e-8)
      lo /= 2;
    while (g(hi) < 0 && hi < 1e8)
      hi *= 2;
    std::uintmax_t iterations = 200;
    const auto root = boost::math::tools::toms748_solve(g, lo, hi, boost::math::tools::eps_tolerance<double>(50),
                                                        iterations);
    const double m = 0.5 * (root.first + root.second);
    double       s0 = 0;
    for (const double l : ly)
      s0 += std::exp(m * l);
    const double n = x.size();
    const double v = std::pow(s0 / n, 1 / m); // in units of scale

    // Observed information, with t = (x/v)^m, L = ln(x/v) and Σ t = n at the MLE:
    // −∂²/∂m² = n/m² + Σ t L², −∂²/∂v² = n m²/v², −∂²/∂m∂v = −(m/v) Σ t L.
    double tl = 0, tl2 = 0;
    for (const double l : ly)
      {
        const double L = l - std::log(v), t = std::exp(m * L);
        tl += t * L;
        tl2 += t * L * L;
      }
    const double imm = n / (m * m) + tl2, ivv = n * m * m / (v * v), imv = -(m / v) * tl;
    const double det = imm * ivv - imv * imv;
    const double z   = 1.959963984540054;
    const double sm  = std::sqrt(ivv / det), sv = std::sqrt(imm / det);
    fit.m      = m;
    fit.m_low  = m - z * sm;
    fit.m_high = m + z * sm;
    fit.v      = v * scale;
    fit.v_low  = (v - z * sv) * scale;
    fit.v_high = (v + z * sv) * scale;
    return fit;
  }
} // namespace softpack
