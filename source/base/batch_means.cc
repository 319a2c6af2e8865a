// Batch means: the error of a time mean whose samples are correlated (the steady rows of a
// loading protocol's time series), shared by the shear and the biaxial test.
#include <softpack/base/batch_means.h>

#include <algorithm>
#include <cmath>

namespace softpack
{
  std::pair<double, double> batch_mean_and_error(const std::vector<double> &v)
  {
    std::vector<double> x;
    for (const double a : v)
      if (std::isfinite(a))
        x.push_back(a);
    if (x.empty())
      return {NAN, NAN};
    double m = 0;
    for (const double a : x)
      m += a;
    m /= x.size();
    const std::size_t n_blocks = std::min<std::size_t>(10, x.size());
    if (n_blocks < 2)
      return {m, NAN};
    std::vector<double>      blocks(n_blocks, 0.0);
    std::vector<std::size_t> counts(n_blocks, 0);
    for (std::size_t k = 0; k < x.size(); ++k)
      {
        const std::size_t b = k * n_blocks / x.size();
        blocks[b] += x[k];
        ++counts[b];
      }
    double bm = 0, var = 0;
    for (std::size_t b = 0; b < n_blocks; ++b)
      bm += (blocks[b] /= counts[b]) / n_blocks;
    for (const double b : blocks)
      var += (b - bm) * (b - bm) / (n_blocks - 1);
    return {m, std::sqrt(var / n_blocks)};
  }
} // namespace softpack
