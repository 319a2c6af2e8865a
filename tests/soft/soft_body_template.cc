// The unit-disc template: node counts per resolution, area and mass, boundary nodes. Then the
// batched force kernel (SoftBodies::internal_forces) against the original scalar one on
// randomly deformed bodies, with every instruction set this CPU runs; an inverted element names
// its body; 1 and 2 threads give the same bits.
#include <softpack/base/parallel.h>
#include <softpack/soft/soft_bodies.h>
#include <softpack/soft/soft_body_template.h>
#include <softpack/soft/soft_force_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>

namespace
{
  using namespace softpack;

  /** Bodies of radius ~1e-3 within r of (cx, cy), deformed by a random affine map plus noise of 2 % of r per node. */
  SoftBodies deformed_bodies(const SoftBodyTemplate &t, const bool selective, const std::size_t n, const double cx,
                             const double cy, const unsigned int seed)
  {
    SoftBodies                             bodies(t, NeoHookean(5e6, 0.45), 1000, selective);
    std::mt19937                           rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t b = 0; b < n; ++b)
      {
        const double r = 1e-3 * (1 + 0.3 * u(rng)), ox = cx + r * u(rng), oy = cy + r * u(rng);
        bodies.add_body(ox, oy, r);
        const double a = 1 + 0.1 * u(rng), c = 0.1 * u(rng), d = 0.1 * u(rng), e = 1 + 0.1 * u(rng);
        for (std::size_t k = bodies.first_node(b); k < bodies.first_node(b) + t.n_nodes(); ++k)
          {
            const double X = bodies.x[k] - ox, Y = bodies.y[k] - oy;
            bodies.x[k] = ox + a * X + c * Y + 0.02 * r * u(rng);
            bodies.y[k] = oy + d * X + e * Y + 0.02 * r * u(rng);
          }
      }
    return bodies;
  }

  /** max |f − g| / max |g| over both components. */
  double difference(const std::vector<double> &fx, const std::vector<double> &fy, const std::vector<double> &gx,
                    const std::vector<double> &gy)
  {
    double diff = 0, scale = 0;
    for (std::size_t i = 0; i < gx.size(); ++i)
      {
        diff  = std::max({diff, std::abs(fx[i] - gx[i]), std::abs(fy[i] - gy[i])});
        scale = std::max({scale, std::abs(gx[i]), std::abs(gy[i])});
      }
    return diff / scale;
  }

  int check(const char *what, const bool ok)
  {
    std::printf("%-100s %s\n", what, ok ? "ok" : "FAILED");
    return !ok;
  }

  int check_kernel()
  {
    int                 n_failed = 0;
    std::vector<double> ox, oy, nx, ny;
    std::size_t         old_body = 0, new_body = 0;
    const auto          default_isa = soft_kernel::current();
    char                line[200];
    for (const unsigned int degree : {1u, 2u, 3u, 4u})
      for (const bool selective : {true, false})
        {
          // 13 bodies: one batch of 8 and a short one of 5.
          const SoftBodyTemplate t(degree == 1 ? 2 : 1, degree);
          SoftBodies             bodies  = deformed_bodies(t, selective, 13, 0, 0, degree);
          const double           old_min = bodies.internal_forces_scalar(ox, oy, old_body);
          double worst = 0, worst_j = 0;
          bool   same_body = true;
          for (const auto isa : soft_kernel::supported())
            {
              soft_kernel::use(isa);
              const double new_min = bodies.internal_forces(nx, ny, new_body);
              worst     = std::max(worst, difference(nx, ny, ox, oy));
              worst_j   = std::max(worst_j, std::abs(new_min - old_min));
              same_body = same_body && new_body == old_body;
            }
          soft_kernel::use(default_isa);
          // Round-off: the kernels sum in other orders and the batched one fuses multiply-adds.
          // Cells of degree 3 and 4 with 2 % noise are badly shaped: 1e-12 is met to a factor ~2.
          const double tol = degree <= 2 ? 1e-12 : 1e-11;
          std::snprintf(line, sizeof line,
                        "degree %u, %s integration, %zu nodes: batched vs scalar forces within %.0e, min J, its body",
                        degree, selective ? "selective" : "full", t.n_nodes(), tol);
          n_failed += check(line, worst < tol && worst_j < 1e-13 && same_body);
        }

    // An inverted element names its body, in the short batch too.
    const SoftBodyTemplate t(1, 2);
    for (const std::size_t victim : {2u, 11u})
      {
        SoftBodies        bodies = deformed_bodies(t, true, 13, 0, 0, 7);
        const std::size_t k      = bodies.first_node(victim) + t.cell_nodes[0];
        bodies.x[k] += 3 * bodies.radius[victim]; // folds the cells around node k
        bool ok = bodies.internal_forces_scalar(ox, oy, old_body) <= 0 && old_body == victim;
        for (const auto isa : soft_kernel::supported())
          {
            soft_kernel::use(isa);
            ok = ok && bodies.internal_forces(nx, ny, new_body) <= 0 && new_body == victim;
          }
        soft_kernel::use(default_isa);
        std::snprintf(line, sizeof line, "inverted element in body %zu of 13: min J <= 0 and body_of_min_j = %zu", victim,
                      victim);
        n_failed += check(line, ok);
      }

    // 1 and 2 threads: the same bits (101 bodies: 13 batches).
    const SoftBodies many = deformed_bodies(t, true, 101, 0.1, 0.2, 3);
    parallel::set_thread_limit(1);
    std::vector<double> ax, ay, bx, by;
    std::size_t         a_body, b_body;
    const double        a_min = many.internal_forces(ax, ay, a_body);
    parallel::set_thread_limit(2);
    const double b_min = many.internal_forces(bx, by, b_body);
    parallel::set_thread_limit(1);
    n_failed += check("forces and min J on 1 and 2 threads bit-identical",
                      ax == bx && ay == by && a_min == b_min && a_body == b_body);
    return n_failed;
  }
  /**
   * Boundary-refined templates (hanging nodes): masses, boundary, the patch test (an affine map of
   * the free nodes puts every hanging node where the map puts it, so F is the map at every
   * quadrature point: energy W(A)·area and area det(A)·area to round-off), forces the exact
   * gradient of the energy (the condensation is the transpose of the interpolation), and the
   * batched kernel against the scalar one.
   */
  int check_boundary_refined()
  {
    int  n_failed = 0;
    char line[220];
    for (const auto [refinements, degree, cuts] : {std::array<unsigned int, 3>{1, 2, 1}, {0, 2, 2}, {0, 3, 2}, {1, 1, 2}})
      {
        const SoftBodyTemplate t(refinements, degree, cuts);
        double area = 0;
        for (const double w : t.full.weight)
          area += w;
        const double mass = std::accumulate(t.lumped_mass.begin(), t.lumped_mass.end(), 0.0);
        const bool   positive_mass = *std::min_element(t.lumped_mass.begin(), t.lumped_mass.end()) > 0;
        double       worst_radius = 0;
        for (const auto b : t.boundary_nodes)
          worst_radius = std::max(worst_radius, std::abs(std::hypot(t.reference_x[b], t.reference_y[b]) - 1));

        // The patch test, on a body of radius 1e-3 mapped by A.
        const NeoHookean law(5e6, 0.45);
        SoftBodies       bodies(t, law, 1000, true);
        bodies.add_body(0.3, -0.2, 1e-3);
        const double A[4] = {1.1, 0.2, -0.05, 0.85}, det_a = A[0] * A[3] - A[1] * A[2];
        for (std::size_t k = 0; k < t.n_nodes(); ++k)
          {
            const double X = bodies.x[k] - 0.3, Y = bodies.y[k] + 0.2;
            bodies.x[k] = 0.3 + A[0] * X + A[1] * Y, bodies.y[k] = -0.2 + A[2] * X + A[3] * Y;
          }
        const double ln_j = std::log(det_a), G = law.shear_modulus(), lambda = law.lambda();
        // Each part of W on its own rule's area (the reduced rule's differs by its quadrature error).
        double reduced_area = 0;
        for (const double w : t.reduced.weight)
          reduced_area += w;
        const double w_full = 0.5 * G * (A[0] * A[0] + A[1] * A[1] + A[2] * A[2] + A[3] * A[3] - 2 - 2 * ln_j),
                     w_vol  = 0.5 * lambda * ln_j * ln_j;
        const double ref_area = area * 1e-6;
        const double energy_error =
          std::abs(bodies.strain_energy() / ((w_full * area + w_vol * reduced_area) * 1e-6) - 1);
        const double area_error   = std::abs(bodies.area(0) / (det_a * ref_area) - 1);

        // Forces against central differences of the energy, on a randomly deformed body.
        SoftBodies          deformed = deformed_bodies(t, true, 1, 0, 0, 5);
        std::vector<double> fx, fy;
        std::size_t         body;
        deformed.internal_forces_scalar(fx, fy, body);
        const double h = 1e-7 * deformed.radius[0];
        double       gradient_error = 0, scale = 0;
        for (std::size_t k = 0; k < t.n_nodes(); k += 3)
          {
            const double x0 = deformed.x[k];
            deformed.x[k]   = x0 + h;
            const double ep = deformed.strain_energy();
            deformed.x[k]   = x0 - h;
            const double em = deformed.strain_energy();
            deformed.x[k]   = x0;
            gradient_error  = std::max(gradient_error, std::abs(-(ep - em) / (2 * h) - fx[k]));
            scale           = std::max(scale, std::abs(fx[k]));
          }

        // The batched kernel on 13 deformed bodies against the scalar one, every instruction set.
        SoftBodies          many = deformed_bodies(t, true, 13, 0, 0, degree + cuts);
        std::vector<double> ox, oy, nx, ny;
        std::size_t         old_body, new_body;
        const double        old_min     = many.internal_forces_scalar(ox, oy, old_body);
        const auto          default_isa = soft_kernel::current();
        double              worst = 0;
        bool                same = true;
        for (const auto isa : soft_kernel::supported())
          {
            soft_kernel::use(isa);
            const double new_min = many.internal_forces(nx, ny, new_body);
            worst = std::max(worst, difference(nx, ny, ox, oy));
            same  = same && new_body == old_body && std::abs(new_min - old_min) < 1e-13;
          }
        soft_kernel::use(default_isa);

        // Tolerances: round-off (degree 3: thin cells, gradients ~25/r, so 1e-11 as for the kernel
        // above), but for the central differences (h = 1e-7 r: truncation ~h², and cancellation
        // ~1e-16 W / h, a few 1e-7 of the largest force).
        const double kernel_tol = degree <= 2 ? 1e-12 : 1e-11;
        const bool   ok = std::abs(mass / area - 1) < 1e-12 && positive_mass && worst_radius < 1e-12 &&
                        energy_error < kernel_tol && area_error < kernel_tol && gradient_error < 1e-6 * scale &&
                        worst < kernel_tol && same;
        std::snprintf(line, sizeof line,
                      "degree %u refinements %u boundary cuts %u: %3zu nodes (%3zu hanging), %3zu cells, %3zu boundary nodes, "
                      "area/pi %.6f, mass/area %.6f, min node distance %.4f",
                      degree, refinements, cuts, t.n_nodes(), t.n_hanging_nodes(), t.n_cells(), t.boundary_nodes.size(),
                      area / M_PI, mass / area, t.min_node_distance);
        std::printf("%s\n", line);
        n_failed += check("  masses > 0 summing to the area, boundary on the circle, patch test (energy, area), "
                          "forces = -dW/dx, batched = scalar",
                          ok);
        if (!ok)
          std::printf("  energy %.1e area %.1e gradient %.1e (of %.1e) kernel %.1e\n", energy_error, area_error,
                      gradient_error, scale, worst);
      }
    return n_failed;
  }

  /**
   * SoftBodies::max_frequencies(), the run's check of the deformed bodies' step: all bodies at
   * once give each the bits of max_frequency() of an undeformed body of its radius (with and
   * without the wall penalty); a rigid motion leaves ω_max as it was (to the central differences'
   * 1e-6); a body compressed isotropically is stiffer the more it is compressed (the volumetric
   * tangent λ(1 − ln J)/J² grows as J falls, the elements shrink).
   */
  int check_deformed_frequencies()
  {
    int                    n_failed = 0;
    const SoftBodyTemplate t(0, 2, 2);
    const NeoHookean       law(5e6, 0.495);
    const double           k_wall = 5e6 / 2e-3, radii[3] = {0.8e-3, 1e-3, 1.3e-3};
    SoftBodies             bodies(t, law, 1000, true);
    for (const double r : radii) // at the probe's place: the differences' round-off depends on it
      bodies.add_body(0, 0, r);
    bool same = true;
    for (const double k : {0.0, k_wall})
      {
        const auto omega = bodies.max_frequencies(k, 200);
        for (std::size_t b = 0; b < 3; ++b)
          same = same && omega[b] == bodies.max_frequency(radii[b], k);
      }
    n_failed += check("max_frequencies: every body the bits of max_frequency (3 radii, with and without wall)", same);

    // Body 1 rotated by 30 degrees and moved; body 2 compressed isotropically to J = 0.9, then 0.8.
    // 2000 iterations: ω_max of the symmetric undeformed body converges slowly (0.4 % low after
    // 40, 3e-5 apart from two start vectors after 200).
    const double      w0 = bodies.max_frequencies(k_wall, 2000)[1], c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
    const std::size_t o1 = bodies.first_node(1), o2 = bodies.first_node(2), n = t.n_nodes();
    for (std::size_t k = o1; k < o1 + n; ++k)
      {
        const double X = bodies.x[k], Y = bodies.y[k];
        bodies.x[k] = c * X - s * Y + 0.01, bodies.y[k] = s * X + c * Y - 0.02;
      }
    const double w2_ref = bodies.max_frequencies(k_wall, 200)[2];
    std::vector<double> x2(bodies.x.begin() + o2, bodies.x.begin() + o2 + n),
      y2(bodies.y.begin() + o2, bodies.y.begin() + o2 + n);
    double w2[2];
    for (const int a : {0, 1})
      {
        const double stretch = std::sqrt(a == 0 ? 0.9 : 0.8), cx = 0, cy = 0;
        for (std::size_t k = 0; k < n; ++k)
          bodies.x[o2 + k] = cx + stretch * (x2[k] - cx), bodies.y[o2 + k] = cy + stretch * (y2[k] - cy);
        w2[a] = bodies.max_frequencies(k_wall, 200)[2];
      }
    const double w1 = bodies.max_frequencies(k_wall, 2000)[1];
    char line[200];
    std::snprintf(line, sizeof line, "compressed isotropically to J = 0.9, 0.8: omega_max/undeformed %.3f, %.3f",
                  w2[0] / w2_ref, w2[1] / w2_ref);
    std::printf("%s\n", line);
    n_failed += check("  rigid motion keeps omega_max (1e-6), compression raises it (J = 1 < 0.9 < 0.8)",
                      std::abs(w1 / w0 - 1) < 1e-6 && w2_ref < w2[0] && w2[0] < w2[1]);
    return n_failed;
  }
} // namespace

int main()
{
  int n_failed = 0;
  for (const unsigned int degree : {1u, 2u})
    {
    double previous_error = 0;
    for (const unsigned int refinements : {1u, 2u, 3u})
      {
        const softpack::SoftBodyTemplate t(refinements, degree);
        double area = 0;
        for (const double w : t.full.weight)
          area += w;
        const double mass = std::accumulate(t.lumped_mass.begin(), t.lumped_mass.end(), 0.0);
        double       perimeter = 0;
        for (const double l : t.boundary_tributary_length)
          perimeter += l;
        double worst_radius = 0;
        for (const auto b : t.boundary_nodes)
          worst_radius = std::max(worst_radius, std::abs(std::hypot(t.reference_x[b], t.reference_y[b]) - 1));
        // The mapping of degree p interpolates the circle: the area error falls as h^(2p), by
        // 2^(2p) per refinement (within 25 %: the asymptotic rate is reached from the coarsest
        // mesh on). Masses are the row sums of the consistent mass matrix: they add up to the
        // area to round-off. Boundary nodes lie on the circle to round-off.
        const double error = 1 - area / M_PI;
        const bool   first = previous_error == 0;
        const double rate  = first ? 0.0 : previous_error / error;
        previous_error     = error;
        const bool ok = (first || std::abs(rate / std::pow(2.0, 2 * degree) - 1) < 0.25) &&
                        std::abs(mass / area - 1) < 1e-12 && worst_radius < 1e-12;
        n_failed += !ok;
        std::printf("degree %u refinements %u: %4zu nodes, %3zu cells, %3zu boundary nodes, area/pi %.6f (error ratio to the coarser mesh %5.2f), "
                    "mass/area %.6f, perimeter/2pi %.6f, min node distance %.4f %s\n",
                    degree, refinements, t.n_nodes(), t.n_cells(), t.boundary_nodes.size(), area / M_PI, rate,
                    mass / area, perimeter / (2 * M_PI), t.min_node_distance, ok ? "ok" : "FAILED");
      }
    }
  n_failed += check_kernel();
  n_failed += check_boundary_refined();
  n_failed += check_deformed_frequencies();
  return n_failed ? 1 : 0;
}
