// Two-disc mechanics against closed-form results, the contact law's stick-slip, and energy
// conservation of undamped velocity Verlet. One executable for all (each .cc costs ~15 s to build).
#include <softpack/analysis/packing_metrics.h>
#include <softpack/contact/contact_law.h>
#include <softpack/dynamics/dem_solver.h>
#include <softpack/dynamics/time_step.h>

#include "../checks.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

using namespace softpack;
using softpack_tests::check;

namespace
{

  ContactLaw law(const double e, const double mu)
  {
    ContactLaw l;
    l.normal_stiffness     = 1e10;
    l.tangential_stiffness = 0.9e10;
    l.friction             = mu;
    l.damping_ratio        = ContactLaw::damping_ratio_from_restitution(e);
    return l;
  }

  // Two equal discs approaching head on at ±v; returns contact time, largest overlap, rebound speed.
  struct Collision
  {
    double contact_time, max_overlap, rebound_speed, step;
  };

  Collision head_on(const double e, const double safety)
  {
    DiscSystem d;
    d.resize(2);
    const double r = 0.0025, rho = 2500, v = 0.1;
    d.set_disc(0, r, rho);
    d.set_disc(1, r, rho);
    d.x  = {-r - 1e-6, r + 1e-6};
    d.y  = {0, 0};
    d.vx = {v, -v};
    Domain     box{-1, 1, -1, 1};
    const auto l  = law(e, 0.1);
    const auto ts = estimate_time_step(d.mass[0], l.normal_stiffness, l.tangential_stiffness, l.damping_ratio, safety);
    DemSolver  s(d, box, l, 0.0, ts.step, 0.1 * r);
    s.initialise();
    double t = 0, t_in = -1, t_out = -1, max_overlap = 0;
    for (int k = 0; k < 1000000 && t_out < 0; ++k)
      {
        s.step(0, 0);
        t += ts.step;
        const double overlap = 2 * r - (d.x[1] - d.x[0]);
        if (overlap > 0 && t_in < 0)
          t_in = t - ts.step * overlap / (overlap + (2 * v) * ts.step); // interpolated onset
        if (overlap > 0)
          max_overlap = std::max(max_overlap, overlap);
        if (overlap <= 0 && t_in >= 0)
          t_out = t;
      }
    return {t_out - t_in, max_overlap, d.vx[1], ts.step};
  }
} // namespace

int main()
{
  const double r = 0.0025, m = 2500 * M_PI * r * r, m_eff = m / 2, k = 1e10, v = 0.1;

  std::printf("# Head-on collision of two equal discs, elastic (e = 1), small step (safety 0.02)\n");
  {
    // Hookean contact: half a period of ω = √(k/m_eff); largest overlap v_rel/ω; no loss.
    const double omega = std::sqrt(k / m_eff);
    const auto   c     = head_on(1.0, 0.02);
    // Velocity Verlet's phase error is O((ω Δt)²) and the contact ends within one step:
    // the bound on the time is one step, ω Δt ≈ 0.04 here.
    check("contact time / (pi/omega)", c.contact_time / (M_PI / omega), 1.0, c.step * omega / M_PI);
    check("max overlap / (2v/omega)", c.max_overlap / (2 * v / omega), 1.0, 2e-3);
    check("rebound speed / v (restitution)", c.rebound_speed / v, 1.0, 1e-3);
  }
  std::printf("# The same with e = 0.5: the dashpot ζ(e) gives that restitution\n");
  {
    const auto c = head_on(0.5, 0.02);
    // ζ(e) inverts the exact no-adhesion result; what is left is the O((ω Δt)²) error of the
    // integrator, below 1e-5 in the elastic case above, and the velocity-dependent force
    // evaluated at the half step, O(ζ ω Δt) ≈ 5e-3 at ω Δt ≈ 0.025.
    check("rebound speed / v (restitution)", c.rebound_speed / v, 0.5, 5e-3);
  }
  std::printf("# At the default safety factor 0.3 the collision is still resolved\n");
  {
    const double omega = std::sqrt(k / m_eff);
    const auto   c     = head_on(1.0, 0.3);
    check("contact time / (pi/omega)", c.contact_time / (M_PI / omega), 1.0, c.step * omega / M_PI);
    check("rebound speed / v", c.rebound_speed / v, 1.0, 0.02);
  }

  std::printf("# Restitution of the no-adhesion dashpot inverts exactly\n");
  for (const double e : {0.2, 0.5, 0.9})
    check("e(zeta(e)) / e", ContactLaw::restitution_from_damping_ratio(ContactLaw::damping_ratio_from_restitution(e)) / e, 1.0, 1e-12);

  std::printf("# Tangential spring: sticks with slope k_t below mu f_n, slides at mu f_n, unloads elastically\n");
  {
    const auto   l  = law(1.0, 0.5);
    const double overlap = 1e-6, f_n = k * overlap, dt = 1e-7, vt = 1e-3; // ξ grows 1e-10 per step
    double       xi = 0;
    ContactLaw::Force f{};
    for (int s = 0; s < 200; ++s) // ξ = 2e-8: k_t ξ = 180 < μ f_n = 5000
      f = l.force(overlap, 0, vt, m_eff, dt, xi);
    check("stick: -f_t / (k_t xi)", -f.tangential / (l.tangential_stiffness * xi), 1.0, 1e-12);
    check("stick: sliding flag", f.sliding, 0, 0);
    for (int s = 0; s < 20000; ++s) // ξ would be 2e-6: k_t ξ = 18000 > μ f_n
      f = l.force(overlap, 0, vt, m_eff, dt, xi);
    check("slide: -f_t / (mu f_n)", -f.tangential / (l.friction * f_n), 1.0, 1e-12);
    check("slide: sliding flag", f.sliding, 1, 0);
    check("slide: spring held at mu f_n / k_t (x 1e6)", 1e6 * xi, 1e6 * l.friction * f_n / l.tangential_stiffness, 1e-9);
    const double f_before = f.tangential;
    f = l.force(overlap, 0, -vt, m_eff, dt, xi); // reverse: unloads along k_t at once
    check("reverse: change of f_t / (k_t vt dt)", (f.tangential - f_before) / (l.tangential_stiffness * vt * dt), 1.0, 1e-9);
    check("reverse: sliding flag", f.sliding, 0, 0);
  }

  std::printf("# Energy of 60 undamped frictionless discs in a box over 200000 steps\n");
  {
    DiscSystem d;
    d.resize(60);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    const double side = 0.06;
    Domain box{0, side, 0, side};
    for (int i = 0; i < 60; ++i)
      {
        d.set_disc(i, r * (1 + 0.3 * u(rng)), 2500);
        d.x[i]  = side * (i % 8 + 0.5) / 8;
        d.y[i]  = side * (i / 8 + 0.5) / 8;
        d.vx[i] = 0.5 * u(rng);
        d.vy[i] = 0.5 * u(rng);
      }
    const auto l  = law(1.0, 0.0);
    const auto ts = estimate_time_step(2500 * M_PI * std::pow(0.7 * r, 2), l.normal_stiffness,
                                       l.tangential_stiffness, 0, 0.3);
    DemSolver s(d, box, l, 0.0, ts.step, 0.1 * r);
    s.initialise();
    auto energy = [&]() {
      double e = 0;
      for (const double ke : s.kinetic_energies())
        e += ke;
      for (const auto &c : s.network().contacts)
        e += 0.5 * k * c.overlap * c.overlap;
      return e;
    };
    const double e0 = energy();
    double       worst = 0;
    for (int step = 1; step <= 200000; ++step)
      {
        s.step(0, 0);
        if (step % 1000 == 0)
          worst = std::max(worst, std::abs(energy() / e0 - 1));
      }
    std::printf("collisions happened: %s\n", s.neighbours().n_builds() > 10 ? "yes" : "no");
    // Verlet conserves a shadow energy; the true energy oscillates by at most (ω Δt)²/8 of the
    // energy held in a contact, ω = √(2 k_n/m) for the smallest pair: that is the bound, and
    // there is no drift.
    const double omega_dt = std::sqrt(2 * k / (2500 * M_PI * std::pow(0.7 * r, 2))) * ts.step;
    const double bound    = omega_dt * omega_dt / 8;
    check("largest |E/E0 - 1| / ((omega dt)^2/8)", worst / bound, 0.0, 1.0);
    check("final |E/E0 - 1| / ((omega dt)^2/8)", std::abs(energy() / e0 - 1) / bound, 0.0, 1.0);
  }

  std::printf("# Rattlers are removed repeatedly (a chain hanging off a wall is all rattlers)\n");
  {
    ContactNetwork net;
    net.domain = Domain{0, 1, 0, 1};
    for (int i = 0; i < 4; ++i)
      net.bodies.push_back({0.1 + 0.1 * i, 0.5, 0.01, 0.05, false});
    // wall - 0 - 1 - 2 - 3: body 3 has one contact, then 2 has one, ...
    net.contacts.push_back({0, wall_left, 0.05, 0.5, -1, 0, 1, 1e-6});
    for (int i = 0; i < 3; ++i)
      net.contacts.push_back({i, i + 1, 0.15 + 0.1 * i, 0.5, 1, 0, 1, 1e-6});
    const auto m = compute_packing_metrics(net);
    check("rattlers of a dangling chain", m.n_rattlers, 4, 0);
    // Close it: body 3 also touches the right wall: the chain carries force, no rattlers.
    net.contacts.push_back({3, wall_right, 0.45, 0.5, 1, 0, 1, 1e-6});
    const auto m2 = compute_packing_metrics(net);
    check("rattlers of a chain between two walls", m2.n_rattlers, 0, 0);
    check("z of that chain (walls count)", m2.z, 2.0, 1e-12);
  }

  return softpack_tests::report();
}
