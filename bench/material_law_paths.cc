// What a material law without a batched kernel costs: SoftBodies' internal forces of 2000 bodies
// (random homogeneous-plus-noise deformation, as bench/soft_force_kernel.cc) through the batched
// neo-Hookean kernel (SoftBodies::internal_forces, the instruction set chosen at run time) and
// through the generic path (SoftBodies::internal_forces_generic: one virtual call of the law per
// quadrature point and energy part), for the neo-Hookean law and for Saint Venant-Kirchhoff, and
// for reference the batched kernel with every instruction set the CPU runs and the scalar
// neo-Hookean kernel (SoftBodies::internal_forces_scalar, no virtual calls), on
// one thread, for the mixture template (Q2, 1 refinement, 89 nodes) and the default one
// (Q2, 2 refinements, 337 nodes). Each time is the best of `trials`. One JSON line per case.
// Build: cmake --build build --target material_law_paths
// Run:   build/bench/material_law_paths [bodies] [repeats] [trials]
#include <softpack/base/parallel.h>
#include <softpack/material/material_laws.h>
#include <softpack/material/neo_hookean_law.h>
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

  template <typename Kernel>
  double best_time(const SoftBodies &bodies, const int repeats, const int trials, Kernel kernel)
  {
    std::vector<double> fx, fy;
    std::size_t         worst;
    kernel(bodies, fx, fy, worst); // warm-up
    double best = 1e300;
    for (int t = 0; t < trials; ++t)
      {
        const auto start = std::chrono::steady_clock::now();
        for (int r = 0; r < repeats; ++r)
          kernel(bodies, fx, fy, worst);
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
    return 1e6 * best / (double(bodies.n_nodes()) * repeats);
  }

  SoftBodies make_bodies(const SoftBodyTemplate &shape, std::shared_ptr<const MaterialLaw> law, const std::size_t n)
  {
    SoftBodies                             bodies(shape, std::move(law), 2500);
    std::mt19937                           rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t b = 0; b < n; ++b)
      bodies.add_body(0.01 * (b % 50), 0.01 * (b / 50), 0.0025 * (1 + 0.3 * u(rng)));
    for (std::size_t i = 0; i < bodies.n_nodes(); ++i)
      {
        bodies.x[i] = 0.98 * bodies.x[i] + 1e-6 * u(rng);
        bodies.y[i] = 1.01 * bodies.y[i] + 1e-6 * u(rng);
      }
    return bodies;
  }
} // namespace

int main(int argc, char **argv)
{
  const std::size_t n_bodies = argc > 1 ? std::atoi(argv[1]) : 2000;
  const int         repeats  = argc > 2 ? std::atoi(argv[2]) : 5;
  const int         trials   = argc > 3 ? std::atoi(argv[3]) : 3;
  parallel::set_thread_limit(1);
  std::printf("# material law paths: %zu bodies, %d repeats, best of %d, 1 thread, batched kernel %s\n", n_bodies,
              repeats, trials, soft_kernel::name(soft_kernel::current()));
  SoftMaterialParameters p; // E = 5 MPa, ν = 0.495
  const std::shared_ptr<const MaterialLaw> nh  = material_laws().create("neo-Hookean", p);
  const std::shared_ptr<const MaterialLaw> svk = material_laws().create("Saint Venant-Kirchhoff", p);
  auto batched = [](const SoftBodies &s, auto &fx, auto &fy, auto &w) { return s.internal_forces(fx, fy, w); };
  auto generic = [](const SoftBodies &s, auto &fx, auto &fy, auto &w) { return s.internal_forces_generic(fx, fy, w); };
  for (const unsigned int refinements : {1u, 2u})
    {
      const SoftBodyTemplate shape(refinements, 2);
      const SoftBodies       bn = make_bodies(shape, nh, n_bodies), bs = make_bodies(shape, svk, n_bodies);
      const double           t_batched = best_time(bn, repeats, trials, batched);
      struct Row
      {
        std::string law, path;
        double      us;
      };
      std::vector<Row> rows{{"neo-Hookean", std::string("batched ") + soft_kernel::name(soft_kernel::current()), t_batched}};
      // The batched kernel with each instruction set, and the scalar neo-Hookean kernel without virtual calls.
      const auto isa = soft_kernel::current();
      for (const auto other : soft_kernel::supported())
        if (other != isa)
          {
            soft_kernel::use(other);
            rows.push_back({"neo-Hookean", std::string("batched ") + soft_kernel::name(other),
                            best_time(bn, repeats, trials, batched)});
          }
      soft_kernel::use(isa);
      rows.push_back({"neo-Hookean", "scalar (internal_forces_scalar)",
                      best_time(bn, repeats, trials,
                                [](const SoftBodies &s, auto &fx, auto &fy, auto &w) { return s.internal_forces_scalar(fx, fy, w); })});
      rows.push_back({"neo-Hookean", "generic", best_time(bn, repeats, trials, generic)});
      rows.push_back({"Saint Venant-Kirchhoff", "generic", best_time(bs, repeats, trials, generic)});
      for (const Row &r : rows)
        std::printf("{\"nodes_per_body\": %zu, \"bodies\": %zu, \"law\": \"%s\", \"path\": \"%s\", "
                    "\"microseconds_per_node_step\": %.5f, \"over_batched_neo_hookean\": %.2f}\n",
                    shape.n_nodes(), n_bodies, r.law.c_str(), r.path.c_str(), r.us, r.us / t_batched);
    }
  return 0;
}
