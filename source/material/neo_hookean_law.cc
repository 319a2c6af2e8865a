#include <softpack/material/neo_hookean_law.h>

#include <algorithm>
#include <cmath>

namespace softpack
{
  namespace
  {
    double det(const Tensor22 &F) { return F[0] * F[3] - F[1] * F[2]; }

    // F⁻ᵀ = [[F11, −F10], [−F01, F00]] / J
    Tensor22 inverse_transpose(const Tensor22 &F)
    {
      const double J = det(F);
      return {{F[3] / J, -F[2] / J, -F[1] / J, F[0] / J}};
    }
  } // namespace

  double NeoHookeanLaw::energy_full(const Tensor22 &F) const
  {
    const double G = tensors.shear_modulus();
    return 0.5 * G * (F[0] * F[0] + F[1] * F[1] + F[2] * F[2] + F[3] * F[3] - 2 - 2 * std::log(det(F)));
  }

  double NeoHookeanLaw::energy_reduced(const Tensor22 &F) const
  {
    const double ln_j = std::log(det(F));
    return 0.5 * tensors.lambda() * ln_j * ln_j;
  }

  Tensor22 NeoHookeanLaw::first_piola_kirchhoff_full(const Tensor22 &F) const
  {
    const double   G = tensors.shear_modulus();
    const Tensor22 i = inverse_transpose(F);
    return {{G * (F[0] - i[0]), G * (F[1] - i[1]), G * (F[2] - i[2]), G * (F[3] - i[3])}};
  }

  Tensor22 NeoHookeanLaw::first_piola_kirchhoff_reduced(const Tensor22 &F) const
  {
    // ln J of max(J, 1e-300), as the batched kernel: an inverted element is reported by its J.
    const double   s = tensors.lambda() * std::log(std::max(det(F), 1e-300));
    const Tensor22 i = inverse_transpose(F);
    return {{s * i[0], s * i[1], s * i[2], s * i[3]}};
  }
} // namespace softpack
