#pragma once
// What the unit tests print: a value, what was expected, the tolerance and whether it held;
// the tally decides the exit status.

#include <cmath>
#include <cstdio>

namespace softpack_tests
{
  inline int n_failed = 0;

  inline void check(const char *what, const double value, const double expected, const double tol)
  {
    const bool ok = std::abs(value - expected) <= tol;
    n_failed += !ok;
    std::printf("%-58s %12.6f  expected %10.6f ± %.1e  %s\n", what, value, expected, tol, ok ? "ok" : "FAILED");
  }

  /** value < limit (a ratio to its tolerance, say). */
  inline void check_below(const char *what, const double value, const double limit)
  {
    const bool ok = value < limit;
    n_failed += !ok;
    std::printf("%-58s %12.6f  below      %10.6f  %s\n", what, value, limit, ok ? "ok" : "FAILED");
  }

  /** Prints the verdict and returns the exit status. */
  inline int report()
  {
    std::printf("%s\n", n_failed == 0 ? "all checks passed" : "SOME CHECKS FAILED");
    return n_failed == 0 ? 0 : 1;
  }
} // namespace softpack_tests
