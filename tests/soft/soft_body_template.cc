// The unit-disc template: node counts per resolution, area and mass, boundary nodes.
#include <softpack/soft/soft_body_template.h>

#include <cmath>
#include <cstdio>
#include <numeric>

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
  return n_failed ? 1 : 0;
}
