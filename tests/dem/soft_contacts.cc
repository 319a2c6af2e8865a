// Soft contacts of the mixture solver (doc/theory.md, "Soft contacts"):
// 1. a soft body squeezed between two hard discs held by displacement, frictionless: force and
//    shape against the implicit solver's equilibrium of the same discrete scene (QuasiStaticSolver
//    with the same discs and the same boundary–circle contact), the tolerance from the two
//    solutions' remaining imbalances; the tangent's disc part against differences; forces equal
//    and opposite on the two discs; the plane-strain line-contact estimate (Johnson) printed;
// 2. a chain disc–soft–soft–disc pressed to an approach of 15 % of a diameter: the soft–soft
//    contact holds (no node of one body inside the other), one network contact per body pair,
//    the same force through the chain.
#include <softpack/dynamics/mixture_solver.h>
#include <softpack/quasistatic/quasistatic_solver.h>

#include "../checks.h"
#include "../tangent_check.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <random>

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

  MixtureSolver::Settings settings(const SoftBodies &soft, const NeoHookean &law, const double friction)
  {
    MixtureSolver::Settings s;
    s.law.normal_stiffness     = k_n;
    s.law.tangential_stiffness = 0.9 * k_n;
    s.law.friction             = friction;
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
  void load_to(MixtureSolver &solver, DiscSystem &d, const std::size_t last, double &approach, const double target,
               const unsigned int steps = 40000)
  {
    const unsigned int ramp = 2000;
    const double       step = (target - approach) / ramp;
    for (unsigned int k = 0; k < steps; ++k)
      {
        if (k < ramp)
          {
            d.x[0] += 0.5 * step;
            d.x[last] -= 0.5 * step;
          }
        solver.step(0, 0);
      }
    approach = target;
  }
} // namespace

int main()
{
  const NeoHookean       law(E, nu);
  const SoftBodyTemplate shape(2, 2);
  const double           e_star = E / (1 - nu * nu);

  // 1. disc – soft – disc, frictionless: the implicit reference has no friction, so neither has
  // the explicit run here (with μ = 0.1 its forces are 2-5e-4 lower).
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
    const auto s = settings(soft, law, 0.0);
    MixtureSolver solver(c.discs, soft, c.soft_index, c.domain, s);
    solver.initialise();

    // The implicit reference: the same body, the same discs and the same discrete contact (the
    // points of boundary_circle.h, penalty k_line per unit length), each approach load-stepped
    // from the last implicit equilibrium.
    SoftBodies quiet(shape, law, rho);
    quiet.add_body(0, 0, R);
    QuasiStaticSolver implicit(quiet, s.line_stiffness, s.line_stiffness, MixtureSolver::points_per_segment);
    implicit.box = c.domain;
    implicit.set_constrained_dofs(QuasiStaticSolver::symmetry_constraints(quiet, 0));
    implicit.discs = {{c.discs.x[0], 0, R}, {c.discs.x[2], 0, R}};

    double approach = 0, last_f = 0;
    bool   monotonic = true, converged = true;
    std::printf("approach/D  F/(E* D)   F/F_Johnson  Newton  F_e/F_i - 1  max|x_e - x_i|/D  (|r_e| + |r_i|)/F\n");
    for (const double target : {0.005, 0.01, 0.02, 0.04})
      {
        load_to(solver, c.discs, 2, approach, target * 2 * R, 30000);
        const double f = c.discs.fx[2], f0 = -c.discs.fx[0];

        implicit.discs[0].x = c.discs.x[0], implicit.discs[1].x = c.discs.x[2];
        const auto rep = implicit.solve(QuasiStaticSolver::Settings());
        converged      = converged && rep.converged;
        const double f_i = implicit.disc_forces()[1][0];
        double       shape_diff = 0;
        for (std::size_t k = 0; k < soft.n_nodes(); ++k)
          shape_diff = std::max(shape_diff, std::hypot(soft.x[k] - quiet.x[k], soft.y[k] - quiet.y[k]));

        // What is left of the explicit run's dynamics: the static imbalance at its positions,
        // |r_e| (the implicit residual there, all dofs), beside the implicit solve's last |r_i|.
        // Over 48 explicit states relaxed 3000-24000 steps per approach (|r_e|/F from 5e-2 down
        // to 2e-10, falling ~35x per 4000 steps), |F_e/F_i - 1| stayed below 2.0 |r_e|/F and
        // max|x_e - x_i|/D below 2.1 |r_e|/(E* D): the tolerances are 4 (|r_e| + |r_i|), about
        // twice that. At 30000 steps |r_e| is at round-off (it no longer falls with more steps);
        // an implicit contact of 4 or 16 points per segment instead of 8 misses by 1-47 %.
        SoftBodies frozen = quiet;
        frozen.x = soft.x, frozen.y = soft.y;
        QuasiStaticSolver probe(frozen, s.line_stiffness, s.line_stiffness, MixtureSolver::points_per_segment);
        probe.box   = c.domain;
        probe.discs = implicit.discs;
        dealii::Vector<double> r_e;
        std::size_t            body;
        probe.residual(r_e, body);
        const double imbalance = r_e.l2_norm() + rep.residual_norms.back();

        // Johnson's line contact, rigid cylinder of radius r on each side: the approach of the
        // centres is δ = (2F/(π E*)) (2 ln(4R/b) − 1) with b = √(4 F R* / (π E*)), R* = R r/(R + r)
        // (both contacts together); solved for F by fixed point.
        double fj = e_star * approach;
        for (int it = 0; it < 100; ++it)
          {
            const double b = std::sqrt(4 * fj * (0.5 * R) / (M_PI * e_star));
            fj             = approach * M_PI * e_star / (2 * (2 * std::log(4 * R / b) - 1));
          }
        std::printf("%10.4f  %10.6f  %10.4f  %6u  %11.1e  %16.1e  %17.1e\n", approach / (2 * R), f / (e_star * 2 * R),
                    f / fj, rep.iterations, f / f_i - 1, shape_diff / (2 * R), imbalance / f_i);
        monotonic = monotonic && f > last_f;
        last_f    = f;
        check("equal and opposite forces on the discs, |F0 - F2|/F", std::abs(f0 - f) / f, 0, 1e-3);
        check("explicit against implicit: |F_e/F_i - 1|", std::abs(f / f_i - 1), 0, 4 * imbalance / f_i);
        check("explicit against implicit: max |x_e - x_i| / D", shape_diff / (2 * R), 0,
              4 * imbalance / (e_star * 2 * R));
        if (target == 0.01)
          check("F / F_Johnson at approach 1 % of D (within 35 %)", f / fj, 1, 0.35);
      }
    check("implicit reference converged at every approach", converged, 1, 0);
    check("force grows with the approach", monotonic, 1, 0);
    check("soft body centred (x_c / D)", c.discs.x[1] / (2 * R), 0, 1e-6);
    // The penalty's own overlap: F/(k_line · contact width) ≈ 1e-4 D at 4 %.
    check("max interpenetration / D / 1e-4 (at most 2)", 1e4 * solver.max_interpenetration() / (2 * R), 1, 1);

    // The disc part of the tangent against central differences of the residual, at the implicit
    // equilibrium at 4 % (the material part is tested in tests/quasistatic): as there, truncation
    // and round-off are ~1e-10 relative at h = 1e-6 R, tolerance 1e-7.
    {
      implicit.assemble_tangent();
      std::mt19937                           rng(7);
      const double worst = softpack_tests::tangent_difference_error(implicit, quiet, 1e-6 * R, rng);
      check("tangent with discs: |dr/dx v (differences) - K v| / |K v| < 1e-7", worst < 1e-7, 1, 0);
    }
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
    MixtureSolver solver(c.discs, soft, c.soft_index, c.domain, settings(soft, law, 0.1));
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
