#pragma once

#include <softpack/contact/contact_law.h>

#include <algorithm>
#include <cmath>

namespace softpack
{
  /**
   * @brief Hertz–Mindlin contact between two discs, per unit thickness, in the form of 2D DEM
   * practice (discs behave as spheres in the plane), for disc_pair_loop():
   *
   *   f_n = max(0, (4/3) E* √(δ/R*) δ − c v_n),   c = 2 ζ √(m_eff k_n(δ)),   k_n(δ) = ∂f/∂δ = 2 E* √(δ/R*),
   *   f_t = −k_t(δ) ξ capped at μ f_n,            k_t(δ) = (k_t/k_n) · k_n(δ),
   *
   * with R* = r_i r_j/(r_i + r_j), E* the effective modulus (the `Normal contact modulus`, Pa,
   * read as E* for this law) and ξ the tangential history (a length, as in ContactLaw).
   *
   * Why this form: the exact 2D elastic contact of two cylinders is not a power law (the approach
   * δ(f) ∝ f [ln(…/f) + const] depends on the bodies' whole shape, and its stiffness is nearly
   * linear in δ with a log correction: the Hookean law is the closer model of it). The δ^{3/2}
   * law is the 3D Hertz force of two spheres, (4/3) E* √R* δ^{3/2}, divided by R* to make it a
   * force per unit thickness: f_n/(E* R*) = (4/3)(δ/R*)^{3/2} depends on δ/R* alone, as
   * f_n/(k_n R*) = δ/R* does for the Hookean law, so one modulus in Pa serves both. Its tangent
   * stiffness 2 E* √(δ/R*) stays below E* for δ/R* < 1/4, so the Hookean step estimate with
   * k_n = E* bounds its step. The tangential spring is Mindlin's no-slip stiffness, proportional
   * to the contact width √(R* δ) like the normal tangent stiffness (the ratio is the
   * `Stiffness ratio`; Mindlin's 2(1−ν)/(2−ν) for equal materials lies in 0.67–1).
   *
   * The dashpot on the tangent stiffness (Tsuji's c ∝ δ^{1/4}) makes the restitution of a
   * binary collision independent of the impact speed; damping_ratio_from_restitution() gives
   * the ζ of a restitution coefficient, from the dimensionless collision.
   */
  struct HertzMindlinDiscLaw
  {
    double effective_modulus = 1e10; // E* [Pa]
    double stiffness_ratio   = 0.9;  // k_t(δ) / k_n(δ)
    double friction          = 0.1;  // μ
    double damping_ratio     = 0.0;  // ζ of the normal dashpot on the tangent stiffness

    /** R* = r_i r_j / (r_i + r_j). */
    static double effective_radius(const double r_i, const double r_j) { return r_i * r_j / (r_i + r_j); }

    /** The elastic normal force (4/3) E* √(δ/R*) δ [N/m]. */
    double elastic_force(const double overlap, const double r_eff) const
    {
      return 4.0 / 3.0 * effective_modulus * std::sqrt(overlap / r_eff) * overlap;
    }

    ContactLaw::Force force(const double overlap, const double v_n, const double v_t, const double m_eff,
                            const double r_i, const double r_j, const double dt, double &xi) const
    {
      const double s     = std::sqrt(overlap / effective_radius(r_i, r_j));
      const double k_tan = 2 * effective_modulus * s;
      const double c     = 2.0 * damping_ratio * std::sqrt(m_eff * k_tan);
      const double f_n   = std::max(0.0, 4.0 / 3.0 * effective_modulus * s * overlap - c * v_n);
      const double k_t   = stiffness_ratio * k_tan;
      xi += v_t * dt;
      double       f_t   = -k_t * xi;
      const double f_max = friction * f_n;
      bool         slide = false;
      if (std::abs(f_t) > f_max)
        {
          f_t   = std::copysign(f_max, f_t);
          xi    = k_t > 0 ? -f_t / k_t : 0.0;
          slide = true;
        }
      return {f_n, f_t, slide};
    }

    /** (∂f_n/∂δ) / E* = 2 √(δ/R*). */
    double relative_stiffness(const double overlap, const double r_i, const double r_j) const
    {
      return 2 * std::sqrt(overlap / effective_radius(r_i, r_j));
    }

    /**
     * Restitution coefficient of a binary collision under this law's dashpot for the ratio ζ:
     * the dimensionless collision x'' = −max(0, x^{3/2} + 2ζ √(3/2) x^{1/4} x'), x(0) = 0,
     * x'(0) = 1 (δ in units of δ₀, t of √(m/(K δ₀^{1/2})), K = (4/3) E* / √R*), integrated by
     * RK4 until the discs part; e = −x' then. It depends on ζ alone.
     */
    static double restitution_from_damping_ratio(double zeta);

    /** The ζ that gives a binary collision the restitution coefficient e (bisection; e = 1: ζ = 0). */
    static double damping_ratio_from_restitution(double e);
  };
} // namespace softpack
