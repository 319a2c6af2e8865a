#pragma once

#include <cstddef>
#include <vector>

namespace softpack
{
  /**
   * @brief Maximum-likelihood Weibull fit (SPEC §5): P(x) = (m/v)(x/v)^{m−1} e^{−(x/v)^m}.
   *
   * m solves Σ x^m ln x / Σ x^m − 1/m − mean(ln x) = 0 (monotone in m; bracketed TOMS 748),
   * then v = (mean x^m)^{1/m}. The 95 % intervals are Wald's, ±1.96 standard errors from the
   * inverse of the observed Fisher information (the negative Hessian of ln L at the MLE).
   */
  struct WeibullFit
  {
    double      m = 0, m_low = 0, m_high = 0;
    double      v = 0, v_low = 0, v_high = 0;
    std::size_t n = 0;
  };

  /** Non-positive samples are left out (ln x); fewer than two left, or all equal, give NaNs. */
  WeibullFit fit_weibull(const std::vector<double> &samples);
} // namespace softpack
