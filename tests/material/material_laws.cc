// The soft material laws by name (Soft material/Material law) against their closed forms: a
// homogeneous body under a uniform deformation F (uniaxial and equibiaxial stretch in plane
// strain, simple shear) has P(F) everywhere, and the FE internal forces give it back through
// the virial P_iJ = −(1/A) Σ_a f_a,i X_a,J (isoparametric elements reproduce X exactly, so this
// holds to round-off on the curved mesh, with the full and with the selective reduced rule).
// The closed forms are written here, apart from the laws' code. Then the generic path against
// the batched neo-Hookean kernel, forces as the gradient of the energy, threads, and the
// registry's answer to an unknown name.
#include <softpack/base/input_error.h>
#include <softpack/base/parallel.h>
#include <softpack/material/material_laws.h>
#include <softpack/material/neo_hookean_law.h>
#include <softpack/soft/soft_bodies.h>
#include <softpack/soft/soft_body_template.h>

#include "../checks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

using namespace softpack;
using softpack_tests::check;

namespace
{
  using M = std::array<double, 4>; // row-major 2×2

  // The example of doc/extending-material-laws.md: W = G/2 (tr C − 2 − 2 ln J) + λ/2 (J − 1)².
  class VolumeSquareLaw : public MaterialLaw
  {
  public:
    VolumeSquareLaw(double E, double nu)
      : l(E * nu / ((1 + nu) * (1 - 2 * nu)))
      , g(E / (2 * (1 + nu)))
    {}
    double lambda() const override { return l; }
    double shear_modulus() const override { return g; }
    double energy_full(const Tensor22 &F) const override
    {
      return 0.5 * g * (F[0] * F[0] + F[1] * F[1] + F[2] * F[2] + F[3] * F[3] - 2 - 2 * std::log(det(F)));
    }
    double energy_reduced(const Tensor22 &F) const override { return 0.5 * l * (det(F) - 1) * (det(F) - 1); }
    Tensor22 first_piola_kirchhoff_full(const Tensor22 &F) const override
    {
      const double J = det(F); // G (F − F⁻ᵀ)
      return {{g * (F[0] - F[3] / J), g * (F[1] + F[2] / J), g * (F[2] + F[1] / J), g * (F[3] - F[0] / J)}};
    }
    Tensor22 first_piola_kirchhoff_reduced(const Tensor22 &F) const override
    {
      const double s = l * (det(F) - 1); // λ (J − 1) cof F, ∂J/∂F = cof F = J F⁻ᵀ
      return {{s * F[3], -s * F[2], -s * F[1], s * F[0]}};
    }

  private:
    static double det(const Tensor22 &F) { return F[0] * F[3] - F[1] * F[2]; }
    double        l, g;
  };

  double det(const M &F) { return F[0] * F[3] - F[1] * F[2]; }

  // Neo-Hookean: P = G F + (λ ln J − G) F⁻ᵀ.
  M neo_hookean_p(const M &F, const double lambda, const double G)
  {
    const double J = det(F), a = lambda * std::log(J) - G;
    const M      i{F[3] / J, -F[2] / J, -F[1] / J, F[0] / J};
    return {G * F[0] + a * i[0], G * F[1] + a * i[1], G * F[2] + a * i[2], G * F[3] + a * i[3]};
  }

  // Saint Venant–Kirchhoff: P = F (λ tr E I + 2 G E), E = (FᵀF − I)/2.
  M saint_venant_kirchhoff_p(const M &F, const double lambda, const double G)
  {
    const double e00 = 0.5 * (F[0] * F[0] + F[2] * F[2] - 1), e01 = 0.5 * (F[0] * F[1] + F[2] * F[3]),
                 e11 = 0.5 * (F[1] * F[1] + F[3] * F[3] - 1);
    const double s00 = lambda * (e00 + e11) + 2 * G * e00, s01 = 2 * G * e01, s11 = lambda * (e00 + e11) + 2 * G * e11;
    return {F[0] * s00 + F[1] * s01, F[0] * s01 + F[1] * s11, F[2] * s00 + F[3] * s01, F[2] * s01 + F[3] * s11};
  }

  struct State
  {
    const char *name;
    M           F;
  };

  // P from the FE forces of one body of radius r at (cx, cy) deformed by F about its centre.
  M virial_stress(const SoftBodyTemplate &t, const std::shared_ptr<const MaterialLaw> &law, const bool selective,
                  const M &F)
  {
    const double cx = 0.3, cy = -0.2, r = 2e-3;
    SoftBodies   bodies(t, law, 1000, selective);
    bodies.add_body(cx, cy, r);
    for (std::size_t k = 0; k < bodies.n_nodes(); ++k)
      {
        const double X = bodies.x[k] - cx, Y = bodies.y[k] - cy;
        bodies.x[k] = cx + F[0] * X + F[1] * Y;
        bodies.y[k] = cy + F[2] * X + F[3] * Y;
      }
    std::vector<double> fx, fy;
    std::size_t         worst;
    bodies.internal_forces(fx, fy, worst);
    double area = 0;
    for (const double w : t.full.weight)
      area += w * r * r;
    M P{0, 0, 0, 0};
    for (std::size_t k = 0; k < bodies.n_nodes(); ++k)
      {
        const double X = r * t.reference_x[k], Y = r * t.reference_y[k];
        P[0] -= fx[k] * X / area, P[1] -= fx[k] * Y / area, P[2] -= fy[k] * X / area, P[3] -= fy[k] * Y / area;
      }
    return P;
  }

  // Bodies deformed by a random affine map plus noise, as tests/soft/soft_body_template.cc.
  SoftBodies deformed(const SoftBodyTemplate &t, const std::shared_ptr<const MaterialLaw> &law, const bool selective,
                      const std::size_t n)
  {
    SoftBodies                             bodies(t, law, 1000, selective);
    std::mt19937                           rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t b = 0; b < n; ++b)
      {
        const double r = 1e-3 * (1 + 0.3 * u(rng)), ox = 0.01 * b, oy = r * u(rng);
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
} // namespace

int main()
{
  std::printf("# Registered material laws: %s\n", material_laws().list().c_str());

  const std::array<State, 5> states{{{"uniaxial a = 1.2", {1.2, 0, 0, 1}},
                                     {"uniaxial a = 0.85", {0.85, 0, 0, 1}},
                                     {"equibiaxial s = 1.1", {1.1, 0, 0, 1.1}},
                                     {"equibiaxial s = 0.9", {0.9, 0, 0, 0.9}},
                                     {"simple shear g = 0.2", {1, 0.2, 0, 1}}}};
  const SoftBodyTemplate     q2(1, 2);
  std::printf("# Uniform states on the Q2 disc (%zu nodes): max |P_fe - P| / max |P|\n", q2.n_nodes());
  for (const std::string name : {"neo-Hookean", "Saint Venant-Kirchhoff"})
    for (const double nu : {0.3, 0.495})
      {
        SoftMaterialParameters mp;
        mp.law            = name;
        mp.youngs_modulus = 5e6;
        mp.poissons_ratio = nu;
        const std::shared_ptr<const MaterialLaw> law = material_laws().create(name, mp);
        const double G = 5e6 / (2 * (1 + nu)), lambda = 5e6 * nu / ((1 + nu) * (1 - 2 * nu));
        for (const bool selective : {false, true})
          for (const auto &s : states)
            {
              const M P_fe = virial_stress(q2, law, selective, s.F);
              const M P    = name == "neo-Hookean" ? neo_hookean_p(s.F, lambda, G) : saint_venant_kirchhoff_p(s.F, lambda, G);
              double  err = 0, scale = 0;
              for (unsigned int c = 0; c < 4; ++c)
                err = std::max(err, std::abs(P_fe[c] - P[c])), scale = std::max(scale, std::abs(P[c]));
              char what[128];
              std::snprintf(what, sizeof what, "%s nu %.3f %s, %s", name == "neo-Hookean" ? "NH" : "SVK", nu,
                            selective ? "selective" : "full", s.name);
              check(what, err / scale, 0, 1e-10);
            }
      }

  std::printf("# The closed forms themselves (nu = 0.3): P11/G, P22/G of the FE body\n");
  {
    const double nu = 0.3, G = 5e6 / (2 * (1 + nu)), lambda = 5e6 * nu / ((1 + nu) * (1 - 2 * nu));
    SoftMaterialParameters mp;
    mp.poissons_ratio = nu;
    const std::shared_ptr<const MaterialLaw> svk = material_laws().create("Saint Venant-Kirchhoff", mp);
    // Uniaxial plane strain a: P11 = a (λ + 2G)(a² − 1)/2, P22 = λ (a² − 1)/2.
    const double a  = 1.2;
    const M      Pu = virial_stress(q2, svk, true, {a, 0, 0, 1});
    check("SVK uniaxial a = 1.2: P11/G", Pu[0] / G, a * (lambda + 2 * G) * (a * a - 1) / 2 / G, 1e-9);
    check("SVK uniaxial a = 1.2: P22/G", Pu[3] / G, lambda * (a * a - 1) / 2 / G, 1e-9);
    // Equibiaxial s: P11 = P22 = s (λ + G)(s² − 1).
    const double s  = 0.9;
    const M      Pe = virial_stress(q2, svk, true, {s, 0, 0, s});
    check("SVK equibiaxial s = 0.9: P11/G", Pe[0] / G, s * (lambda + G) * (s * s - 1) / G, 1e-9);
    check("SVK equibiaxial s = 0.9: P22/G", Pe[3] / G, s * (lambda + G) * (s * s - 1) / G, 1e-9);
    // Neo-Hookean uniaxial: P11 = G a + (λ ln a − G)/a, P22 = λ ln a.
    const std::shared_ptr<const MaterialLaw> nh = material_laws().create("neo-Hookean", mp);
    const M                                  Pn = virial_stress(q2, nh, true, {a, 0, 0, 1});
    check("NH uniaxial a = 1.2: P11/G", Pn[0] / G, (G * a + (lambda * std::log(a) - G) / a) / G, 1e-9);
    check("NH uniaxial a = 1.2: P22/G", Pn[3] / G, lambda * std::log(a) / G, 1e-9);
    // SVK softens in compression below a = 1/√3: P11(0.5) is less compressive than P11(0.6).
    const M P5 = virial_stress(q2, svk, false, {0.5, 0, 0, 1}), P6 = virial_stress(q2, svk, false, {0.6, 0, 0, 1});
    check("SVK softening: P11(a=0.5) > P11(a=0.6)", P5[0] > P6[0], 1, 0);
  }

  std::printf("# Generic path (one virtual call per point) against the batched neo-Hookean kernel\n");
  for (const bool selective : {false, true})
    {
      const auto              nh = std::make_shared<const NeoHookeanLaw>(NeoHookean(5e6, 0.45));
      const SoftBodies        bodies = deformed(q2, nh, selective, 11);
      std::vector<double>     bx, by, gx, gy;
      std::size_t             wb, wg;
      const double            jb = bodies.internal_forces(bx, by, wb), jg = bodies.internal_forces_generic(gx, gy, wg);
      double                  diff = 0, scale = 0;
      for (std::size_t k = 0; k < bx.size(); ++k)
        diff = std::max({diff, std::abs(bx[k] - gx[k]), std::abs(by[k] - gy[k])}),
        scale = std::max({scale, std::abs(bx[k]), std::abs(by[k])});
      check(selective ? "selective: max |f_generic - f_batched| / max |f|" : "full: max |f_generic - f_batched| / max |f|",
            diff / scale, 0, 1e-12);
      check("  same smallest J", std::abs(jb - jg), 0, 1e-14);
      check("  same body of the smallest J", double(wb) - double(wg), 0, 0);
    }

  std::printf("# Saint Venant-Kirchhoff: the forces are minus the gradient of the discrete energy\n");
  for (const bool selective : {false, true})
    {
      SoftMaterialParameters mp;
      mp.poissons_ratio = 0.45;
      const std::shared_ptr<const MaterialLaw> svk = material_laws().create("Saint Venant-Kirchhoff", mp);
      SoftBodies                               bodies = deformed(q2, svk, selective, 2);
      std::vector<double>                      fx, fy, vx(bodies.n_nodes()), vy(bodies.n_nodes());
      std::size_t                              worst;
      bodies.internal_forces(fx, fy, worst);
      std::mt19937                           rng(5);
      std::uniform_real_distribution<double> u(-1, 1);
      double                                 power = 0;
      for (std::size_t k = 0; k < bodies.n_nodes(); ++k)
        vx[k] = u(rng), vy[k] = u(rng), power += fx[k] * vx[k] + fy[k] * vy[k];
      const double h = 1e-9;
      auto         energy_at = [&](const double s) {
        SoftBodies moved = bodies;
        for (std::size_t k = 0; k < moved.n_nodes(); ++k)
          moved.x[k] += s * h * vx[k], moved.y[k] += s * h * vy[k];
        return moved.strain_energy();
      };
      const double dW = (energy_at(1) - energy_at(-1)) / (2 * h);
      check(selective ? "selective: -f.v / (dW/ds)" : "full: -f.v / (dW/ds)", -power / dW, 1, 1e-6);
    }

  std::printf("# The generic path gives the same bits on 1 and 2 threads\n");
  {
    SoftMaterialParameters mp;
    const std::shared_ptr<const MaterialLaw> svk = material_laws().create("Saint Venant-Kirchhoff", mp);
    const SoftBodies                         bodies = deformed(q2, svk, true, 9);
    std::vector<double>                      ax, ay, bx, by;
    std::size_t                              w;
    parallel::set_thread_limit(1);
    bodies.internal_forces(ax, ay, w);
    parallel::set_thread_limit(2);
    bodies.internal_forces(bx, by, w);
    check("forces on 1 and 2 threads identical", ax == bx && ay == by, 1, 0);
  }

  std::printf("# A law of one's own, registered by name (doc/extending-material-laws.md's example)\n");
  {
    material_laws().add("test law", [](const SoftMaterialParameters &p) {
      return std::make_unique<VolumeSquareLaw>(p.youngs_modulus, p.poissons_ratio);
    });
    SoftMaterialParameters mp;
    mp.poissons_ratio = 0.4;
    const std::shared_ptr<const MaterialLaw> law = material_laws().create("test law", mp);
    const double G = 5e6 / (2 * (1 + 0.4)), lambda = 5e6 * 0.4 / ((1 + 0.4) * (1 - 0.8));
    for (const auto &s : states)
      {
        // P = G (F − F⁻ᵀ) + λ (J − 1) cof F.
        const M     &F = s.F;
        const double J = det(F);
        const M      P{G * (F[0] - F[3] / J) + lambda * (J - 1) * F[3], G * (F[1] + F[2] / J) - lambda * (J - 1) * F[2],
                  G * (F[2] + F[1] / J) - lambda * (J - 1) * F[1], G * (F[3] - F[0] / J) + lambda * (J - 1) * F[0]};
        const M      P_fe = virial_stress(q2, law, true, F);
        double       err = 0, scale = 0;
        for (unsigned int c = 0; c < 4; ++c)
          err = std::max(err, std::abs(P_fe[c] - P[c])), scale = std::max(scale, std::abs(P[c]));
        check((std::string("test law selective, ") + s.name).c_str(), err / scale, 0, 1e-10);
      }
    std::printf("  registered now: %s\n", material_laws().list().c_str());
  }

  std::printf("# An unknown name\n");
  try
    {
      material_laws().create("Ogden", SoftMaterialParameters());
      std::printf("no error: FAILED\n");
      ++softpack_tests::n_failed;
    }
  catch (const InputError &e)
    {
      std::printf("InputError: %s\n", e.what());
    }
  return softpack_tests::report();
}
