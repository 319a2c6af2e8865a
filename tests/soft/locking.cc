// Volumetric locking at ν = 0.495: one grain compressed to P/E = 0.2 by four walls, at 337 nodes
// (implicit solves: locking belongs to the discretisation, not to the time integration).
// Plain bilinear elements with full integration are too stiff (a lower φ at the same P); the
// same elements with selective reduced integration, and the quadratic elements, are not.
#include <softpack/app/commands.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace
{
  double phi_of(const std::string &name, const int degree, const int refinements, const char *integration)
  {
    const std::string prm = name + ".prm";
    std::ofstream(prm) << "include " << SOURCE_DIR << "/../../prm/single_grain.prm\n"
                       << "set Output directory = " << name << "\n"
                       << "subsection Soft bodies\n set Solver = implicit\n set Refinements = " << refinements
                       << "\n set Element degree = " << degree << "\n set Integration = " << integration << "\nend\n"
                       << "subsection Single grain\n set Final pressure over E = 0.2\n set Number of load steps = 10\nend\n"
                       << "subsection Output\n set Testing = true\nend\n";
    softpack::run_command(prm);
    // φ of the last equilibrium, interpolated to P/E = 0.2 from the last two rows.
    std::ifstream in(name + "/single_grain.csv");
    std::string   line;
    std::getline(in, line);
    double p0 = 0, f0 = 0, p1 = 0, f1 = 0, a;
    char   c;
    while (in >> p1 >> c >> f1 >> c >> a)
      if (p1 < 0.2)
        p0 = p1, f0 = f1;
      else
        break;
    return f0 + (f1 - f0) * (0.2 - p0) / (p1 - p0);
  }
} // namespace

int main()
{
  const double reference = phi_of("q2_sri_fine", 2, 3, "selective reduced"); // 1313 nodes
  const double q1_full   = phi_of("q1_full", 1, 3, "full");
  const double q1_sri    = phi_of("q1_sri", 1, 3, "selective reduced");
  const double q2_sri    = phi_of("q2_sri", 2, 2, "selective reduced");
  std::printf("phi at P/E = 0.2: reference (Q2, 1313 nodes) %.5f\n", reference);
  std::printf("  Q1 full integration,      337 nodes: %.5f  (error %+.5f)\n", q1_full, q1_full - reference);
  std::printf("  Q1 selective reduced,     337 nodes: %.5f  (error %+.5f)\n", q1_sri, q1_sri - reference);
  std::printf("  Q2 selective reduced,     337 nodes: %.5f  (error %+.5f)\n", q2_sri, q2_sri - reference);
  // Locking shows as a stiff error, φ too low, much larger than the discretisation error of the
  // same mesh without locking; the quadratic elements converge (a few 1e-3 at 337 nodes, the
  // difference between 337 and 1313 nodes measured in doc/validation.md).
  int failed = 0;
  failed += !(q1_full - reference < -2 * std::abs(q1_sri - reference));
  failed += !(std::abs(q2_sri - reference) < 3e-3);
  std::printf("%s\n", failed ? "SOME CHECKS FAILED" : "Q1 with full integration locks; the selective reduced elements do not");
  return failed;
}
