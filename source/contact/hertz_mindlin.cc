#include <softpack/contact/hertz_mindlin.h>

#include <algorithm>
#include <cmath>

namespace softpack
{
  double HertzMindlinDiscLaw::restitution_from_damping_ratio(const double zeta)
  {
    if (zeta <= 0)
      return 1.0;
    // x'' = a(x, x'): the elastic force and the dashpot on the tangent stiffness, never pulling.
    const double c   = 2 * zeta * std::sqrt(1.5);
    auto         acc = [c](const double x, const double v) {
      const double xp = std::max(x, 0.0);
      return -std::max(0.0, xp * std::sqrt(xp) + c * std::sqrt(std::sqrt(xp)) * v);
    };
    // RK4; the undamped contact lasts 3.22 (dimensionless), 16000 steps and more.
    const double h = 2e-4;
    double       x = 0, v = 1;
    for (long k = 0; k < 10000000 && (k == 0 || x > 0); ++k)
      {
        const double k1x = v, k1v = acc(x, v);
        const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
        const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
        const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
        x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
        v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        if (v <= 0 && acc(x, v) == 0) // parted: the dashpot holds the force at zero, free flight from here
          break;
      }
    return std::max(0.0, -v);
  }

  double HertzMindlinDiscLaw::damping_ratio_from_restitution(const double e)
  {
    if (e >= 1.0)
      return 0.0;
    double lo = 0, hi = 10;
    for (int k = 0; k < 50; ++k)
      {
        const double mid = 0.5 * (lo + hi);
        (restitution_from_damping_ratio(mid) > e ? lo : hi) = mid;
      }
    return 0.5 * (lo + hi);
  }
} // namespace softpack
