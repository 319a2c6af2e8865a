#include <softpack/material/neo_hookean.h>

#include <cmath>

namespace softpack
{
  using namespace dealii;

  NeoHookean::NeoHookean(const double E, const double nu)
    : lame_lambda(E * nu / ((1 + nu) * (1 - 2 * nu)))
    , lame_mu(E / (2 * (1 + nu)))
  {}

  SymmetricTensor<2, 2> NeoHookean::second_piola_kirchhoff(const Tensor<2, 2> &F) const
  {
    const double                J     = determinant(F);
    const SymmetricTensor<2, 2> C     = symmetrize(transpose(F) * F);
    const SymmetricTensor<2, 2> C_inv = invert(C);
    return (lame_lambda * std::log(J) - lame_mu) * C_inv + lame_mu * unit_symmetric_tensor<2>();
  }

  Tensor<2, 2> NeoHookean::first_piola_kirchhoff(const Tensor<2, 2> &F) const
  {
    return F * Tensor<2, 2>(second_piola_kirchhoff(F));
  }

  SymmetricTensor<2, 2> NeoHookean::cauchy(const Tensor<2, 2> &F) const
  {
    const double J = determinant(F);
    return ((lame_lambda * std::log(J) - lame_mu) * unit_symmetric_tensor<2>() +
            lame_mu * symmetrize(F * transpose(F))) /
           J;
  }

  Tensor<4, 2> NeoHookean::first_elasticity_tensor(const Tensor<2, 2> &F) const
  {
    // P = G F + (λ ln J − G) F⁻ᵀ;  ∂F⁻ᵀ_iJ/∂F_kL = −F⁻ᵀ_iL F⁻ᵀ_kJ;  ∂ ln J/∂F_kL = F⁻ᵀ_kL.
    const double       J     = determinant(F);
    const Tensor<2, 2> F_inv_T = transpose(invert(F));
    const double       a       = lame_lambda * std::log(J) - lame_mu;
    Tensor<4, 2>       A;
    for (unsigned int i = 0; i < 2; ++i)
      for (unsigned int J_ = 0; J_ < 2; ++J_)
        for (unsigned int k = 0; k < 2; ++k)
          for (unsigned int L = 0; L < 2; ++L)
            A[i][J_][k][L] = lame_mu * (i == k && J_ == L) + lame_lambda * F_inv_T[i][J_] * F_inv_T[k][L] -
                             a * F_inv_T[i][L] * F_inv_T[k][J_];
    return A;
  }

  Tensor<2, 2> NeoHookean::first_piola_kirchhoff_shear(const Tensor<2, 2> &F) const
  {
    return lame_mu * (F - transpose(invert(F)));
  }

  Tensor<2, 2> NeoHookean::first_piola_kirchhoff_volumetric(const Tensor<2, 2> &F) const
  {
    return lame_lambda * std::log(determinant(F)) * transpose(invert(F));
  }

  Tensor<4, 2> NeoHookean::first_elasticity_tensor_shear(const Tensor<2, 2> &F) const
  {
    const Tensor<2, 2> F_inv_T = transpose(invert(F));
    Tensor<4, 2>       A;
    for (unsigned int i = 0; i < 2; ++i)
      for (unsigned int J_ = 0; J_ < 2; ++J_)
        for (unsigned int k = 0; k < 2; ++k)
          for (unsigned int L = 0; L < 2; ++L)
            A[i][J_][k][L] = lame_mu * ((i == k && J_ == L) + F_inv_T[i][L] * F_inv_T[k][J_]);
    return A;
  }

  Tensor<4, 2> NeoHookean::first_elasticity_tensor_volumetric(const Tensor<2, 2> &F) const
  {
    const Tensor<2, 2> F_inv_T = transpose(invert(F));
    const double       ln_j    = std::log(determinant(F));
    Tensor<4, 2>       A;
    for (unsigned int i = 0; i < 2; ++i)
      for (unsigned int J_ = 0; J_ < 2; ++J_)
        for (unsigned int k = 0; k < 2; ++k)
          for (unsigned int L = 0; L < 2; ++L)
            A[i][J_][k][L] = lame_lambda * (F_inv_T[i][J_] * F_inv_T[k][L] - ln_j * F_inv_T[i][L] * F_inv_T[k][J_]);
    return A;
  }
} // namespace softpack
