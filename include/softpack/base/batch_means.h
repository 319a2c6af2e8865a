#pragma once

#include <utility>
#include <vector>

namespace softpack
{
  /**
   * Mean and standard error of @p v by batch means: the series cut into (at most) ten
   * consecutive blocks, the error the blocks' standard deviation over √blocks, so that rows
   * correlated over less than a block do not shrink it. NaN entries are left out; the error is
   * NaN with fewer than two values, both are NaN with none.
   */
  std::pair<double, double> batch_mean_and_error(const std::vector<double> &v);
} // namespace softpack
