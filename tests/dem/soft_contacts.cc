// Soft contacts of the mixture solver (doc/theory.md, "Soft contacts"):
// 1. a soft body squeezed between two hard discs held by displacement: force–approach against the
//    plane-strain line-contact estimate (Johnson), forces equal and opposite on the two discs;
// 2. a chain disc–soft–soft–disc pressed to an approach of 15 % of a diameter: the soft–soft
//    contact holds (no node of one body inside the other), one network contact per body pair,
//    the same force through the chain.
#include <softpack/dynamics/mixture_solver.h>

#include "../checks.h"

#include <cmath>
#include <cstdio>
#include <map>

using namespace softpack;
using softpack_tests::check;

namespace
{
  const double R = 0.0025, rho = 2500, E = 5e6, nu = 0.495, k_n = 1e10;

  struct Chain
  {
    DiscSystem       discs;
    Domain           domain{-1, 1, -1, 1};
    std::vector<int> soft_index;
  };

  MixtureSolver::Settings settings(const SoftBodies &soft, const NeoHookean &law)
  {
    MixtureSolver::Settings s;
    s.law.normal_stiffness     = k_n;
    s.law.tangential_stiffness = 0.9 * k_n;
    s.law.friction             = 0.1;
    s.law.damping_ratio        = 0.2;
    s.line_stiffness           = k_n / (2 * R);
    s.soft_contact_modulus     = E / (1 - nu * nu);
    s.mass_damping             = 200; // settle the rigid motion quickly too
    s.internal_damping         = 2 * 0.5 * std::sqrt(law.shear_modulus() / rho) / R;
    s.skin                     = 0.1 * 2 * R;
    SoftBodies probe(soft.shape(), law, rho);
    probe.add_body(0, 0, R);
    // Soft limit as in a run: the body's highest mode with the stiffest node penalty.
    double omega2_node = 0;
    const auto &tpl = soft.shape();
    for (std::size_t kb = 0; kb < tpl.boundary_nodes.size(); ++kb)
      omega2_node = std::max(omega2_node, s.line_stiffness * R * tpl.boundary_tributary_length[kb] /
                                            probe.mass[tpl.boundary_nodes[kb]]);
    s.time_step = 0.5 * 2 / std::sqrt(std::pow(probe.max_frequency(R), 2) + omega2_node);
    return s;
  }

  // Moves the two end discs towards each other to the given approach (ramp), then relaxes.
  void load_to(MixtureSolver &solver, DiscSystem &d, const std::size_t last, double &approach, const double target)
  {
    const unsigned int ramp = 2000;
    const double       step = (target - approach) / ramp;
    for (unsigned int k = 0; k < 40000; ++k)
      {
        if (k < ramp)
          {
            d.x[0] += 0.5 * step;
            d.x[last] -= 0.5 * step;
          }
        solver.step();
      }
    approach = target;
  }
} // namespace

int main()
{
  const NeoHookean       law(E, nu);
  const SoftBodyTemplate shape(2, 2);
  const double           e_star = E / (1 - nu * nu);

  // 1. disc – soft – disc.
  {
    Chain c;
    c.discs.resize(3);
    for (std::size_t i = 0; i < 3; ++i)
      c.discs.set_disc(i, R, rho);
    c.discs.x   = {-2 * R, 0, 2 * R};
    c.discs.y   = {0, 0, 0};
    c.discs.soft = {0, 1, 0};
    for (const std::size_t i : {0, 2})
      c.discs.inv_mass[i] = c.discs.inv_inertia[i] = 0; // held
    SoftBodies soft(shape, law, rho);
    soft.add_body(0, 0, R);
    c.soft_index = {-1, 0, -1};
    MixtureSolver solver(c.discs, soft, c.soft_index, c.domain, settings(soft, law));
    solver.initialise();
    double approach = 0, last_f = 0;
    bool   monotonic = true;
    std::printf("approach/D  F/(E* D)   F/F_Johnson\n");
    for (const double target : {0.005, 0.01, 0.02, 0.04})
      {
        load_to(solver, c.discs, 2, approach, target * 2 * R);
        const double f = c.discs.fx[2], f0 = -c.discs.fx[0];
        // Johnson's line contact, rigid cylinder of radius r on each side: the approach of the
        // centres is δ = (2F/(π E*)) (2 ln(4R/b) − 1) with b = √(4 F R* / (π E*)), R* = R r/(R + r)
        // (both contacts together); solved for F by fixed point.
        double fj = e_star * approach;
        for (int it = 0; it < 100; ++it)
          {
            const double b = std::sqrt(4 * fj * (0.5 * R) / (M_PI * e_star));
            fj             = approach * M_PI * e_star / (2 * (2 * std::log(4 * R / b) - 1));
          }
        std::printf("%10.4f  %10.6f  %10.4f\n", approach / (2 * R), f / (e_star * 2 * R), f / fj);
        monotonic = monotonic && f > last_f;
        last_f    = f;
        check("equal and opposite forces on the discs, |F0 - F2|/F", std::abs(f0 - f) / f, 0, 1e-3);
        if (target == 0.01)
          check("F / F_Johnson at approach 1 % of D (within 35 %)", f / fj, 1, 0.35);
      }
    check("force grows with the approach", monotonic, 1, 0);
    check("soft body centred (x_c / D)", c.discs.x[1] / (2 * R), 0, 1e-6);
    // The penalty's own overlap: F/(k_line · contact width) ≈ 1e-4 D at 4 %.
    check("max interpenetration / D / 1e-4 (at most 2)", 1e4 * solver.max_interpenetration() / (2 * R), 1, 1);
  }

  // 2. disc – soft – soft – disc, pressed hard.
  {
    Chain c;
    c.discs.resize(4);
    for (std::size_t i = 0; i < 4; ++i)
      c.discs.set_disc(i, R, rho);
    c.discs.x    = {-3 * R, -R, R, 3 * R};
    c.discs.y    = {0, 0, 0, 0};
    c.discs.soft = {0, 1, 1, 0};
    for (const std::size_t i : {0, 3})
      c.discs.inv_mass[i] = c.discs.inv_inertia[i] = 0;
    SoftBodies soft(shape, law, rho);
    soft.add_body(-R, 0, R);
    soft.add_body(R, 0, R);
    c.soft_index = {-1, 0, 1, -1};
    MixtureSolver solver(c.discs, soft, c.soft_index, c.domain, settings(soft, law));
    solver.initialise();
    double approach = 0;
    load_to(solver, c.discs, 3, approach, 0.05 * 2 * R);
    load_to(solver, c.discs, 3, approach, 0.15 * 2 * R);
    const auto net = solver.network();
    std::map<std::pair<int, int>, int> per_pair;
    for (const auto &k : net.contacts)
      ++per_pair[{k.i, k.j}];
    bool one_each = per_pair.size() == 3;
    for (const auto &[ij, n] : per_pair)
      one_each = one_each && n == 1;
    check("one network contact per body pair (3 pairs)", one_each, 1, 0);
    double fx[3] = {0, 0, 0};
    for (const auto &k : net.contacts)
      if (k.j == k.i + 1)
        fx[k.i] = k.fx;
    std::printf("chain forces F/(E* D): %.4f %.4f %.4f; node contacts %lu\n", fx[0] / (e_star * 2 * R),
                fx[1] / (e_star * 2 * R), fx[2] / (e_star * 2 * R), solver.n_node_contacts());
    check("the same x force through the chain (soft-soft / disc-soft)", fx[1] / fx[0], 1, 2e-3);
    check("max interpenetration / D / 1e-3 at 15 % approach (at most 1)", 1e3 * solver.max_interpenetration() / (2 * R), 0.5, 0.5);
    check("no inverted element (J > 0)", solver.min_jacobian() > 0, 1, 0);
  }
  return softpack_tests::report();
}
