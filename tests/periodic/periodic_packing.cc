// A periodic hard-disc packing (150 discs, mu = 0.1, Domain/Boundary = periodic) compressed to
// jammed at 1 MPa by `softpack run`, then what a user does with it: final.h5 holds the cell and no
// wall contact; its cell analysis (the run's own, and `softpack analyse final.h5`) is that of a
// torus: every face a cell, V − E + F = 0, Euler residual near 0; `softpack export` writes the box
// and `softpack analyse --periodic box.csv` of the CSV gives the same cells. Before that, the
// skip of the contact-free stage in a periodic cell lands where the step-by-step compression does.
#include <softpack/analysis/cell_network.h>
#include <softpack/app/compression_run.h>
#include <softpack/base/parameters.h>
#include <softpack/dynamics/gas_compression.h>
#include <softpack/dynamics/packing_solver.h>
#include <softpack/io/snapshot.h>

#include "../checks.h"
#include "../softpack_process.h"

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

using namespace softpack;
using softpack_tests::check;
using softpack_tests::run_softpack;
using softpack_tests::json_value;

namespace
{
  std::string prm(const std::string &dir, const unsigned int n_particles, const std::string &extra = "")
  {
    const std::string name = dir + ".prm";
    std::ofstream(name) << "include " << SOURCE_DIR << "/../../prm/periodic_hard_discs.prm\n"
                        << "set Output directory = " << dir << "\n"
                        << "subsection Particles\n set Number of particles = " << n_particles << "\nend\n"
                        << "subsection Output\n set Testing = true\nend\n"
                        << extra;
    return name;
  }

  // The contact-free stage in one go against step by step (as tests/run/gas_skip, periodic).
  void gas_skip()
  {
    std::printf("# The contact-free stage of a periodic gas: skipped in one go against stepped\n");
    const Parameters p       = Parameters::read(prm("gas", 60));
    const auto       stepped = make_hard_disc_scene(p), skipped = make_hard_disc_scene(p);
    stepped->start();
    skipped->start();
    PackingSolver &a = stepped->solver(), &b = skipped->solver();
    const double   rate = p.compression.max_strain_rate, s = 1 - rate * a.time_step();
    const unsigned long n = gas_compression::steps_to_first_contact(a.bodies(), *a.periodic_cell(), s);
    std::printf("first contact predicted after %lu steps\n", n);
    check("a first contact is predicted", n > 1, 1, 0);
    for (unsigned long k = 0; k + 1 < n; ++k)
      a.step(rate, rate);
    check("no contact after n - 1 steps", a.network().contacts.empty(), 1, 0);
    b.scale_gas(std::pow(s, double(n - 1)));
    double d = 0;
    for (std::size_t i = 0; i < a.bodies().size(); ++i)
      {
        double dx = a.bodies().x[i] - b.bodies().x[i], dy = a.bodies().y[i] - b.bodies().y[i];
        a.periodic_cell()->minimum_image(dx, dy);
        d = std::max(d, std::hypot(dx, dy));
      }
    check("landing of the skip against the steps < 1e-12 D", d / p.particles.mean_diameter < 1e-12, 1, 0);
    check("cell side, skipped / stepped", b.periodic_cell()->a_x() / a.periodic_cell()->a_x(), 1, 1e-12);
    a.step(rate, rate);
    b.step(rate, rate);
    check("a contact after n steps (stepped)", !a.network().contacts.empty(), 1, 0);
    check("the same contacts after the skip + 1 step", a.network().contacts.size() == b.network().contacts.size(), 1, 0);
  }
} // namespace

int main()
{
  gas_skip();

  std::printf("# 150 hard discs in a periodic cell, mu = 0.1, compressed to jammed at 1 MPa\n");
  std::string log;
  const int   code = run_softpack("run " + prm("packing", 150), log);
  std::printf("%s", log.c_str());
  check("softpack run exits with 0", code, 0, 0);
  if (code != 0)
    return softpack_tests::report();

  const std::string summary = "packing/summary.json";
  check("jammed", json_value(summary, "jammed"), 1, 0);
  check("the contact-free stage was skipped", json_value(summary, "contact_free_steps_skipped") > 0, 1, 0);
  check("stress_xx / sigma0 (the contacts', servo target)", json_value(summary, "stress_xx") / 1e6, 1, 0.01);
  check("stress_yy / sigma0", json_value(summary, "stress_yy") / 1e6, 1, 0.01);
  // Without walls the packing has no wall layer: denser than the walled one (0.81 at N = 300).
  check("phi in [0.80, 0.87]", json_value(summary, "phi"), 0.835, 0.035);

  const Snapshot s = read_snapshot("packing/final.h5");
  check("final.h5 holds the periodic cell", s.cell.has_value(), 1, 0);
  check("the network carries the box (lx = a_x)", s.network.periodic.enabled && s.cell &&
                                                     s.network.periodic.lx == s.cell->a_x() &&
                                                     s.network.periodic.ly == s.cell->b_y(), 1, 0);
  check("the cell area over the domain area", s.cell ? s.cell->area() / s.domain.area() : 0, 1, 1e-12);
  unsigned int n_wall = 0, n_outside = 0;
  for (const auto &c : s.network.contacts)
    n_wall += c.j < 0;
  for (std::size_t i = 0; i < s.discs.size(); ++i)
    n_outside += !(s.discs.x[i] >= s.domain.x_min && s.discs.x[i] < s.domain.x_max && s.discs.y[i] >= s.domain.y_min &&
                   s.discs.y[i] < s.domain.y_max);
  check("wall contacts in final.h5", n_wall, 0, 0);
  check("discs outside the cell", n_outside, 0, 0);

  // The run's analysis and that of `softpack analyse` on the snapshot: a torus has no outer face.
  std::string text;
  check("softpack analyse final.h5 exits with 0", run_softpack("analyse packing/final.h5 -o again --no-figures", text), 0, 0);
  for (const std::string dir : {"packing", "again"})
    {
      const std::string a = dir + "/analysis.json";
      std::printf("# %s/analysis.json\n", dir.c_str());
      check("  periodic", json_value(a, "periodic"), 1, 0);
      check("  cells - faces (no wall cells, no outer face)", json_value(a, "n_cells") - json_value(a, "n_faces"), 0, 0);
      check("  V - E + F on the torus", json_value(a, "euler_characteristic_defect"), 0, 0);
      // On a torus V − E + F = 0 and Σ n = 2E, so z = 2E/V = 2n/(n − 2) exactly once every
      // rattler-free contact is an edge with a cell on each side (none pruned here; walls took
      // 0.06 off it at N = 300, tests/run/compression_small).
      check("  |Euler residual| < 1e-9", std::abs(json_value(a, "euler_residual")) < 1e-9, 1, 0);
      check("  contacts pruned", json_value(a, "n_pruned"), 0, 0);
    }

  // export writes box.csv; analyse --periodic box.csv reads the network back as periodic.
  check("softpack export exits with 0", run_softpack("export packing/final.h5 csv", text), 0, 0);
  std::printf("%s", std::regex_replace(text, std::regex("[-0-9.e]+,[-0-9.e]+ --origin [-0-9.e]+,[-0-9.e]+"), "LX,LY --origin X0,Y0").c_str());
  check("box.csv written", std::filesystem::exists("csv/box.csv"), 1, 0);
  check("softpack analyse --periodic box.csv exits with 0",
        run_softpack("analyse --particles csv/particles.csv --contacts csv/contacts.csv --periodic csv/box.csv "
                     "--no-figures -o csv",
                     text),
        0, 0);
  for (const char *key : {"n_cells", "mean_cell_order", "z", "euler_residual", "phi", "gamma_alpha", "coaxiality_S"})
    check(("  CSV against snapshot: " + std::string(key)).c_str(),
          json_value("csv/analysis.json", key) - json_value("packing/analysis.json", key), 0, 1e-8);

  // The jammed state as the start of another run: the same cell, still jammed at the first check.
  std::printf("# the jammed packing as Compression/Initial state\n");
  const std::string from = "subsection Compression\n set Initial state = packing/final.h5\nend\n";
  check("softpack run from final.h5 exits with 0", run_softpack("run " + prm("restarted", 150, from), text), 0, 0);
  check("  jammed", json_value("restarted/summary.json", "jammed"), 1, 0);
  check("  steps taken (at most one check interval)",
        json_value("restarted/summary.json", "steps") - json_value(summary, "steps") <= 100, 1, 0);
  check("  phi unchanged (|difference| < 1e-6)",
        std::abs(json_value("restarted/summary.json", "phi") - json_value(summary, "phi")) < 1e-6, 1, 0);
  // A periodic snapshot is not a walled start, nor the other way round: one line, exit 2.
  const int walls_code = run_softpack("run " + prm("walls_from_periodic", 150, from + "subsection Domain\n set Boundary = walls\nend\n"), text);
  std::printf("%s", text.c_str());
  check("  Boundary = walls from a periodic snapshot: exit 2", walls_code, 2, 0);
  check("  ... and nothing written", std::filesystem::exists("walls_from_periodic"), 0, 0);

  std::printf("euler_residual %.6f, mean cell order %.6f, z %.6f\n", json_value("packing/analysis.json", "euler_residual"),
              json_value("packing/analysis.json", "mean_cell_order"), json_value("packing/analysis.json", "z"));
  return softpack_tests::report();
}
