// Simple shear of hard discs in a periodic cell (Compression/Loading protocol = simple shear).
// First the sheared cell alone: the Lees–Edwards flip (b → b − a past b_x = a_x/2) keeps every
// minimum image, the analysis' tilted PeriodicBox gives the cell's minimum images, and discs at
// rest in the peculiar frame are carried by the streaming velocity γ̇ (y − y_c) while the cell
// tilts at γ̇. Then `softpack run` of 150 discs, mu = 0.5: jammed isotropically, sheared at
// I = 0.01 to gamma = 1 under sigma_n = sigma0: the steady mu_eff is positive, sigma_n is held at
// sigma0, the tilt stays within ±a/2, and the snapshot at gamma = 1 is read back and analysed as
// a periodic network (a torus: no wall cells, V − E + F = 0), also through `softpack export` and
// `softpack analyse --periodic box.csv` (the box with its tilt).
#include <softpack/analysis/periodic_box.h>
#include <softpack/contact/contact_law.h>
#include <softpack/dynamics/dem_solver.h>
#include <softpack/io/snapshot.h>
#include <softpack/scene/periodic_cell.h>

#include "../checks.h"
#include "../softpack_process.h"

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace softpack;
using softpack_tests::check;
using softpack_tests::check_below;
using softpack_tests::run_softpack;
using softpack_tests::json_value;
using softpack_tests::read_csv;

namespace
{
  void sheared_cell()
  {
    std::printf("# The sheared cell: Lees–Edwards flip, tilted PeriodicBox\n");
    const double L = 1.3;
    PeriodicCell cell(L, 0, 0.3 * L, 0.9 * L, 0.1, -0.2);
    cell.shear(0.35, 0.25); // b_x = 0.3 L + 0.35 · 0.9 L = 0.615 L > L/2
    check("tilt after the shear, b_x / a_x", cell.b_x() / cell.a_x(), 0.615, 1e-12);
    PeriodicCell flipped = cell;
    check("reduce_tilt: b -> b - a", flipped.reduce_tilt(), 1, 0);
    check("tilt after the flip, b_x / a_x", flipped.b_x() / flipped.a_x(), -0.385, 1e-12);
    check("the flipped cell's area", flipped.area() / cell.area(), 1, 1e-14);
    PeriodicCell again = flipped;
    check("a reduced cell is left alone", again.reduce_tilt(), 0, 0);

    std::mt19937                     gen(5);
    std::uniform_real_distribution<> u(-3, 3);
    const PeriodicBox box{true, flipped.a_x(), flipped.b_y(), flipped.origin_x(), flipped.origin_y(), flipped.b_x()};
    double worst_flip = 0, worst_box = 0, worst_wrap = 0;
    for (int k = 0; k < 2000; ++k)
      {
        // Short differences (< a quarter of the narrowest width) shifted by lattice vectors.
        const double r = 0.25 * std::min(cell.width_a(), cell.width_b()) * std::abs(u(gen)) / 3, t = u(gen);
        const double na = std::round(u(gen)), nb = std::round(u(gen));
        const double dx0 = r * std::cos(t), dy0 = r * std::sin(t);
        const double dx = dx0 + na * cell.a_x() + nb * cell.b_x(), dy = dy0 + nb * cell.b_y();
        double       ax = dx, ay = dy, bx = dx, by = dy;
        cell.minimum_image(ax, ay);
        flipped.minimum_image(bx, by);
        worst_flip = std::max(worst_flip, std::hypot(ax - dx0, ay - dy0) + std::hypot(bx - dx0, by - dy0));
        const Vector2 d = box.difference({{dx, dy}}, {{0, 0}});
        worst_box       = std::max(worst_box, std::hypot(d[0] - dx0, d[1] - dy0));
        double x = dx, y = dy, sa, sb;
        flipped.wrap(x, y);
        flipped.fractional(x - flipped.origin_x(), y - flipped.origin_y(), sa, sb);
        worst_wrap = std::max(worst_wrap, (sa < 0 || sa >= 1 || sb < 0 || sb >= 1) ? 1.0 : 0.0);
      }
    check_below("minimum image, sheared and flipped cell: |error| / L", worst_flip / L, 1e-12);
    check_below("tilted PeriodicBox difference: |error| / L", worst_box / L, 1e-12);
    check("points wrapped outside the flipped cell", worst_wrap, 0, 0);
  }

  // Discs without contact and at rest in the peculiar frame: the shear carries them affinely.
  void streaming()
  {
    std::printf("# Streaming: a dilute gas at rest in the peculiar frame under gamma_dot\n");
    const double   side = 0.1, rate = 50, dt = 1e-5;
    const unsigned n_steps = 1500; // gamma = 0.75: one flip on the way
    DiscSystem     discs;
    discs.resize(9);
    for (unsigned i = 0; i < 9; ++i)
      {
        discs.set_disc(i, 0.002, 2500);
        discs.x[i] = 0.01 + 0.03 * (i % 3) + 0.002 * i;
        discs.y[i] = 0.015 + 0.03 * (i / 3);
      }
    const std::vector<double> x0 = discs.x, y0 = discs.y;
    Domain                    domain{0, side, 0, side};
    PeriodicCell              cell = PeriodicCell::rectangle(domain);
    ContactLaw                law;
    law.normal_stiffness = 1e8;
    law.tangential_stiffness = 0.9e8;
    DemSolver solver(discs, domain, law, 0.0, dt, 0.0005);
    solver.set_periodic_cell(cell);
    solver.initialise();
    check("set_shear_rate in a periodic cell", solver.set_shear_rate(rate), 1, 0);
    for (unsigned k = 0; k < n_steps; ++k)
      solver.step(0, 0);
    const double gamma = rate * dt * n_steps;
    check("tilt b_x / b_y against gamma (mod 1, one flip)", cell.b_x() / cell.b_y() + 1, gamma, 1e-9);
    double worst = 0, v = 0;
    for (unsigned i = 0; i < 9; ++i)
      {
        double dx = discs.x[i] - (x0[i] + gamma * (y0[i] - 0.5 * side)), dy = discs.y[i] - y0[i];
        cell.minimum_image(dx, dy);
        worst = std::max(worst, std::hypot(dx, dy));
        v     = std::max(v, std::hypot(discs.vx[i], discs.vy[i]));
      }
    check_below("discs off the affine path / side", worst / side, 1e-12);
    check("peculiar speeds stay 0", v, 0, 0);
    Domain       walls{0, side, 0, side};
    DiscSystem   more = discs;
    DemSolver    walled(more, walls, law, 0.0, dt, 0.0005);
    check("set_shear_rate between walls is refused", walled.set_shear_rate(rate), 0, 0);
  }
} // namespace

int main()
{
  sheared_cell();
  streaming();

  std::printf("# 150 hard discs, mu = 0.5, jammed at 1 MPa, then sheared at I = 0.01 to gamma = 1\n");
  const std::string name = "shear.prm";
  std::ofstream(name) << "include " << SOURCE_DIR << "/../../prm/simple_shear.prm\n"
                      << "set Output directory = shear\n"
                      << "subsection Particles\n set Number of particles = 150\nend\n"
                      << "subsection Shear\n set Inertial number = 0.01\n set Snapshot strains = 0.75, 1\nend\n"
                      << "subsection Output\n set Testing = true\nend\n";
  std::string log;
  const int   code = run_softpack("run " + name, log);
  std::printf("%s", log.c_str());
  check("softpack run exits with 0", code, 0, 0);
  if (code != 0)
    return softpack_tests::report();

  const std::string summary = "shear/summary.json";
  // The stage takes round(gamma / (gamma_dot dt)) steps: gamma within half a step's strain (1e-4 here).
  check("shear strain reached", json_value(summary, "shear_strain_reached"), 1, 1e-4);
  const double mu = json_value(summary, "shear_steady_mu_eff"), mu_se = json_value(summary, "shear_steady_mu_eff_se");
  std::printf("steady mu_eff %.4f +- %.4f, phi %.4f, z %.4f, S %.4f\n", mu, mu_se, json_value(summary, "shear_steady_phi"),
              json_value(summary, "shear_steady_z"), json_value(summary, "shear_steady_coaxiality_S"));
  // mu_eff of frictional discs at I = 0.01 is about 0.3 (da Cruz et al. 2005: 0.26 + 1.1 I at
  // mu_p = 0.4); a wide band at N = 150.
  check("steady mu_eff in [0.15, 0.55]", mu, 0.35, 0.2);
  check("steady mu_eff positive by 3 s.e.", mu > 3 * mu_se, 1, 0);
  // The servo holds sigma_yy each step up to its dead band (0.5 %), but 150 sheared discs
  // fluctuate by tens of percent: the time mean over the steady half must be sigma0 within
  // 3 of its standard errors (from 10 blocks of steps).
  const double sn = json_value(summary, "shear_steady_normal_stress_over_sigma0"),
               sn_se = json_value(summary, "shear_steady_normal_stress_over_sigma0_se");
  std::printf("steady sigma_n / sigma0 %.4f +- %.4f\n", sn, sn_se);
  check_below("steady |sigma_n / sigma0 - 1| / s.e. (servo)", std::abs(sn - 1) / sn_se, 3);
  check_below("steady sigma_n s.e. / sigma0", sn_se, 0.1);

  std::vector<std::string> header;
  const auto               c = read_csv("shear/shear.csv", header);
  auto col = [&](const std::string &n) -> const std::vector<double> & {
    return c[std::find(header.begin(), header.end(), n) - header.begin()];
  };
  std::printf("shear.csv: %zu rows\n", col("shear_strain").size());
  check("shear.csv: a row every 0.01 from 0 to 1, and the last", col("shear_strain").size() >= 101, 1, 0);
  check("shear.csv: the first row at gamma = 0", col("shear_strain").front(), 0, 0);
  double tilt = 0;
  for (const double t : col("cell_tilt"))
    tilt = std::max(tilt, std::abs(t));
  check_below("largest |b_x / b_y| (flipped past 1/2 a_x/b_y)", tilt, 0.5 * 1.05);
  check("mu_eff column = tau / sigma_n", col("mu_eff").back(),
        col("shear_stress_over_sigma0").back() / col("normal_stress_over_sigma0").back(), 1e-8);

  const Snapshot s = read_snapshot("shear/shear_gamma_1.h5");
  check("the snapshot at gamma = 1 holds a sheared cell", s.cell && s.cell->b_x() != 0, 1, 0);
  check("its network's box carries the tilt", s.network.periodic.tilt == s.cell->b_x(), 1, 0);
  const std::string a = "shear/shear_gamma_1/analysis.json";
  check("  its analysis: periodic", json_value(a, "periodic"), 1, 0);
  check("  cells - faces (no wall cells, no outer face)", json_value(a, "n_cells") - json_value(a, "n_faces"), 0, 0);
  check("  V - E + F on the torus", json_value(a, "euler_characteristic_defect"), 0, 0);
  check("  the row at gamma = 1 has its n", col("mean_cell_order").back(), json_value(a, "mean_cell_order"), 1e-8);

  // export writes the tilt into box.csv; analyse --periodic box.csv reads the sheared box back
  // (at gamma = 0.75: past the flip at 0.5, b_x = 0.75 b_y - a_x, about -0.27 b_y: a_x and b_y differ).
  const Snapshot    q  = read_snapshot("shear/shear_gamma_0.75.h5");
  const std::string aq = "shear/shear_gamma_0.75/analysis.json";
  std::printf("the snapshot at gamma = 0.75: b_x / b_y = %.4f, a_x / b_y = %.4f\n", q.cell->b_x() / q.cell->b_y(),
              q.cell->a_x() / q.cell->b_y());
  check("  its tilt |b_x| / b_y > 0.2 (a sheared box for the CSV)", std::abs(q.cell->b_x() / q.cell->b_y()) > 0.2, 1, 0);
  std::string text;
  check("softpack export of the sheared snapshot exits with 0", run_softpack("export shear/shear_gamma_0.75.h5 csv", text), 0, 0);
  std::ifstream box("csv/box.csv");
  std::string   box_header;
  std::getline(box, box_header);
  check("box.csv has the column tilt", box_header == "lx,ly,x0,y0,tilt", 1, 0);
  check("softpack analyse --periodic box.csv exits with 0",
        run_softpack("analyse --particles csv/particles.csv --contacts csv/contacts.csv --periodic csv/box.csv "
                     "--no-figures -o csv",
                     text),
        0, 0);
  for (const char *key : {"n_cells", "mean_cell_order", "z", "euler_residual", "phi", "coaxiality_S"})
    check(("  CSV against snapshot: " + std::string(key)).c_str(),
          json_value("csv/analysis.json", key) - json_value(aq, key), 0, 1e-8);
  return softpack_tests::report();
}
