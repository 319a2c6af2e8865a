#pragma once

#include <softpack/material/material_law.h>

namespace softpack
{
  /**
   * @brief Saint Venant–Kirchhoff in plane strain: W = λ/2 (tr E)² + G tr(E²), E = (FᵀF − I)/2,
   * S = λ tr E I + 2 G E, P = F S; split as W_full = G tr(E²) and W_reduced = λ/2 (tr E)².
   *
   * Linear elasticity's energy written in the Green–Lagrange strain: right for large rotations
   * and small strains, and softening in strong compression (it has no barrier at J → 0: under a
   * uniaxial stretch a below 1/√3 the stress P₁₁ falls as the body is compressed further), so it
   * suits moderate strains.
   */
  class SaintVenantKirchhoff : public MaterialLaw
  {
  public:
    SaintVenantKirchhoff(double youngs_modulus, double poissons_ratio);

    double lambda() const override { return lame_lambda; }
    double shear_modulus() const override { return lame_mu; }

    double   energy_full(const Tensor22 &F) const override;
    double   energy_reduced(const Tensor22 &F) const override;
    Tensor22 first_piola_kirchhoff_full(const Tensor22 &F) const override;
    Tensor22 first_piola_kirchhoff_reduced(const Tensor22 &F) const override;

  private:
    double lame_lambda, lame_mu;
  };
} // namespace softpack
