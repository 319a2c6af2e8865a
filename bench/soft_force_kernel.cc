// Soft-body force kernel throughput: internal forces of 2000 bodies of the default template
// (Q2, 2 refinements, 337 nodes) with a random homogeneous-plus-noise deformation, timed over
// repeated evaluations. Prints node-steps per second and µs per node-step (one thread: the
// kernel is not threaded yet).
// Build: cmake --build build --target soft_force_kernel; run: build/bench/soft_force_kernel [bodies] [repeats]
#include <softpack/soft/soft_bodies.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>

int main(int argc, char **argv)
{
  const std::size_t n_bodies = argc > 1 ? std::atoi(argv[1]) : 2000;
  const int         repeats  = argc > 2 ? std::atoi(argv[2]) : 20;
  const softpack::SoftBodyTemplate shape(2, 2);
  const softpack::NeoHookean       law(5e6, 0.495);
  softpack::SoftBodies             bodies(shape, law, 2500);
  std::mt19937                     rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t b = 0; b < n_bodies; ++b)
    bodies.add_body(0.01 * (b % 50), 0.01 * (b / 50), 0.0025 * (1 + 0.3 * u(rng)));
  for (std::size_t i = 0; i < bodies.n_nodes(); ++i)
    {
      bodies.x[i] = 0.98 * bodies.x[i] + 1e-6 * u(rng);
      bodies.y[i] = 1.01 * bodies.y[i] + 1e-6 * u(rng);
    }
  std::vector<double> fx, fy;
  std::size_t         worst;
  bodies.internal_forces(fx, fy, worst); // warm-up
  const auto start = std::chrono::steady_clock::now();
  double     check = 0;
  for (int r = 0; r < repeats; ++r)
    check += bodies.internal_forces(fx, fy, worst);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double node_steps = double(bodies.n_nodes()) * repeats;
  std::printf("{\"bodies\": %zu, \"nodes_per_body\": %zu, \"cells_per_body\": %zu, \"repeats\": %d, "
              "\"seconds\": %.4f, \"node_steps_per_second\": %.4g, \"microseconds_per_node_step\": %.4f, "
              "\"threads\": 1, \"check\": %.6f}\n",
              n_bodies, shape.n_nodes(), shape.n_cells(), repeats, seconds, node_steps / seconds,
              1e6 * seconds / node_steps, check / repeats);
}
