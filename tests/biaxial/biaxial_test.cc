// The biaxial test between four walls (Compression/Loading protocol = biaxial compression).
// First the side walls' servo alone on a linear packing driven by a steady disturbance: the
// plain servo lags by D/g, the integrating one settles at σ₀. Then `softpack run` of 100 hard
// discs, mu = 0.5, twice from the same gas: once under `isotropic compression`, once under
// `biaxial compression` (I = 0.001 to eps_yy = 0.1). Stage 1 of the biaxial run must end in the
// isotropic run's final state, bit for bit; in stage 2 the side walls hold sigma_xx = sigma0 (its
// mean within the servo's dead band), the axial strain reaches its target, q/p is positive, and
// biaxial.csv's columns agree with one another and with the walls of final.h5. Last a small
// mixture, loaded the same way.
#include <softpack/dynamics/integrating_servo.h>
#include <softpack/io/snapshot.h>

#include "../checks.h"
#include "../softpack_process.h"

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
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
  // A wall of affine stiffness K whose stress a steady loading raises by D each step:
  // σ' = σ + K ε̇ Δt + D (compression positive).
  void servo_alone()
  {
    std::printf("# The side walls' servo on a linear packing under a steady disturbance\n");
    const double sigma0 = 1e6, k = 1e10, dt = 1e-7, d = 0.2 * sigma0, gain = 0.05;
    const StressServo plain{sigma0, 1e3, gain, 0.005};
    IntegratingServo  integrating{plain};
    double            s_plain = sigma0, s_int = sigma0, worst_late = 0;
    for (int n = 0; n < 2000; ++n)
      {
        s_plain += k * plain.strain_rate(s_plain, k, dt) * dt + d;
        s_int += k * integrating.strain_rate(s_int, k, dt) * dt + d;
        if (n >= 1000)
          worst_late = std::max(worst_late, std::abs(s_int / sigma0 - 1));
      }
    // The plain servo's lag: e' = (1 - g) e - D settles at e = -D/g (here 4 sigma0).
    check("plain servo: sigma / sigma0 - 1 (the lag D/g)", s_plain / sigma0 - 1, d / gain / sigma0, 1e-6);
    check_below("integrating servo, steps 1000-2000: |sigma / sigma0 - 1| (dead band 0.005)", worst_late, 0.005);
    check("its learned rate cancels the disturbance: -D / (K dt)", integrating.learned_rate, -d / (k * dt), 1e-4 * d / (k * dt));
  }
} // namespace

int main()
{
  servo_alone();

  std::printf("# 100 hard discs, mu = 0.5, jammed at 1 MPa, then loaded axially at I = 0.001 to eps_yy = 0.1\n");
  auto prm = [](const std::string &name, const std::string &protocol) {
    std::ofstream(name + ".prm") << "include " << SOURCE_DIR << "/../../prm/biaxial_test.prm\n"
                                 << "set Output directory = " << name << "\n"
                                 << "subsection Particles\n set Number of particles = 100\n set Soft fraction = 0\nend\n"
                                 << "subsection Compression\n set Loading protocol = " << protocol << "\nend\n"
                                 << "subsection Biaxial\n set Inertial number = 0.001\n set Snapshot strains = 0.05\nend\n"
                                 << "subsection Analysis\n set Cell analysis = false\nend\n"
                                 << "subsection Output\n set Testing = true\nend\n";
    return name + ".prm";
  };
  std::string log;
  check("softpack run (isotropic compression) exits with 0", run_softpack("run " + prm("iso", "isotropic compression"), log), 0, 0);
  const int code = run_softpack("run " + prm("biaxial", "biaxial compression"), log);
  std::printf("%s", log.c_str());
  check("softpack run (biaxial compression) exits with 0", code, 0, 0);
  if (code != 0)
    return softpack_tests::report();

  // Stage 1 is the built-in protocol itself: the same steps from the same gas.
  const Snapshot iso = read_snapshot("iso/final.h5"), start = read_snapshot("biaxial/biaxial_eps_0.h5");
  check("stage 1 ends at the isotropic run's step", double(start.step), double(iso.step), 0);
  check("  and time", start.time, iso.time, 0);
  bool same = start.discs.size() == iso.discs.size();
  for (std::size_t i = 0; same && i < iso.discs.size(); ++i)
    same = start.discs.x[i] == iso.discs.x[i] && start.discs.y[i] == iso.discs.y[i] &&
           start.discs.vx[i] == iso.discs.vx[i] && start.discs.vy[i] == iso.discs.vy[i] &&
           start.discs.omega[i] == iso.discs.omega[i] && start.discs.radius[i] == iso.discs.radius[i];
  check("  the discs' positions, velocities, spins, radii: the same bits", same, 1, 0);
  check("  the walls: the same bits", start.domain.x_min == iso.domain.x_min && start.domain.x_max == iso.domain.x_max &&
                                        start.domain.y_min == iso.domain.y_min && start.domain.y_max == iso.domain.y_max,
        1, 0);
  check("  the loaded springs: the same", start.history == iso.history && start.history_first == iso.history_first, 1, 0);
  check("the isotropic run jammed", json_value("iso/summary.json", "jammed"), 1, 0);

  std::vector<std::string> header;
  const auto               c = read_csv("biaxial/biaxial.csv", header);
  auto col = [&](const std::string &n) -> const std::vector<double> & {
    return c[std::find(header.begin(), header.end(), n) - header.begin()];
  };
  const auto &e_yy = col("axial_strain"), &e_xx = col("lateral_strain"), &e_v = col("volumetric_strain");
  const auto &sxx = col("stress_xx_over_sigma0"), &syy = col("stress_yy_over_sigma0"), &qp = col("q_over_p");
  std::printf("biaxial.csv: %zu rows\n", e_yy.size());
  check("the first row: the jammed state (eps_yy = 0)", e_yy.front(), 0, 0);
  check("  its phi is the isotropic run's", col("phi").front(), json_value("iso/summary.json", "phi"), 1e-9);
  check("  its z is the isotropic run's", col("z").front(), json_value("iso/summary.json", "z"), 1e-9);
  check("a row every 0.001 of eps_yy and the last", e_yy.size() >= 101, 1, 0);

  // The axial strain: the run stops at the first step past the target (one step: I dt / (D sqrt(rho/sigma0)) < 1e-5).
  const std::string summary = "biaxial/summary.json";
  check("axial strain reached", json_value(summary, "biaxial_axial_strain_reached"), 0.1, 1e-5);
  const Snapshot end = read_snapshot("biaxial/final.h5");
  check("final.h5: H / H0 = 1 - eps_yy", end.domain.height() / start.domain.height(), 1 - e_yy.back(), 1e-9);
  check("final.h5: W / W0 = 1 - eps_xx", end.domain.width() / start.domain.width(), 1 - e_xx.back(), 1e-9);
  check("eps_v = 1 - (1 - eps_xx)(1 - eps_yy)", e_v.back(), 1 - (1 - e_xx.back()) * (1 - e_yy.back()), 1e-9);
  // Hard discs: their area is constant, so phi (1 - eps_v) stays phi0 (up to the overlaps' change).
  check("phi (1 - eps_v) = phi0", col("phi").back() * (1 - e_v.back()), col("phi").front(), 2e-4);

  // The side walls: sigma_xx = sigma0 on average over the loading within the servo's dead band
  // (half the Stress tolerance, 0.005), each row (the mean of its steps) within 10 %.
  const double m = json_value(summary, "biaxial_mean_stress_xx_over_sigma0"),
               m_se = json_value(summary, "biaxial_mean_stress_xx_over_sigma0_se");
  std::printf("mean sigma_xx / sigma0 over the loading %.5f +- %.5f\n", m, m_se);
  check_below("|mean sigma_xx / sigma0 - 1| (the dead band: 0.005)", std::abs(m - 1), 0.005);
  double worst = 0;
  for (std::size_t k = 1; k < sxx.size(); ++k)
    worst = std::max(worst, std::abs(sxx[k] - 1));
  check_below("largest |sigma_xx / sigma0 - 1| of a row", worst, 0.1);

  // Axial loading: sigma_yy > sigma_xx, the mobilised friction q/p positive.
  const double peak = json_value(summary, "biaxial_peak_q_over_p"), steady = json_value(summary, "biaxial_steady_q_over_p"),
               steady_se = json_value(summary, "biaxial_steady_q_over_p_se");
  std::printf("peak q/p %.4f at eps_yy %.4f, steady q/p %.4f +- %.4f, sin psi %.4f, max contraction %.5f at %.4f\n", peak,
              json_value(summary, "biaxial_peak_axial_strain"), steady, steady_se,
              json_value(summary, "biaxial_steady_sin_dilatancy_angle"), json_value(summary, "biaxial_max_contraction"),
              json_value(summary, "biaxial_max_contraction_axial_strain"));
  check("peak q/p = the largest row's", peak, *std::max_element(qp.begin() + 1, qp.end()), 1e-9);
  // Frictional discs (mu = 0.5): sin phi of order 0.2-0.5; wide at N = 100.
  check("peak q/p in [0.15, 0.75]", peak, 0.45, 0.3);
  check("steady q/p positive by 3 s.e.", steady > 3 * steady_se, 1, 0);
  std::size_t loaded = 0;
  for (std::size_t k = 1; k < qp.size(); ++k)
    loaded += syy[k] > sxx[k];
  check("rows with sigma_yy > sigma_xx (of all after the first)", double(loaded) / (qp.size() - 1), 1, 0.05);
  check("q/p column = (syy - sxx) / (syy + sxx)", qp.back(), (syy.back() - sxx.back()) / (syy.back() + sxx.back()), 1e-8);

  const Snapshot half = read_snapshot("biaxial/biaxial_eps_0.05.h5");
  check("the snapshot at eps_yy = 0.05: H / H0", half.domain.height() / start.domain.height(), 0.95, 1e-5);
  check("summary: jammed keeps SPEC §2's meaning (a loaded state is not)", json_value(summary, "jammed"), 0, 0);

  // A mixture is loaded the same way: 30 bodies, 9 soft, at the prm's quasi-static I = 0.001 to
  // eps_yy = 0.02. (At I = 0.01 the side walls of so small a mixture lag: mean sigma_xx/sigma0
  // 1.051 ± 0.010 measured with the packing default's bodies and faces; the user guide says so.)
  std::printf("# 30 bodies, 9 of them soft, jammed at 1 MPa, then loaded axially at I = 0.001 to eps_yy = 0.02\n");
  std::ofstream("mixture.prm") << "include " << SOURCE_DIR << "/../../prm/biaxial_test.prm\n"
                               << "set Output directory = mixture\n"
                               << "subsection Particles\n set Number of particles = 30\n set Soft fraction = 0.3\nend\n"
                               << "subsection Biaxial\n set Inertial number = 0.001\n set Axial strain = 0.02\n"
                               << " set Snapshot strains =\nend\n"
                               << "subsection Analysis\n set Cell analysis = false\nend\n"
                               << "subsection Output\n set Testing = true\nend\n";
  const int mixed = run_softpack("run mixture.prm", log);
  std::printf("%s", log.c_str());
  check("softpack run (a mixture) exits with 0", mixed, 0, 0);
  if (mixed != 0)
    return softpack_tests::report();
  const std::string ms = "mixture/summary.json";
  check("  soft bodies in it", json_value(ms, "n_soft"), 9, 0);
  check("  axial strain reached", json_value(ms, "biaxial_axial_strain_reached"), 0.02, 1e-5);
  const double mm = json_value(ms, "biaxial_mean_stress_xx_over_sigma0");
  std::printf("  mean sigma_xx / sigma0 over the loading %.4f +- %.4f, peak q/p %.4f\n", mm,
              json_value(ms, "biaxial_mean_stress_xx_over_sigma0_se"), json_value(ms, "biaxial_peak_q_over_p"));
  check_below("  |mean sigma_xx / sigma0 - 1|", std::abs(mm - 1), 0.05);
  check("  steady q/p positive", json_value(ms, "biaxial_steady_q_over_p") > 0, 1, 0);
  const auto mc = read_csv("mixture/biaxial.csv", header);
  const auto o  = std::find(header.begin(), header.end(), "mean_sphericity");
  check("  biaxial.csv has the column mean_sphericity", o != header.end(), 1, 0);
  if (o != header.end())
    check("  the last row's mean sphericity: final.h5's (summary.json)", mc[o - header.begin()].back(),
          json_value(ms, "mean_sphericity"), 1e-9);
  return softpack_tests::report();
}
