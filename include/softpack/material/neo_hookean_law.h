#pragma once

#include <softpack/material/material_law.h>
#include <softpack/material/neo_hookean.h>

namespace softpack
{
  /**
   * @brief The neo-Hookean law (NeoHookean) as a MaterialLaw: W_full = G/2 (tr C − 2 − 2 ln J),
   * W_reduced = λ/2 (ln J)². SoftBodies runs it through the batched kernel (soft_force_kernel.h);
   * the generic path gives the same forces to round-off.
   */
  class NeoHookeanLaw final : public MaterialLaw
  {
  public:
    explicit NeoHookeanLaw(const NeoHookean &law)
      : tensors(law)
    {}

    double lambda() const override { return tensors.lambda(); }
    double shear_modulus() const override { return tensors.shear_modulus(); }

    double   energy_full(const Tensor22 &F) const override;
    double   energy_reduced(const Tensor22 &F) const override;
    Tensor22 first_piola_kirchhoff_full(const Tensor22 &F) const override;
    Tensor22 first_piola_kirchhoff_reduced(const Tensor22 &F) const override;

    /** The law with deal.II tensors and its tangents (the implicit solver's). */
    const NeoHookean &neo_hookean() const { return tensors; }

  private:
    NeoHookean tensors;
  };
} // namespace softpack
