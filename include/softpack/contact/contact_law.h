#pragma once

#include <algorithm>
#include <cmath>

namespace softpack
{
  /**
   * @brief The penalty contact law: Hookean normal spring with viscous damping, tangential spring
   * with history capped by Coulomb friction.
   *
   * In 2D the tangent plane of a contact is the line t = (-n_y, n_x), so the tangential spring
   * is one signed length ξ along the current t: it turns with the contact by construction, and
   * projecting it onto the new tangent never shortens it (the 3D "rotate the history" step is exact
   * here). All forces are per unit thickness.
   */
  struct ContactLaw
  {
    double normal_stiffness     = 1e10; // k_n
    double tangential_stiffness = 9e9;  // k_t
    double friction             = 0.1;  // μ
    double damping_ratio        = 0.0;  // ζ of the normal dashpot, c = 2 ζ √(m_eff k_n)

    /**
     * Restitution coefficient of a binary collision under this law, for damping ratio ζ < 1.
     * The dashpot may not pull (f_n >= 0), so the bodies part when k_n δ = c v_n, before the
     * spring is unloaded; the exact result is Schwager & Pöschel, Granular Matter 9 (2007) 465:
     * e = exp(-ζ/√(1-ζ²) (π - atan(2ζ√(1-ζ²)/(1-2ζ²)))) for ζ < 1/√2, and
     * e = exp(-ζ/√(1-ζ²) atan(2ζ√(1-ζ²)/(2ζ²-1))) above (e >= 0.135 as ζ -> 1).
     */
    static double restitution_from_damping_ratio(const double zeta)
    {
      if (zeta <= 0)
        return 1.0;
      const double w = std::sqrt(1 - zeta * zeta), a = 2 * zeta * w, b = 1 - 2 * zeta * zeta;
      const double angle = b > 0 ? M_PI - std::atan(a / b) : (b < 0 ? std::atan(a / -b) : 0.5 * M_PI);
      return std::exp(-zeta / w * angle);
    }

    /** ζ that gives a binary collision the restitution coefficient e (bisection; e = 1: ζ = 0). */
    static double damping_ratio_from_restitution(const double e)
    {
      if (e >= 1.0)
        return 0.0;
      double lo = 0, hi = 0.999;
      for (int k = 0; k < 100; ++k)
        {
          const double mid = 0.5 * (lo + hi);
          (restitution_from_damping_ratio(mid) > e ? lo : hi) = mid;
        }
      return 0.5 * (lo + hi);
    }

    struct Force
    {
      double normal;     // along n, on the second body; >= 0 (no adhesion)
      double tangential; // along t, on the second body
      bool   sliding;
    };

    /**
     * @p overlap δ > 0, @p v_n and @p v_t the second body's velocity at the contact relative to
     * the first along n and t, @p m_eff the reduced mass; updates the history @p xi.
     */
    Force force(const double overlap,
                const double v_n,
                const double v_t,
                const double m_eff,
                const double dt,
                double &     xi) const
    {
      const double c   = 2.0 * damping_ratio * std::sqrt(m_eff * normal_stiffness);
      const double f_n = std::max(0.0, normal_stiffness * overlap - c * v_n);
      xi += v_t * dt;
      double       f_t   = -tangential_stiffness * xi;
      const double f_max = friction * f_n;
      bool         slide = false;
      if (std::abs(f_t) > f_max)
        {
          f_t   = std::copysign(f_max, f_t);
          xi    = tangential_stiffness > 0 ? -f_t / tangential_stiffness : 0.0;
          slide = true;
        }
      return {f_n, f_t, slide};
    }
  };
} // namespace softpack
