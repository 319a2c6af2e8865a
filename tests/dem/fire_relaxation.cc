// FIRE (dynamics/fire_relaxation.h) on a small overlapping packing between fixed walls: the
// power and mass-metric norms the solver reports are the sums they claim to be, a stop zeroes
// every velocity, and FIRE brings the packing to force balance in fewer steps than the damped
// dynamics alone (470 against 4110 steps when written; the reason to relax with it once σ₀ is
// held, Compression/Relaxation = FIRE).
#include <softpack/base/parameters.h>
#include <softpack/contact/contact_law.h>
#include <softpack/dynamics/dem_solver.h>
#include <softpack/dynamics/disc_integration.h>
#include <softpack/dynamics/fire_relaxation.h>
#include <softpack/dynamics/time_step.h>
#include <softpack/scene/packing_generator.h>

#include "../checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace softpack;
using softpack_tests::check;

namespace
{
  ContactLaw law()
  {
    ContactLaw l;
    l.normal_stiffness     = 1e10;
    l.tangential_stiffness = 0.9e10;
    l.friction             = 0.1;
    l.damping_ratio        = ContactLaw::damping_ratio_from_restitution(0.5);
    return l;
  }

  // 100 discs from a gas at φ = 0.6 squeezed affinely to φ = 0.86: many overlaps of ~1 % of D̄.
  void squeezed_packing(DiscSystem &d, Domain &box)
  {
    ParticleParameters p;
    p.n_particles      = 100;
    p.initial_fraction = 0.6;
    generate_random_gas(p, d, box);
    AffineStep::scaling(box, std::sqrt(0.6 / 0.86)).apply(d.x, d.y);
    AffineStep::scaling(box, std::sqrt(0.6 / 0.86)).apply(box);
  }

  // Largest net force on a disc over the mean net contact force magnitude scale k_n · 1e-3 D̄.
  double residual(const DiscSystem &d)
  {
    double f = 0;
    for (std::size_t i = 0; i < d.size(); ++i)
      f = std::max(f, std::hypot(d.fx[i], d.fy[i]));
    return f / (1e10 * 1e-3 * 0.005);
  }

  // Steps until the largest net force is below 1e-4 of the scale (or the cap).
  unsigned long steps_to_balance(const bool fire_on)
  {
    DiscSystem d;
    Domain     box;
    squeezed_packing(d, box);
    const auto l  = law();
    const auto ts = estimate_time_step(d.mass[0], l.normal_stiffness, l.tangential_stiffness, l.damping_ratio, 0.3);
    DemSolver  s(d, box, l, 0.0, ts.step, 0.1 * 0.005);
    s.initialise();
    FireRelaxation fire;
    for (unsigned long n = 1; n <= 400000; ++n)
      {
        s.step(0, 0);
        if (fire_on)
          fire.steer(s);
        if (n % 10 == 0 && residual(d) < 1e-4)
          return n;
      }
    return 400000;
  }
} // namespace

int main()
{
  {
    DiscSystem d;
    Domain     box;
    squeezed_packing(d, box);
    const auto l = law();
    DemSolver  s(d, box, l, 0.0, 1e-7, 0.1 * 0.005);
    s.initialise();
    for (int k = 0; k < 50; ++k)
      s.step(0, 0);
    double p = 0, v2 = 0, a2 = 0;
    for (std::size_t i = 0; i < d.size(); ++i)
      {
        p += d.fx[i] * d.vx[i] + d.fy[i] * d.vy[i] + d.torque[i] * d.omega[i];
        v2 += d.mass[i] * (d.vx[i] * d.vx[i] + d.vy[i] * d.vy[i]) + d.omega[i] * d.omega[i] / d.inv_inertia[i];
        a2 += (d.fx[i] * d.fx[i] + d.fy[i] * d.fy[i]) / d.mass[i] + d.torque[i] * d.torque[i] * d.inv_inertia[i];
      }
    const VelocityPower q = s.velocity_power();
    check("power F.v + T w, relative to the direct sum", q.power / p, 1, 1e-12);
    check("|v|^2 in the mass metric, relative", q.velocity2 / v2, 1, 1e-12);
    check("|a|^2 in the mass metric, relative", q.acceleration2 / a2, 1, 1e-12);
    // v ← ½ v + c F/m, checked on one disc.
    const double vx = d.vx[7], fx = d.fx[7];
    s.steer_velocities(0.5, 2e-9);
    check("steered vx of disc 7 against 0.5 vx + c fx/m, relative", d.vx[7] / (0.5 * vx + 2e-9 * fx / d.mass[7]), 1, 1e-14);
    s.steer_velocities(0, 0);
    double largest = 0;
    for (std::size_t i = 0; i < d.size(); ++i)
      largest = std::max({largest, std::abs(d.vx[i]), std::abs(d.vy[i]), std::abs(d.omega[i])});
    check("largest velocity after a stop", largest, 0, 0);
  }
  const unsigned long fire = steps_to_balance(true), damped = steps_to_balance(false);
  std::printf("# steps to a net force below 1e-4 k_n 1e-3 D: FIRE %s, damped dynamics %s\n",
              fire < 400000 ? "reached" : "NOT REACHED", damped < 400000 ? "reached" : "not reached in 400000");
  check("FIRE in under a third of the damped dynamics' steps", fire < damped / 3 ? 1 : 0, 1, 0);
  return softpack_tests::report();
}
