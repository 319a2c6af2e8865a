#pragma once

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

namespace softpack
{
  /**
   * @brief Compressible neo-Hookean solid in plane strain (SPEC §1):
   * S = (λ ln J − G) C⁻¹ + G I, C = FᵀF, J = det F, with F the in-plane 2×2 deformation gradient
   * (F₃₃ = 1). Stresses per unit reference area; the out-of-plane S₃₃ = λ ln J is not needed by
   * the in-plane balance.
   */
  class NeoHookean
  {
  public:
    /** Lamé constants from E and ν (plane strain uses them unchanged). */
    NeoHookean(double youngs_modulus, double poissons_ratio);

    double lambda() const { return lame_lambda; }
    double shear_modulus() const { return lame_mu; }
    /** Plane-strain bulk modulus λ + G: the in-plane pressure per unit area change, small strain. */
    double plane_strain_bulk_modulus() const { return lame_lambda + lame_mu; }

    /** Second Piola–Kirchhoff stress; throws nothing, J ≤ 0 must be caught by the caller. */
    dealii::SymmetricTensor<2, 2> second_piola_kirchhoff(const dealii::Tensor<2, 2> &F) const;

    /** First Piola–Kirchhoff stress P = F S (the internal force is ∫ P : ∇N dA). */
    dealii::Tensor<2, 2> first_piola_kirchhoff(const dealii::Tensor<2, 2> &F) const;

    /** Cauchy stress σ = J⁻¹ F S Fᵀ = J⁻¹ [(λ ln J − G) I + G F Fᵀ]. */
    dealii::SymmetricTensor<2, 2> cauchy(const dealii::Tensor<2, 2> &F) const;

    /** Consistent tangent A = ∂P/∂F, A_iJkL, for Newton. */
    dealii::Tensor<4, 2> first_elasticity_tensor(const dealii::Tensor<2, 2> &F) const;

    /**
     * The two parts of P and of its tangent that selective reduced integration integrates with
     * different rules (they sum to first_piola_kirchhoff() and first_elasticity_tensor()):
     * the shear part of W = G/2 (tr C − 2 − 2 ln J), P_G = G (F − F⁻ᵀ),
     * A_G = G 𝕀 + G F⁻ᵀ⊠F⁻ᵀ (A_G,iJkL = G δ_ik δ_JL + G F⁻ᵀ_iL F⁻ᵀ_kJ), on the full rule; and the
     * volumetric part of W = λ/2 (ln J)², P_λ = λ ln J F⁻ᵀ, A_λ = λ F⁻ᵀ⊗F⁻ᵀ − λ ln J F⁻ᵀ⊠F⁻ᵀ,
     * on the reduced rule.
     */
    dealii::Tensor<2, 2> first_piola_kirchhoff_shear(const dealii::Tensor<2, 2> &F) const;
    dealii::Tensor<2, 2> first_piola_kirchhoff_volumetric(const dealii::Tensor<2, 2> &F) const;
    dealii::Tensor<4, 2> first_elasticity_tensor_shear(const dealii::Tensor<2, 2> &F) const;
    dealii::Tensor<4, 2> first_elasticity_tensor_volumetric(const dealii::Tensor<2, 2> &F) const;

  private:
    double lame_lambda, lame_mu;
  };
} // namespace softpack
