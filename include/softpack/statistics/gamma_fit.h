#pragma once

#include <cstddef>
#include <vector>

namespace softpack
{
  /**
   * @brief Maximum-likelihood Γ fit of u = x / x̄ (SPEC §5): P(u) = α^α/Γ(α) u^{α−1} e^{−αu}.
   *
   * The likelihood equation is ln α − ψ(α) = ln x̄ − mean(ln x), the same as the shape equation
   * of a free two-parameter Γ, so normalising by the sample mean costs nothing. The 95 %
   * interval is Wald's from the Fisher information of the two-parameter model,
   * Var α̂ = α / (n (α ψ′(α) − 1)) (observed = expected here: the Hessian holds no data).
   */
  struct GammaFit
  {
    double      alpha = 0, alpha_low = 0, alpha_high = 0;
    std::size_t n = 0;
  };

  /** Samples must be positive; fewer than two, or all equal, give NaNs. */
  GammaFit fit_gamma_unit_mean(const std::vector<double> &samples);
} // namespace softpack
