// The implicit quasi-static solver on one grain in four walls (89 nodes, Q2): its tangent
// against central differences of its residual, Newton's quadratic convergence on a small load
// step, and the implicit single-grain curve against the explicit one up to P/E = 0.3.
#include <softpack/app/commands.h>
#include <softpack/quasistatic/quasistatic_solver.h>

#include "../checks.h"
#include "../tangent_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using namespace softpack;
using softpack_tests::check;

namespace
{
  std::vector<std::array<double, 3>> read_curve(const std::string &file)
  {
    std::ifstream                      in(file);
    std::string                        header;
    std::getline(in, header);
    std::vector<std::array<double, 3>> rows;
    double                             p, f, a;
    char                               c;
    while (in >> p >> c >> f >> c >> a)
      rows.push_back({p, f, a});
    return rows;
  }

  double interpolate(const std::vector<std::array<double, 3>> &rows, const double p, const int column)
  {
    for (std::size_t k = 1; k < rows.size(); ++k)
      if (p <= rows[k][0])
        return rows[k - 1][column] +
               (rows[k][column] - rows[k - 1][column]) * (p - rows[k - 1][0]) / (rows[k][0] - rows[k - 1][0]);
    return rows.back()[column];
  }

  void write_prm(const std::string &name, const std::string &solver, const unsigned int refinements = 1,
                 const unsigned int boundary_refinements = 0, const unsigned int load_steps = 10)
  {
    std::ofstream(name + ".prm") << "include " << SOURCE_DIR << "/../../prm/single_grain.prm\n"
                                 << "set Output directory = " << name << "\n"
                                 << "subsection Soft bodies\n set Refinements = " << refinements
                                 << "\n set Boundary refinements = " << boundary_refinements
                                 << "\n set Solver = " << solver << "\nend\n"
                                 << "subsection Single grain\n set Final pressure over E = 0.3\n"
                                 << " set Number of load steps = " << load_steps << "\nend\n"
                                 << "subsection Output\n set Testing = true\nend\n";
  }

  /**
   * The tangent against central differences of the residual at the current state plus a random
   * displacement of 1e-3 R (seed @p seed): max over 4 directions of the relative difference.
   */
  double tangent_error_off_equilibrium(QuasiStaticSolver &solver, SoftBodies &bodies, const double R,
                                       const unsigned int seed)
  {
    std::mt19937                           rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t i = 0; i < bodies.n_nodes(); ++i)
      bodies.x[i] += 1e-3 * R * u(rng), bodies.y[i] += 1e-3 * R * u(rng);
    solver.assemble_tangent();
    return softpack_tests::tangent_difference_error(solver, bodies, 1e-6 * R, rng);
  }

  /** max |φ − φ_fine| over the run's load steps in [p_min, p_max], φ_fine interpolated. */
  double curve_error(const std::vector<std::array<double, 3>> &run, const std::vector<std::array<double, 3>> &fine,
                     const double p_min, const double p_max)
  {
    double worst = 0;
    for (const auto &row : run)
      if (row[0] >= p_min && row[0] <= p_max && row[0] <= fine.back()[0])
        worst = std::max(worst, std::abs(row[1] - interpolate(fine, row[0], 1)));
    return worst;
  }
} // namespace

int main()
{
  const double           E = 5e6, R = 0.0025, k_wall = 1e10 / (2 * R);
  const NeoHookean       law(E, 0.495);
  const SoftBodyTemplate shape(1, 2);
  SoftBodies             grain(shape, law, 2500);
  grain.add_body(0, 0, R);
  QuasiStaticSolver solver(grain, k_wall);
  solver.set_constrained_dofs(QuasiStaticSolver::symmetry_constraints(grain, 0));
  std::printf("template: %zu nodes, %zu dofs, 3 constrained (centre x, y; +x axis node y)\n", shape.n_nodes(),
              2 * shape.n_nodes());

  // A compressed equilibrium: 4 % strain in two load steps from the undeformed disc.
  QuasiStaticSolver::Settings settings;
  for (const double s : {0.98, 0.98})
    {
      for (std::size_t i = 0; i < grain.n_nodes(); ++i)
        grain.x[i] *= s, grain.y[i] *= s;
      const double half = (solver.box.x_max == 1 ? R : solver.box.x_max) * s;
      solver.box        = Domain{-half, half, -half, half};
      const auto rep    = solver.solve(settings);
      std::printf("load step to half width %.4f R: %s in %u Newton iterations\n", half / R,
                  rep.converged ? "converged" : rep.failure.c_str(), rep.iterations);
    }
  dealii::Vector<double> r;
  std::size_t            body;
  solver.residual(r, body);
  const auto  &wf          = solver.wall_forces();
  const double force_scale = wf[0] + wf[1] + wf[2] + wf[3];
  std::printf("P/E at 4 %% strain (mean wall force / L / E): %.4f\n", 0.25 * force_scale / solver.box.width() / E);
  std::vector<double> x_eq, y_eq;

  // 1. Tangent against central differences of the residual, at a state off equilibrium (the
  // equilibrium plus a random displacement of 1e-3 R, walls active). With h the step and ℓ the
  // smallest node distance, the truncation error is ~(h/ℓ)² and the round-off ~ε |r|/(h |K v|);
  // at h = 1e-6 R, ℓ ≈ 0.1 R both are ~1e-10 relative: tolerance 1e-7 (unless a face point sits
  // within h of a wall, where the penalty's kink would show as O(1)).
  {
    x_eq = grain.x, y_eq = grain.y;
    const double worst = tangent_error_off_equilibrium(solver, grain, R, 7);
    std::printf("tangent: max |dr/dx v (central differences) - K v| / |K v| over 4 directions: %s 1e-7\n",
                worst < 1e-7 ? "below" : "ABOVE");
    softpack_tests::n_failed += !(worst < 1e-7);
  }

  // 2. Quadratic convergence: back to equilibrium, then a load step of 0.2 % strain solved to
  // 1e-12 of the force scale. Order p from successive residuals, log(r_k+1)/log(r_k) in units
  // of the force scale, on the iterations above round-off (1e-11).
  {
    grain.x = x_eq, grain.y = y_eq;
    const double s = 0.998;
    for (std::size_t i = 0; i < grain.n_nodes(); ++i)
      grain.x[i] *= s, grain.y[i] *= s;
    const double half = solver.box.x_max * s;
    solver.box        = Domain{-half, half, -half, half};
    settings.tolerance = 1e-12;
    const auto rep     = solver.solve(settings);
    std::printf("small load step: residual / force scale per Newton iteration:");
    const auto &n = rep.residual_norms;
    for (const double x : n)
      std::printf(" %.0e", x / force_scale);

    std::printf("\n");
    double worst_order = 10;
    int    n_orders    = 0;
    for (std::size_t k = 0; k + 1 < n.size(); ++k)
      if (n[k + 1] / force_scale > 1e-11 && n[k] / force_scale < 1e-1)
        {
          const double order = std::log(n[k + 1] / force_scale) / std::log(n[k] / force_scale);
          std::printf("  order log(r%zu)/log(r%zu) = %.1f\n", k + 1, k, order);
          worst_order = std::min(worst_order, order);
          ++n_orders;
        }
    std::printf("Newton: %s, %d order estimate(s), the smallest %s 1.8\n", n_orders > 0 ? "measured" : "NOT measured",
                n_orders, worst_order >= 1.8 ? "above" : "BELOW");
    softpack_tests::n_failed += !(n_orders > 0 && worst_order >= 1.8);
  }

  // 3. The single-grain curve, explicit against implicit, 89 nodes up to P/E = 0.3. The explicit
  // run stops at rest with P steady to 1e-3 of P, so its φ may differ from the exact
  // equilibrium by about (dφ/dP) 1e-3 P: the tolerance is twice that, dφ/dP the implicit secant.
  {
    write_prm("explicit", "explicit");
    write_prm("implicit", "implicit");
    softpack::run_command("explicit.prm");
    softpack::run_command("implicit.prm");
    const auto   ex = read_curve("explicit/single_grain.csv"), im = read_curve("implicit/single_grain.csv");
    const double p_end = std::min({0.3, ex.back()[0], im.back()[0]});
    double       worst_ratio = 0, worst_phi = 0, worst_area = 0;
    for (std::size_t k = 1; k < ex.size() && ex[k][0] <= p_end; ++k)
      {
        const double p = ex[k][0], dp = 1e-3 * p;
        const double slope = (interpolate(im, p + dp, 1) - interpolate(im, p - dp, 1)) / (2 * dp);
        const double diff  = std::abs(ex[k][1] - interpolate(im, p, 1));
        worst_ratio = std::max(worst_ratio, diff / (2 * slope * 1e-3 * p));
        worst_phi   = std::max(worst_phi, diff);
        worst_area  = std::max(worst_area, std::abs(ex[k][2] - interpolate(im, p, 2)));
      }
    std::printf("explicit vs implicit up to P/E = %.2f: max |dphi| %.1e, max |d(A/A0)| %.1e\n", p_end, worst_phi,
                worst_area);
    // (Until 2026-12-15 this was check(min(ratio, 1), 0.5 ± 0.5), which a ratio ≥ 1 passed too.)
    softpack_tests::check_below("max |phi_explicit - phi_implicit| / (2 dphi/dP 1e-3 P)", worst_ratio, 1);
  }

  // 4. Boundary-refined bodies (hanging nodes): the packing default, Q2 with no global and 2
  // boundary refinements (89 free nodes, 32 on the boundary).
  {
    // (a) The condensed tangent Cᵀ K C against central differences, as in 1 (same tolerance).
    const SoftBodyTemplate graded(0, 2, 2);
    SoftBodies             body(graded, law, 2500);
    body.add_body(0, 0, R);
    QuasiStaticSolver graded_solver(body, k_wall);
    graded_solver.set_constrained_dofs(QuasiStaticSolver::symmetry_constraints(body, 0));
    for (const double s : {0.98, 0.98})
      {
        for (std::size_t i = 0; i < body.n_nodes(); ++i)
          body.x[i] *= s, body.y[i] *= s;
        const double half = (graded_solver.box.x_max == 1 ? R : graded_solver.box.x_max) * s;
        graded_solver.box = Domain{-half, half, -half, half};
        graded_solver.solve(QuasiStaticSolver::Settings{});
      }
    const double worst = tangent_error_off_equilibrium(graded_solver, body, R, 11);
    std::printf("boundary-refined (%zu nodes, %zu hanging): tangent against central differences %s 1e-7\n",
                graded.n_nodes(), graded.n_hanging_nodes(), worst < 1e-7 ? "below" : "ABOVE");
    softpack_tests::n_failed += !(worst < 1e-7);

    // (b) The curve up to P/E = 0.3 against a finer boundary-refined run (Q2, 2 + 2 refinements,
    // 721 nodes: within 3e-4 of the chart's 2081-node reference over P/E in (0, 1], and 2e-4 in
    // [0.1, 0.3]). The chart (doc/validation.md) measured the default's error in [0.1, 0.3] at
    // 5.6e-3: tolerance 6e-3. And it must be at least 3 times smaller than the uniform 89-node
    // mesh's (chart: 2.1e-2 there), run here too.
    write_prm("graded", "implicit", 0, 2);
    write_prm("uniform", "implicit", 1, 0);
    write_prm("fine", "implicit", 2, 2, 30);
    for (const char *name : {"graded", "uniform", "fine"})
      softpack::run_command(std::string(name) + ".prm");
    const auto   fine = read_curve("fine/single_grain.csv");
    const double graded_error  = curve_error(read_curve("graded/single_grain.csv"), fine, 0.1, 0.3);
    const double uniform_error = curve_error(read_curve("uniform/single_grain.csv"), fine, 0.1, 0.3);
    std::printf("single grain, max |phi - phi_fine| over P/E in [0.1, 0.3]: boundary-refined %.1e, uniform 89 nodes %.1e\n",
                graded_error, uniform_error);
    softpack_tests::check_below("boundary-refined: max |phi - phi_fine| in [0.1, 0.3] / 6e-3", graded_error / 6e-3, 1);
    softpack_tests::check_below("its error over the uniform 89-node mesh's", graded_error / uniform_error, 1.0 / 3);
  }
  return softpack_tests::report();
}
