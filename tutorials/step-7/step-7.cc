/* ---------------------------------------------------------------------
 *
 * softpack step-7: a material law of one's own, the Gent law, plugged into
 * the soft bodies through softpack's material-law extension point and
 * compared with the built-in neo-Hookean law on the single grain.
 *
 * A program of its own, built against an installed softpack
 * (find_package(softpack), softpack_setup_target): see README.md beside it.
 *
 * Usage: step-7 PRM_FILE [OUTPUT.csv [JM ...]]
 *   PRM_FILE  a single-grain parameter file (Scene = single grain), e.g. the
 *             installed share/softpack/prm/single_grain.prm; its material law
 *             is replaced by each law of the comparison in turn
 *   OUTPUT    the curves phi(P/E) of every law (default step-7.csv)
 *   JM        the Gent laws' locking parameters J_m (default 20 5 2)
 *
 * --------------------------------------------------------------------- */

// @sect3{Include files}

// The extension point: the interface a law implements (material/material_law.h, no deal.II in
// it) and the registry of laws by name (material/material_laws.h). The single-grain scene is
// softpack's own driver of the compression (app/scenes.h); it creates its law from the registry
// by the name in the parameters, exactly as `softpack run` does. The parameters are read from a
// prm file by softpack's parser (base/parameters.h); base/input_error.h has the two exceptions a
// run throws (a bad input, a run that had to stop).
#include <softpack/app/scenes.h>
#include <softpack/base/input_error.h>
#include <softpack/base/parallel.h>
#include <softpack/base/parameters.h>
#include <softpack/material/material_law.h>
#include <softpack/material/material_laws.h>

// The law itself is written with deal.II's tensors: determinant, invert, transpose and the
// double contraction are what a hyperelastic law needs.
#include <deal.II/base/tensor.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace step7
{
  using namespace dealii;

  // @sect3{From softpack's Tensor22 to deal.II's Tensor<2,2> and back}
  //
  // The interface passes the deformation gradient as softpack::Tensor22, a std::array of four
  // doubles in row-major order {F00, F01, F10, F11}, so that material_law.h needs no deal.II.
  // Inside the law we work with deal.II's Tensor<2,2>.
  Tensor<2, 2> to_tensor(const softpack::Tensor22 &a)
  {
    Tensor<2, 2> t;
    t[0][0] = a[0], t[0][1] = a[1], t[1][0] = a[2], t[1][1] = a[3];
    return t;
  }

  softpack::Tensor22 to_array(const Tensor<2, 2> &t)
  {
    return {{t[0][0], t[0][1], t[1][0], t[1][1]}};
  }

  // @sect3{How close the law came to its limit}
  //
  // The Gent energy exists only while I1 - 3 < J_m. A law is a const object called from the
  // soft bodies' force loop, so it cannot report back through a return value; instead it keeps
  // the largest (I1 - 3)/J_m it has been evaluated at in a small shared record, which the
  // factory hands to every law it makes and main() reads after the run. The record is atomic:
  // softpack evaluates bodies in parallel (here there is one body, but a law should not assume
  // that).
  struct LockingRecord
  {
    std::atomic<double> max_fraction{0.0};

    void update(const double f)
    {
      double seen = max_fraction.load(std::memory_order_relaxed);
      while (f > seen && !max_fraction.compare_exchange_weak(seen, f, std::memory_order_relaxed))
        ;
    }
  };

  // @sect3{The Gent law}
  //
  // Gent's strain energy (Gent, Rubber Chem. Technol. 69, 59, 1996) limits the stretch of the
  // polymer chains: with I1 = tr C (in 3D) and a locking parameter J_m,
  //   W = -(G J_m / 2) ln(1 - (I1 - 3)/J_m),
  // which is neo-Hookean, (G/2)(I1 - 3), for small I1 - 3 and stiffens without bound as
  // I1 - 3 -> J_m. In plane strain C33 = 1, so I1 - 3 = tr C - 2 with the 2x2 C of the plane.
  // The compressible form used here keeps softpack's neo-Hookean law apart from the Gent term:
  //   W_full    = -(G J_m / 2) ln(1 - (tr C - 2)/J_m) - G ln J,
  //   W_reduced = (lambda / 2) (ln J)^2,
  // so that J_m -> infinity gives exactly softpack's neo-Hookean energy
  // G/2 (tr C - 2 - 2 ln J) + lambda/2 (ln J)^2. The volumetric term, the stiff one at
  // nu = 0.495, is W_reduced: the soft bodies integrate it with the reduced Gauss rule
  // (selective reduced integration), which keeps a nearly incompressible body from locking.
  //
  // The stresses are the derivatives, with d(tr C)/dF = 2F and d(ln J)/dF = F^{-T}:
  //   P_full    = G F / (1 - (tr C - 2)/J_m) - G F^{-T},
  //   P_reduced = lambda ln J F^{-T}.
  // Both vanish at F = I, and for small strains the law is linear elasticity with the same
  // lambda and G as the neo-Hookean one: the time step, the damping and the wall penalty of the
  // scene, which take lambda() and shear_modulus(), are the same for both laws.
  class GentLaw : public softpack::MaterialLaw
  {
  public:
    GentLaw(const double youngs_modulus, const double poissons_ratio, const double locking,
            std::shared_ptr<LockingRecord> record = nullptr)
      : lambda_(youngs_modulus * poissons_ratio / ((1 + poissons_ratio) * (1 - 2 * poissons_ratio)))
      , g(youngs_modulus / (2 * (1 + poissons_ratio)))
      , jm(locking)
      , record(std::move(record))
    {}

    double lambda() const override { return lambda_; }
    double shear_modulus() const override { return g; }

    double energy_full(const softpack::Tensor22 &a) const override
    {
      const Tensor<2, 2> F = to_tensor(a);
      const double       x = scalar_product(F, F) - 2; // tr C - 2 = I1 - 3
      if (!(x < jm))
        return std::numeric_limits<double>::infinity();
      // log1p keeps the energy exact for a large J_m, where x/J_m is tiny.
      return -0.5 * g * jm * std::log1p(-x / jm) - g * std::log(determinant(F));
    }

    double energy_reduced(const softpack::Tensor22 &a) const override
    {
      const double ln_j = std::log(determinant(to_tensor(a)));
      return 0.5 * lambda_ * ln_j * ln_j;
    }

    softpack::Tensor22 first_piola_kirchhoff_full(const softpack::Tensor22 &a) const override
    {
      const Tensor<2, 2> F = to_tensor(a);
      const double       x = scalar_product(F, F) - 2;
      if (record)
        record->update(x / jm);
      // Beyond the limit there is no energy: a NaN stress makes the scene stop the run with a
      // message (its energy check) rather than go on with a made-up number.
      if (!(x < jm))
        return {{std::numeric_limits<double>::quiet_NaN(), 0, 0, 0}};
      return to_array(g / (1 - x / jm) * F - g * transpose(invert(F)));
    }

    softpack::Tensor22 first_piola_kirchhoff_reduced(const softpack::Tensor22 &a) const override
    {
      const Tensor<2, 2> F = to_tensor(a);
      return to_array(lambda_ * std::log(determinant(F)) * transpose(invert(F)));
    }

  private:
    const double                   lambda_, g, jm;
    std::shared_ptr<LockingRecord> record;
  };

  // @sect3{Registering the law}
  //
  // A law is chosen by name (`Soft material/Material law` in a prm file), and the registry
  // makes it from the prm's `Soft material` subsection (law name, E, nu). J_m is not in that
  // subsection, so each J_m becomes a law of its own name, "Gent (Jm 5)", whose factory keeps
  // its J_m (and the record of how close the law came to it). Registered before a prm file is
  // read, a name is as good as a built-in one: a prm file may say
  // `set Material law = Gent (Jm 5)` (read by this program: the softpack executable has not
  // registered it), and the registry's list(), which --print-parameters prints, has it.
  std::string gent_name(const double jm)
  {
    std::ostringstream s;
    s << "Gent (Jm " << jm << ")";
    return s.str();
  }

  std::shared_ptr<LockingRecord> register_gent_law(const double jm)
  {
    auto record = std::make_shared<LockingRecord>();
    softpack::material_laws().add(gent_name(jm), [jm, record](const softpack::SoftMaterialParameters &p) {
      return std::make_unique<GentLaw>(p.youngs_modulus, p.poissons_ratio, jm, record);
    });
    return record;
  }

  // @sect3{Checking the law before using it}
  //
  // The soft bodies trust the law: the forces are -dW/dx only if P is the derivative of W, and
  // nothing in the scene would notice a wrong P (the grain would just come to rest in a wrong
  // state). So the program checks its law first, at a few deformation gradients (stretch,
  // compression, shear and rotation mixed):
  // - P(I) = 0: the reference state is stress free;
  // - P = dW/dF, part by part, against central differences of W (step h = 1e-6: the error is
  //   round-off over h plus h^2 terms, about 1e-10 relative here);
  // - for J_m = 1e6 the Gent stress is the built-in neo-Hookean one (made by the registry, as the
  //   scene makes it) up to terms of order (tr C - 2)/J_m.
  // It returns the largest relative errors; main() stops if one is above its bound.
  struct LawCheck
  {
    double stress_at_identity = 0, derivative = 0, neo_hookean_limit = 0;
  };

  LawCheck check_law(const softpack::SoftMaterialParameters &material, const double jm)
  {
    const GentLaw                 gent(material.youngs_modulus, material.poissons_ratio, jm);
    const GentLaw                 loose(material.youngs_modulus, material.poissons_ratio, 1e6);
    const auto                    neo_hookean = softpack::material_laws().create("neo-Hookean", material);
    const double                  G           = gent.shear_modulus();
    const softpack::Tensor22      identity{{1, 0, 0, 1}};
    const std::vector<softpack::Tensor22> deformations{
      {{1.1, 0.2, -0.1, 0.9}}, {{0.85, 0.0, 0.0, 1.15}}, {{0.9, 0.3, 0.0, 1.05}}, {{0.96, -0.28, 0.28, 0.96}}};

    LawCheck c;
    for (const double v : gent.first_piola_kirchhoff(identity))
      c.stress_at_identity = std::max(c.stress_at_identity, std::abs(v) / G);

    for (const auto &F : deformations)
      {
        // Central differences of each energy part, one component of F at a time.
        const softpack::Tensor22 P_full = gent.first_piola_kirchhoff_full(F),
                                 P_red  = gent.first_piola_kirchhoff_reduced(F);
        const double             h      = 1e-6;
        double                   scale  = G; // P is 0 for a rotation: errors relative to G then
        for (unsigned int k = 0; k < 4; ++k)
          scale = std::max({scale, std::abs(P_full[k]), std::abs(P_red[k])});
        for (unsigned int k = 0; k < 4; ++k)
          {
            softpack::Tensor22 plus = F, minus = F;
            plus[k] += h, minus[k] -= h;
            const double d_full = (gent.energy_full(plus) - gent.energy_full(minus)) / (2 * h);
            const double d_red  = (gent.energy_reduced(plus) - gent.energy_reduced(minus)) / (2 * h);
            c.derivative = std::max({c.derivative, std::abs(d_full - P_full[k]) / scale,
                                     std::abs(d_red - P_red[k]) / scale});
          }
        // The neo-Hookean limit, on the total stress.
        const softpack::Tensor22 P_gent = loose.first_piola_kirchhoff(F), P_nh = neo_hookean->first_piola_kirchhoff(F);
        double                   nh_scale = G;
        for (unsigned int k = 0; k < 4; ++k)
          nh_scale = std::max(nh_scale, std::abs(P_nh[k]));
        for (unsigned int k = 0; k < 4; ++k)
          c.neo_hookean_limit = std::max(c.neo_hookean_limit, std::abs(P_gent[k] - P_nh[k]) / nh_scale);
      }
    return c;
  }

  // @sect3{Running the single grain with a law by name}
  //
  // softpack::run_single_grain(p) is the scene `softpack run` starts for `Scene = single grain`:
  // one soft disc in a square of four rigid frictionless walls, the box shrunk in load steps,
  // each step brought to rest (explicit dynamics with damping), the equilibrium (P/E, phi, A/A0)
  // of each step written to single_grain.csv in the output directory. It creates the grain's
  // law with material_laws().create(p.soft_material.law, p.soft_material): setting the name is
  // all it takes to run it with another law. It prints one line at the end (P/E, phi, the area
  // ratio and the sphericity of the grain); with Output/Testing = true it prints nothing that
  // depends on the wall clock.
  struct Curve
  {
    std::string         law;
    std::vector<double> p_over_e, phi, area_ratio;
  };

  Curve run_grain(softpack::Parameters p, const std::string &law, const std::string &directory)
  {
    p.soft_material.law = law;
    p.output_directory  = directory;
    std::cout << law << ": " << std::flush;
    softpack::run_single_grain(p);

    // The curve, read back: the header "P_over_E,phi,area_ratio", then one row per equilibrium,
    // the first one the disc just touching the walls (P = 0, phi = pi/4).
    Curve         c{law, {}, {}, {}};
    std::ifstream in(directory + "/single_grain.csv");
    std::string   line;
    std::getline(in, line);
    while (std::getline(in, line))
      {
        double a, b, r;
        if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &a, &b, &r) != 3)
          throw softpack::InputError(directory + "/single_grain.csv: cannot read the row '" + line + "'");
        c.p_over_e.push_back(a), c.phi.push_back(b), c.area_ratio.push_back(r);
      }
    if (c.p_over_e.size() < 2)
      throw softpack::InputError(directory + "/single_grain.csv: no equilibrium states");
    return c;
  }

  // @sect3{Comparing the curves}
  //
  // Each law reaches its own sequence of equilibria: the scene chooses each load step's strain
  // from the secant stiffness of the last one, so the recorded pressures differ from law to law.
  // To compare at equal pressure, each curve is interpolated linearly in P/E (P rises
  // monotonically along the curve).
  double interpolate(const std::vector<double> &x, const std::vector<double> &y, const double at)
  {
    const auto   it = std::upper_bound(x.begin(), x.end(), at);
    const size_t k  = std::clamp<size_t>(it - x.begin(), 1, x.size() - 1);
    const double t  = (at - x[k - 1]) / (x[k] - x[k - 1]);
    return y[k - 1] + t * (y[k] - y[k - 1]);
  }
} // namespace step7

// @sect3{The main function}
int main(int argc, char **argv)
{
  using namespace step7;
  if (argc < 2)
    {
      std::fprintf(stderr, "usage: step-7 PRM_FILE [OUTPUT.csv [JM ...]]\n");
      return 2;
    }
  const std::string   prm_file = argv[1], output = argc > 2 ? argv[2] : "step-7.csv";
  std::vector<double> locking;
  for (int i = 3; i < argc; ++i)
    locking.push_back(std::stod(argv[i]));
  if (locking.empty())
    locking = {20, 5, 2};

  try
    {
      // The laws are registered first, before the prm file is read, as for any program that
      // adds to an extension point. Gent with J_m = 1e6 is the check on the grain: it must
      // reproduce the neo-Hookean curve.
      std::vector<std::shared_ptr<LockingRecord>> records;
      for (const double jm : locking)
        records.push_back(register_gent_law(jm));
      const double loose_jm = 1e6;
      register_gent_law(loose_jm);
      std::cout << "material laws: " << softpack::material_laws().list() << "\n";

      softpack::Parameters p = softpack::Parameters::read(prm_file);
      if (p.scene != "single grain" || p.single_grain.walls != "four walls")
        throw softpack::InputError(prm_file + ": step-7 needs Scene = single grain with Walls = four walls");
      if (p.soft_bodies.solver != "explicit")
        throw softpack::InputError(prm_file + ": the implicit solver has the neo-Hookean tangent only; "
                                              "step-7 needs Soft bodies/Solver = explicit");
      p.output.testing = true; // no wall-clock times in the output
      softpack::parallel::set_thread_limit(p.n_threads);
      std::printf("single grain: E = %g Pa, nu = %g, %u refinements of degree %u, %u load steps to P/E = %g\n",
                  p.soft_material.youngs_modulus, p.soft_material.poissons_ratio, p.soft_bodies.refinements,
                  p.soft_bodies.degree, p.single_grain.n_load_steps, p.single_grain.final_pressure_over_e);

      // The law checks, for every J_m of the comparison.
      bool ok = true;
      std::printf("checks of the Gent law (relative errors):\n");
      std::printf("  %-8s %-12s %-12s\n", "J_m", "|P(I)|/G", "|P - dW/dF|");
      double neo_hookean_limit = 0;
      for (const double jm : locking)
        {
          const LawCheck c = check_law(p.soft_material, jm);
          std::printf("  %-8g %-12.1e %-12.1e\n", jm, c.stress_at_identity, c.derivative);
          ok = ok && c.stress_at_identity < 1e-12 && c.derivative < 1e-6;
          neo_hookean_limit = c.neo_hookean_limit; // the same J_m = 1e6 law each time
        }
      std::printf("  J_m = 1e6 against the built-in neo-Hookean: %.1e (bound 1e-5)\n", neo_hookean_limit);
      ok = ok && neo_hookean_limit < 1e-5;
      if (!ok)
        {
          std::printf("the Gent law fails its checks: not run on the grain\n");
          return 1;
        }

      // The runs: the built-in law (batched kernel), the check, and the Gent laws (both through
      // the soft bodies' generic path, one virtual call per quadrature point).
      std::vector<Curve> curves;
      curves.push_back(run_grain(p, "neo-Hookean", "step-7-runs/neo-Hookean"));
      const Curve loose = run_grain(p, gent_name(loose_jm), "step-7-runs/Gent-Jm-1e6");
      for (const double jm : locking)
        {
          std::ostringstream dir;
          dir << "step-7-runs/Gent-Jm-" << jm;
          curves.push_back(run_grain(p, gent_name(jm), dir.str()));
        }

      // The check on the grain: Gent with J_m = 1e6 against neo-Hookean, at neo-Hookean's
      // equilibria. Where they part by more than 1e-4 in phi (if they do) is printed too.
      const Curve &nh        = curves[0];
      double       max_diff  = 0, parted_at = -1;
      const double top_loose = std::min(nh.p_over_e.back(), loose.p_over_e.back());
      for (size_t k = 0; k < nh.p_over_e.size() && nh.p_over_e[k] <= top_loose; ++k)
        {
          const double d = std::abs(interpolate(loose.p_over_e, loose.phi, nh.p_over_e[k]) - nh.phi[k]);
          max_diff       = std::max(max_diff, d);
          if (d >= 1e-4 && parted_at < 0)
            parted_at = nh.p_over_e[k];
        }
      std::printf("Gent (J_m = 1e6) against neo-Hookean on the grain: max |delta phi| %.1e (%s 1e-4)", max_diff,
                  max_diff < 1e-4 ? "below" : "ABOVE");
      if (parted_at >= 0)
        std::printf(", from P/E = %.4f on", parted_at);
      std::printf("\n");
      ok = max_diff < 1e-4;

      // The table: phi at ten pressures up to the lowest final pressure of the runs, then the
      // area ratio at the end and how close each Gent law came to its limit.
      double top = nh.p_over_e.back();
      for (const Curve &c : curves)
        top = std::min(top, c.p_over_e.back());
      std::printf("phi at equal pressure:\n  %-8s", "P/E");
      for (const Curve &c : curves)
        std::printf(" %-15s", c.law.c_str());
      std::printf("\n");
      for (unsigned int k = 1; k <= 10; ++k)
        {
          const double at = top * k / 10;
          std::printf("  %-8.4f", at);
          for (const Curve &c : curves)
            std::printf(" %-15.5f", interpolate(c.p_over_e, c.phi, at));
          std::printf("\n");
        }
      std::printf("at P/E = %.4f:\n", top);
      for (size_t i = 0; i < curves.size(); ++i)
        {
          const Curve &c = curves[i];
          std::printf("  %-15s phi %.5f  area ratio %.5f", c.law.c_str(), interpolate(c.p_over_e, c.phi, top),
                      interpolate(c.p_over_e, c.area_ratio, top));
          if (i > 0)
            std::printf("  phi - phi(neo-Hookean) %+.5f  largest (I1-3)/J_m %.4f", interpolate(c.p_over_e, c.phi, top) -
                                                                                        interpolate(nh.p_over_e, nh.phi, top),
                        records[i - 1]->max_fraction.load());
          std::printf("\n");
        }

      // All equilibria of every law (the check's J_m = 1e6 too), for plot.py.
      std::ofstream csv(output);
      csv << "law,P_over_E,phi,area_ratio\n";
      csv.precision(10);
      curves.push_back(loose);
      for (const Curve &c : curves)
        for (size_t k = 0; k < c.p_over_e.size(); ++k)
          csv << c.law << "," << c.p_over_e[k] << "," << c.phi[k] << "," << c.area_ratio[k] << "\n";
      std::printf("wrote %s\n", output.c_str());
      return ok ? 0 : 1;
    }
  catch (const std::exception &e)
    {
      // softpack::InputError (a bad prm file) and softpack::RunAborted (a load step that did not
      // come to rest, an inverted element, an unstable step) both say what happened in one line.
      std::cout << std::flush;
      std::fprintf(stderr, "step-7: %s\n", e.what());
      return 1;
    }
}
