#pragma once

#include <map>
#include <vector>

namespace softpack
{
  /** @brief The cell order distribution P(n): order → fraction of cells. */
  std::map<unsigned int, double> cell_order_distribution(const std::vector<unsigned int> &orders);

  /**
   * @brief The maximum-entropy COD without stability (SPEC §5): P(n) = A e^{−λ₂ n} on
   * 3 ≤ n ≤ C, with Σ (k − n̄) e^{−λ₂ k} = 0 and A⁻¹ = Σ e^{−λ₂ k}.
   */
  struct MaxEntropyDistribution
  {
    double lambda2 = 0;
    std::map<unsigned int, double> p;
  };

  /** λ₂ from a bracketing root solve (Boost.Math TOMS 748) of the mean order, which falls
   * monotonically from C to 3 as λ₂ grows; n̄ at or beyond 3 or C puts all weight there. */
  MaxEntropyDistribution max_entropy_distribution(double mean_order, unsigned int max_order);
} // namespace softpack
