// The neo-Hookean law of SPEC §1 on homogeneous deformations: the stress against closed forms,
// frame indifference, and the consistent tangent against finite differences.
#include <softpack/material/neo_hookean.h>

#include "../checks.h"

#include <cmath>
#include <cstdio>

using namespace dealii;
using softpack::NeoHookean;
using softpack_tests::check;

int main()
{
  const double     E = 5e6, nu = 0.495;
  const NeoHookean law(E, nu);
  const double     lambda = law.lambda(), G = law.shear_modulus();
  check("lambda / E (= nu/((1+nu)(1-2nu)))", lambda / E, nu / ((1 + nu) * (1 - 2 * nu)), 1e-14);
  check("G / E (= 1/(2(1+nu)))", G / E, 1 / (2 * (1 + nu)), 1e-14);

  // Round-off tolerance: the stress is a few operations on O(1) numbers, ~1e-15 relative;
  // 1e-12 of E leaves room for the log and the inverse.
  const double tol = 1e-12;
  {
    const double s = 0.97; // equibiaxial stretch: C = s² I, J = s²
    Tensor<2, 2> F;
    F[0][0] = F[1][1] = s;
    const auto   S = law.second_piola_kirchhoff(F);
    const double expected = (lambda * std::log(s * s) - G) / (s * s) + G;
    check("equibiaxial s = 0.97: S_xx / E", S[0][0] / E, expected / E, tol);
    check("equibiaxial: S_xy / E", S[0][1] / E, 0, tol);
    // Cauchy: σ = J⁻¹[(λ ln J − G) I + G b], b = s² I; to first order (λ+G)(J − 1), the
    // second-order rest being O(J − 1) = 2e-6 relative at s = 1 − 1e-6: tolerance 1e-5.
    const auto sigma = law.cauchy(F);
    check("equibiaxial: sigma_xx / E", sigma[0][0] / E,
          (lambda * std::log(s * s) - G + G * s * s) / (s * s) / E, tol);
    check("equibiaxial: sigma_xx / ((lambda+G)(J-1)), small strain s = 1-1e-6",
          law.cauchy(Tensor<2, 2>(unit_symmetric_tensor<2>()) * (1 - 1e-6))[0][0] /
            (law.plane_strain_bulk_modulus() * (std::pow(1 - 1e-6, 2) - 1)),
          1.0, 1e-5);
  }
  {
    const double g = 0.3; // simple shear: J = 1, S = G (I − C⁻¹), σ_xy = G γ
    Tensor<2, 2> F = unit_symmetric_tensor<2>();
    F[0][1]        = g;
    const auto sigma = law.cauchy(F);
    check("simple shear 0.3: sigma_xy / (G gamma)", sigma[0][1] / (G * g), 1.0, tol);
    check("simple shear: sigma_xx / (G gamma^2)", sigma[0][0] / (G * g * g), 1.0, tol);
    check("simple shear: sigma_yy / G", sigma[1][1] / G, 0.0, tol);
  }
  {
    // Frame indifference: F → Q F leaves S unchanged.
    Tensor<2, 2> F;
    F[0][0] = 1.1, F[0][1] = 0.2, F[1][0] = -0.05, F[1][1] = 0.9;
    const double c = std::cos(0.7), s = std::sin(0.7);
    Tensor<2, 2> Q;
    Q[0][0] = c, Q[0][1] = -s, Q[1][0] = s, Q[1][1] = c;
    const auto S1 = law.second_piola_kirchhoff(F), S2 = law.second_piola_kirchhoff(Q * F);
    check("rotated F: |S(QF) - S(F)| / E", (S2 - S1).norm() / E, 0, tol);
    // P = F S and σ = P Fᵀ / J agree.
    const Tensor<2, 2> sigma_from_P = law.first_piola_kirchhoff(F) * transpose(F) / determinant(F);
    check("P F^T / J against cauchy: |difference| / E",
          (sigma_from_P - Tensor<2, 2>(law.cauchy(F))).norm() / E, 0, tol);

    // Tangent against central differences: error O(h²) ≈ 1e-10 of E at h = 1e-6, plus
    // round-off ~1e-16/h ≈ 1e-10: tolerance 1e-8.
    const auto   A = law.first_elasticity_tensor(F);
    const double h = 1e-6;
    double       worst = 0;
    for (unsigned int k = 0; k < 2; ++k)
      for (unsigned int L = 0; L < 2; ++L)
        {
          Tensor<2, 2> Fp = F, Fm = F;
          Fp[k][L] += h;
          Fm[k][L] -= h;
          const Tensor<2, 2> dP = (law.first_piola_kirchhoff(Fp) - law.first_piola_kirchhoff(Fm)) / (2 * h);
          for (unsigned int i = 0; i < 2; ++i)
            for (unsigned int J = 0; J < 2; ++J)
              worst = std::max(worst, std::abs(dP[i][J] - A[i][J][k][L]) / E);
        }
    check("tangent dP/dF against finite differences / E", worst, 0, 1e-8);

    // The shear and volumetric parts (integrated on different rules): they sum to P and A,
    // and each tangent is the derivative of its own stress (same h and tolerance as above).
    check("P_shear + P_volumetric against P: |difference| / E",
          (law.first_piola_kirchhoff_shear(F) + law.first_piola_kirchhoff_volumetric(F) -
           law.first_piola_kirchhoff(F)).norm() / E, 0, tol);
    check("A_shear + A_volumetric against A: |difference| / E",
          (law.first_elasticity_tensor_shear(F) + law.first_elasticity_tensor_volumetric(F) - A).norm() / E, 0, tol);
    for (const bool volumetric : {false, true})
      {
        auto P_part = [&](const Tensor<2, 2> &X) {
          return volumetric ? law.first_piola_kirchhoff_volumetric(X) : law.first_piola_kirchhoff_shear(X);
        };
        const auto A_part = volumetric ? law.first_elasticity_tensor_volumetric(F) : law.first_elasticity_tensor_shear(F);
        double     worst_part = 0;
        for (unsigned int k = 0; k < 2; ++k)
          for (unsigned int L = 0; L < 2; ++L)
            {
              Tensor<2, 2> Fp = F, Fm = F;
              Fp[k][L] += h;
              Fm[k][L] -= h;
              const Tensor<2, 2> dP = (P_part(Fp) - P_part(Fm)) / (2 * h);
              for (unsigned int i = 0; i < 2; ++i)
                for (unsigned int J = 0; J < 2; ++J)
                  worst_part = std::max(worst_part, std::abs(dP[i][J] - A_part[i][J][k][L]) / E);
            }
        check(volumetric ? "volumetric tangent against finite differences / E" :
                           "shear tangent against finite differences / E",
              worst_part, 0, 1e-8);
      }
  }
  return softpack_tests::report();
}
