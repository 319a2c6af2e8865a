// An external program against an installed softpack: a deal.II-based header (the neo-Hookean law
// on dealii::Tensor), a parameter file from the installed share/softpack/prm, the analysis of a
// network built by hand, and where the installed library looks for its plotting scripts.
// Usage: app PREFIX (the install prefix, to print paths relative to it).
#include <softpack/analysis/cell_network.h>
#include <softpack/analysis/packing_metrics.h>
#include <softpack/base/install_paths.h>
#include <softpack/base/parameters.h>
#include <softpack/material/neo_hookean.h>

#include <deal.II/base/tensor.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

int main(int argc, char **argv)
{
  if (argc != 2)
    {
      std::fprintf(stderr, "usage: app PREFIX\n");
      return 2;
    }
  const std::filesystem::path prefix = std::filesystem::canonical(argv[1]);
  std::printf("softpack %s found by find_package\n", SOFTPACK_FOUND_VERSION);

  // deal.II through softpack's header: Cauchy stress of a 10 % uniaxial stretch.
  const softpack::NeoHookean law(5e6, 0.3);
  dealii::Tensor<2, 2>       F;
  F[0][0] = 1.1;
  F[1][1] = 1.0;
  const auto sigma = law.cauchy(F);
  std::printf("neo-Hookean Cauchy stress [MPa]: xx %.6f yy %.6f xy %.6f\n", sigma[0][0] / 1e6,
              sigma[1][1] / 1e6, sigma[0][1] / 1e6);

  // An installed parameter file, read by softpack's parser.
  const std::string prm = std::string(SOFTPACK_FOUND_PRM_DIR) + "/hard_discs.prm";
  const softpack::Parameters p = softpack::Parameters::read(prm);
  std::printf("hard_discs.prm: %u particles, friction %.3f, soft fraction %.3f\n", p.particles.n_particles,
              p.contact.friction_coefficient, p.particles.soft_fraction);

  // Four unit discs in a 4 x 4 box, each touching two neighbours and two walls, unit forces.
  softpack::ContactNetwork net;
  net.domain = {0, 4, 0, 4};
  for (const double y : {1.0, 3.0})
    for (const double x : {1.0, 3.0})
      net.bodies.push_back({x, y, M_PI, 1.0, false});
  auto contact = [&](int i, int j, double x, double y) {
    const double cx = net.bodies[i].x, cy = net.bodies[i].y;
    const double dx = x - cx, dy = y - cy, len = std::hypot(dx, dy);
    net.contacts.push_back({i, j, x, y, dx / len, dy / len, 1.0, 0.0});
  };
  contact(0, 1, 2, 1), contact(2, 3, 2, 3), contact(0, 2, 1, 2), contact(1, 3, 3, 2);
  contact(0, softpack::wall_left, 0, 1), contact(0, softpack::wall_bottom, 1, 0);
  contact(1, softpack::wall_right, 4, 1), contact(1, softpack::wall_bottom, 3, 0);
  contact(2, softpack::wall_left, 0, 3), contact(2, softpack::wall_top, 1, 4);
  contact(3, softpack::wall_right, 4, 3), contact(3, softpack::wall_top, 3, 4);
  const softpack::PackingMetrics m = softpack::compute_packing_metrics(net);
  std::printf("2 x 2 discs: phi %.6f, z %.6f, rattlers %u, stress xx %.6f yy %.6f xy %.6f\n", m.phi, m.z,
              m.n_rattlers, m.stress[0], m.stress[1], m.stress[2]);
  const softpack::CellNetwork cells = softpack::build_cell_network(net);
  std::printf("cells: %zu, first of order %u and area %.6f\n", cells.cells.size(),
              cells.cells.empty() ? 0u : cells.cells[0].order, cells.cells.empty() ? 0.0 : cells.cells[0].area);

  // The installed library finds the installed scripts, not the source tree's.
  const std::filesystem::path scripts = std::filesystem::canonical(softpack::scripts_directory());
  const std::string           rel     = scripts.lexically_relative(prefix).string();
  std::printf("scripts: %s%s\n", rel.rfind("..", 0) == 0 ? "outside the prefix: " : "PREFIX/",
              rel.rfind("..", 0) == 0 ? scripts.c_str() : rel.c_str());
  std::printf("plot_analysis.py installed: %s\n",
              std::filesystem::exists(scripts / "plot_analysis.py") ? "yes" : "no");
  return 0;
}
