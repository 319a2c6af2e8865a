// The contact laws by name (Contact/Contact law) on two discs against closed forms: the
// Hertz–Mindlin law's quasi-static f(δ) = (4/3) E* √(δ/R*) δ and its affine stiffness through
// the DEM solver; the elastic collision's duration and largest overlap, from the dimensionless
// Hertz impact (not from the code); the restitution of its dashpot at two impact speeds; its
// Mindlin tangential spring. Then: "Hookean" from the registry gives the same bits as the DEM
// solver's own law, and an unknown name is refused with the known ones.
#include <softpack/base/input_error.h>
#include <softpack/contact/contact_laws.h>
#include <softpack/contact/disc_pair_loop.h>
#include <softpack/contact/hookean_disc_law.h>
#include <softpack/contact/hertz_mindlin.h>
#include <softpack/dynamics/dem_solver.h>
#include <softpack/dynamics/time_step.h>

#include "../checks.h"

#include <cmath>
#include <cstdio>
#include <random>

using namespace softpack;
using softpack_tests::check;

namespace
{
  // The example of doc/extending-contact-laws.md.
  struct FrictionlessSpring
  {
    double            k_n;
    ContactLaw::Force force(double overlap, double, double, double, double, double, double, double &xi) const
    {
      xi = 0;
      return {k_n * overlap, 0.0, false};
    }
    double relative_stiffness(double, double, double) const { return 1.0; }
  };

  constexpr double r1 = 0.0025, r2 = 0.002, rho = 2500, E_star = 1e10;

  ContactParameters hertz(const double e, const double mu)
  {
    ContactParameters p;
    p.law                  = "Hertz-Mindlin";
    p.normal_modulus       = E_star;
    p.stiffness_ratio      = 0.9;
    p.friction_coefficient = mu;
    p.restitution          = e;
    return p;
  }

  // Two discs of radii r1, r2 at distance r1 + r2 − overlap along x, at rest.
  DiscSystem pair(const double overlap)
  {
    DiscSystem d;
    d.resize(2);
    d.set_disc(0, r1, rho);
    d.set_disc(1, r2, rho);
    d.x = {0, r1 + r2 - overlap};
    d.y = {0, 0};
    return d;
  }

  struct Collision
  {
    double contact_time, max_overlap, rebound, step;
  };

  // Head on, each disc at v toward the other; rebound = separation speed / approach speed.
  Collision head_on(const ContactParameters &p, const double v, const double safety)
  {
    DiscSystem d = pair(-1e-7);
    d.vx         = {v, -v};
    Domain       box{-1, 1, -1, 1};
    const auto   walls = hookean_contact_law(p);
    const auto   ts    = estimate_time_step(d.mass[1], E_star, 0.9 * E_star, walls.damping_ratio, safety);
    DemSolver    s(d, box, walls, 0.0, ts.step, 0.1 * r2);
    s.set_disc_contact_law(contact_laws().create(p.law, p));
    s.initialise();
    double t = 0, t_in = -1, t_out = -1, max_overlap = 0;
    for (long k = 0; k < 10000000 && t_out < 0; ++k)
      {
        s.step(0, 0);
        t += ts.step;
        const double overlap = r1 + r2 - (d.x[1] - d.x[0]);
        if (overlap > 0 && t_in < 0)
          t_in = t - ts.step * overlap / (overlap + (2 * v) * ts.step);
        if (overlap > 0)
          max_overlap = std::max(max_overlap, overlap);
        if (overlap <= 0 && t_in >= 0)
          t_out = t;
      }
    return {t_out - t_in, max_overlap, (d.vx[1] - d.vx[0]) / (2 * v), ts.step};
  }
} // namespace

int main()
{
  std::printf("# Registered contact laws: %s\n", contact_laws().list().c_str());
  const double R_star = r1 * r2 / (r1 + r2);

  std::printf("# Quasi-static push through the DEM solver: f(delta) against (4/3) E* sqrt(delta/R*) delta\n");
  {
    double f_prev = 0, d_prev = 0;
    for (const double rel : {1e-4, 1e-3, 1e-2})
      {
        const double delta = rel * R_star;
        DiscSystem   d     = pair(delta);
        Domain       box{-1, 1, -1, 1};
        const auto   p = hertz(1.0, 0.5);
        DemSolver    s(d, box, hookean_contact_law(p), 0.0, 1e-9, 0.1 * r2);
        s.set_disc_contact_law(contact_laws().create(p.law, p));
        s.initialise();
        // At the overlap the solver sees, r1 + r2 − (x1 − x0): δ/R* = 1e-4 loses 11 digits to the
        // difference of the positions.
        const double seen     = r1 + r2 - (d.x[1] - d.x[0]);
        const double f_closed = 4.0 / 3.0 * E_star * std::sqrt(seen / R_star) * seen;
        char         what[96];
        std::snprintf(what, sizeof what, "delta/R* = %.0e: f_n / closed form", rel);
        check(what, d.fx[1] / f_closed, 1, 1e-12);
        check("  equal and opposite on the first disc", d.fx[0] / -d.fx[1], 1, 1e-15);
        // Affine stiffness dσ_xx/dε_x = k(δ) d²/A with k = ∂f/∂δ = 2 E* √(δ/R*), A the box.
        const double dist = d.x[1] - d.x[0];
        check("  affine stiffness / (2 E* sqrt(delta/R*) d^2 / A)",
              s.affine_stiffness_xx() / (2 * E_star * std::sqrt(seen / R_star) * dist * dist / 4), 1, 1e-12);
        if (f_prev > 0)
          check("  log-log slope from the previous overlap", std::log(d.fx[1] / f_prev) / std::log(delta / d_prev), 1.5,
                1e-9);
        f_prev = d.fx[1], d_prev = delta;
      }
  }

  // m* δ'' = −K δ^{3/2}, K = (4/3) E*/√R*, approach speed u: δ_max = (5 m* u²/(4K))^{2/5} and the
  // contact lasts 2 (δ_max/u) ∫₀¹ dx/√(1 − x^{5/2}) = 2 (δ_max/u) Γ(2/5) √π / (5/2 Γ(9/10)).
  const double m1 = rho * M_PI * r1 * r1, m2 = rho * M_PI * r2 * r2, m_eff = m1 * m2 / (m1 + m2);
  const double K        = 4.0 / 3.0 * E_star / std::sqrt(R_star);
  const double integral = std::tgamma(0.4) * std::sqrt(M_PI) / (2.5 * std::tgamma(0.9));
  std::printf("# Elastic head-on collision (e = 1), safety 0.02, against the Hertz impact (integral %.6f)\n",
              integral);
  for (const double v : {0.1, 1.0})
    {
      const double u     = 2 * v;
      const double d_max = std::pow(5 * m_eff * u * u / (4 * K), 0.4);
      const double t_c   = 2 * d_max / u * integral;
      const auto   c     = head_on(hertz(1.0, 0.1), v, 0.02);
      std::printf("v = %.1f m/s: %.0f steps in contact, 1000 delta_max/R* = %.6f\n", v, c.contact_time / c.step,
                  1e3 * d_max / R_star);
      check("  contact time / closed form", c.contact_time / t_c, 1, 2 * c.step / t_c);
      check("  max overlap / closed form", c.max_overlap / d_max, 1, 1e-4);
      check("  restitution", c.rebound, 1, 1e-4);
    }

  std::printf("# Damped (e = 0.5): the dashpot on the tangent stiffness gives e at any impact speed\n");
  for (const double e : {0.2, 0.5, 0.9})
    check("e(zeta(e)) / e", HertzMindlinDiscLaw::restitution_from_damping_ratio(
                              HertzMindlinDiscLaw::damping_ratio_from_restitution(e)) /
                              e,
          1, 1e-9);
  for (const double v : {0.1, 1.0})
    {
      const auto c = head_on(hertz(0.5, 0.1), v, 0.02);
      check(v < 0.5 ? "restitution at v = 0.1 m/s" : "restitution at v = 1 m/s", c.rebound, 0.5, 2e-3);
    }
  std::printf("  zeta(e = 0.5) = %.6f (the Hookean law's: %.6f)\n", HertzMindlinDiscLaw::damping_ratio_from_restitution(0.5),
              ContactLaw::damping_ratio_from_restitution(0.5));

  std::printf("# Mindlin's tangential spring: slope (k_t/k_n) 2 E* sqrt(delta/R*), capped at mu f_n\n");
  {
    HertzMindlinDiscLaw l;
    l.effective_modulus = E_star, l.stiffness_ratio = 0.9, l.friction = 0.5;
    const double delta = 1e-3 * R_star, k_t = 0.9 * 2 * E_star * std::sqrt(1e-3), dt = 1e-7, vt = 1e-4;
    const double f_n   = l.elastic_force(delta, R_star);
    double       xi    = 0;
    ContactLaw::Force f{};
    for (int s = 0; s < 100; ++s)
      f = l.force(delta, 0, vt, m_eff, r1, r2, dt, xi);
    check("stick: -f_t / (k_t xi)", -f.tangential / (k_t * xi), 1, 1e-12);
    check("stick: below mu f_n", std::abs(f.tangential) < 0.5 * f_n, 1, 0);
    for (int s = 0; s < 100000; ++s)
      f = l.force(delta, 0, vt, m_eff, r1, r2, dt, xi);
    check("slide: -f_t / (mu f_n)", -f.tangential / (0.5 * f_n), 1, 1e-12);
    check("slide: sliding flag", f.sliding, 1, 0);
  }

  std::printf("# \"Hookean\" from the registry: the same bits as the DEM solver's own law (60 discs, 20000 steps)\n");
  {
    auto run = [](const bool registry) {
      DiscSystem d;
      d.resize(60);
      std::mt19937_64                        rng(3);
      std::uniform_real_distribution<double> u(-1, 1);
      const double                           side = 0.05;
      Domain                                 box{0, side, 0, side};
      for (int i = 0; i < 60; ++i)
        {
          d.set_disc(i, r1 * (1 + 0.3 * u(rng)), rho);
          d.x[i] = side * (i % 8 + 0.5) / 8, d.y[i] = side * (i / 8 + 0.5) / 8;
          d.vx[i] = 0.5 * u(rng), d.vy[i] = 0.5 * u(rng);
        }
      ContactParameters p;
      p.friction_coefficient = 0.3;
      const auto law         = hookean_contact_law(p);
      const auto ts          = estimate_time_step(rho * M_PI * std::pow(0.7 * r1, 2), law.normal_stiffness,
                                         law.tangential_stiffness, law.damping_ratio, 0.3);
      DemSolver  s(d, box, law, 0.5, ts.step, 0.1 * r1);
      if (registry)
        s.set_disc_contact_law(contact_laws().create("Hookean", p));
      s.initialise();
      for (int k = 0; k < 20000; ++k)
        s.step(k < 10000 ? 75.0 : 0.0, k < 10000 ? 75.0 : 0.0);
      std::printf("  %s: %zu contacts at the end, box side / initial %.6f, law '%s'\n", registry ? "registry" : "default ",
                  s.network().contacts.size(), (box.x_max - box.x_min) / side, s.disc_contact_law().name().c_str());
      return d;
    };
    const DiscSystem a = run(false), b = run(true);
    check("positions, velocities, spins identical", a.x == b.x && a.y == b.y && a.vx == b.vx && a.omega == b.omega, 1, 0);
  }

  std::printf("# A law of one's own, registered by name (doc/extending-contact-laws.md's example)\n");
  {
    contact_laws().add("frictionless spring", [](const ContactParameters &p) {
      return std::make_unique<DiscContactLawOf<FrictionlessSpring>>("frictionless spring",
                                                                    FrictionlessSpring{p.normal_modulus});
    });
    ContactParameters p;
    p.normal_modulus = 3e9;
    DiscSystem d     = pair(1e-6);
    d.vy             = {0, 0.1}; // sliding: no tangential force
    Domain    box{-1, 1, -1, 1};
    DemSolver s(d, box, hookean_contact_law(p), 0.0, 1e-9, 0.1 * r2);
    s.set_disc_contact_law(contact_laws().create("frictionless spring", p));
    s.initialise();
    check("f_n / (k_n delta)", d.fx[1] / (3e9 * (r1 + r2 - d.x[1])), 1, 1e-12);
    check("no tangential force", std::abs(d.fy[1]), 0, 0);
    std::printf("  registered now: %s\n", contact_laws().list().c_str());
  }

  std::printf("# An unknown name\n");
  try
    {
      contact_laws().create("Hertz", ContactParameters());
      std::printf("no error: FAILED\n");
      ++softpack_tests::n_failed;
    }
  catch (const InputError &e)
    {
      std::printf("InputError: %s\n", e.what());
    }
  return softpack_tests::report();
}
