// Soft-body force kernel throughput: internal forces of 2000 bodies with a random
// homogeneous-plus-noise deformation, timed over repeated evaluations, for the single grain's
// template (Q2, 2 refinements, 337 nodes), the former mixture template (Q2, 1 refinement, 89
// nodes) and the packing default (Q2, 0 refinements + 2 boundary refinements: 89 free nodes, 24
// of the 113 cell nodes hanging, which the batched kernel evaluates on expanded copies): the
// original scalar kernel (SoftBodies::internal_forces_scalar, one thread) against the batched
// one (SoftBodies::internal_forces) on 1 and 2 threads and with each instruction set the CPU
// runs. Each time is the best of `trials`, per free (stored) node. Prints one JSON line per case.
// Build: cmake --build build --target soft_force_kernel
// Run:   build/bench/soft_force_kernel [bodies] [repeats] [trials]
#include <softpack/base/parallel.h>
#include <softpack/soft/soft_bodies.h>
#include <softpack/soft/soft_force_kernel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace
{
  using namespace softpack;

  struct Case
  {
    std::string kernel;
    unsigned    threads;
    double      us_per_node_step;
  };

  template <typename Kernel>
  double best_time(const SoftBodies &bodies, const int repeats, const int trials, Kernel kernel, double &check)
  {
    std::vector<double> fx, fy;
    std::size_t         worst;
    kernel(bodies, fx, fy, worst); // warm-up
    double best = 1e300;
    check       = 0;
    for (int t = 0; t < trials; ++t)
      {
        const auto start = std::chrono::steady_clock::now();
        check            = 0;
        for (int r = 0; r < repeats; ++r)
          check += kernel(bodies, fx, fy, worst);
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
    check /= repeats;
    return 1e6 * best / (double(bodies.n_nodes()) * repeats);
  }
} // namespace

int main(int argc, char **argv)
{
  const std::size_t n_bodies = argc > 1 ? std::atoi(argv[1]) : 2000;
  const int         repeats  = argc > 2 ? std::atoi(argv[2]) : 10;
  const int         trials   = argc > 3 ? std::atoi(argv[3]) : 3;
  const NeoHookean  law(5e6, 0.495);
  std::printf("# soft force kernel: %zu bodies, %d repeats, best of %d; instruction sets here:", n_bodies, repeats,
              trials);
  for (const auto isa : soft_kernel::supported())
    std::printf(" %s", soft_kernel::name(isa));
  std::printf(" (default %s)\n", soft_kernel::name(soft_kernel::current()));
  const auto default_isa = soft_kernel::current();

  const struct
  {
    unsigned int refinements, boundary_refinements;
  } meshes[] = {{2, 0}, {1, 0}, {0, 2}};
  for (const auto mesh : meshes)
    {
      const SoftBodyTemplate shape(mesh.refinements, 2, mesh.boundary_refinements);
      SoftBodies             bodies(shape, law, 2500);
      std::mt19937           rng(1);
      std::uniform_real_distribution<double> u(-1, 1);
      for (std::size_t b = 0; b < n_bodies; ++b)
        bodies.add_body(0.01 * (b % 50), 0.01 * (b / 50), 0.0025 * (1 + 0.3 * u(rng)));
      for (std::size_t i = 0; i < bodies.n_nodes(); ++i)
        {
          bodies.x[i] = 0.98 * bodies.x[i] + 1e-6 * u(rng);
          bodies.y[i] = 1.01 * bodies.y[i] + 1e-6 * u(rng);
        }
      // Agreement of the two kernels: largest force difference over the largest force.
      std::vector<double> ox, oy, nx, ny;
      std::size_t         wo, wn;
      bodies.internal_forces_scalar(ox, oy, wo);
      bodies.internal_forces(nx, ny, wn);
      double diff = 0, scale = 0;
      for (std::size_t i = 0; i < ox.size(); ++i)
        {
          diff  = std::max({diff, std::abs(nx[i] - ox[i]), std::abs(ny[i] - oy[i])});
          scale = std::max({scale, std::abs(ox[i]), std::abs(oy[i])});
        }

      std::vector<Case> cases;
      double            check;
      parallel::set_thread_limit(1);
      cases.push_back({"scalar (old)", 1,
                       best_time(bodies, repeats, trials,
                                 [](const SoftBodies &s, auto &fx, auto &fy, auto &w) {
                                   return s.internal_forces_scalar(fx, fy, w);
                                 },
                                 check)});
      const double old_check = check;
      for (const auto isa : soft_kernel::supported())
        for (const unsigned threads : {1u, 2u})
          {
            soft_kernel::use(isa);
            parallel::set_thread_limit(threads);
            cases.push_back({std::string("batched ") + soft_kernel::name(isa), threads,
                             best_time(bodies, repeats, trials,
                                       [](const SoftBodies &s, auto &fx, auto &fy, auto &w) {
                                         return s.internal_forces(fx, fy, w);
                                       },
                                       check)});
          }
      soft_kernel::use(default_isa);
      parallel::set_thread_limit(1);
      for (const auto &c : cases)
        std::printf("{\"refinements\": %u, \"boundary_refinements\": %u, \"nodes_per_body\": %zu, "
                    "\"hanging_nodes_per_body\": %zu, \"cells_per_body\": %zu, \"bodies\": %zu, \"kernel\": \"%s\", "
                    "\"threads\": %u, \"microseconds_per_node_step\": %.5f, \"speed-up\": %.2f}\n",
                    mesh.refinements, mesh.boundary_refinements, shape.n_nodes(), shape.n_hanging_nodes(),
                    shape.n_cells(), n_bodies, c.kernel.c_str(), c.threads, c.us_per_node_step,
                    cases[0].us_per_node_step / c.us_per_node_step);
      std::printf("# %zu nodes: max |f_new - f_old| / max |f_old| = %.2e; min J old %.9f new %.9f (bodies %zu, %zu)\n",
                  shape.n_nodes(), diff / scale, old_check, check, wo, wn);
    }
}
