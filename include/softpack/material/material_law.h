#pragma once

#include <array>

namespace softpack
{
  /** @brief A 2×2 tensor in row-major order {A₀₀, A₀₁, A₁₀, A₁₁} (F, P in plane strain). */
  using Tensor22 = std::array<double, 4>;

  /**
   * @brief The extension point of the soft bodies' hyperelastic law (`Soft material/Material law`),
   * in plane strain, per unit reference area.
   *
   * The strain energy is given in two parts, W(F) = W_full(F) + W_reduced(F): under selective
   * reduced integration (`Soft bodies/Integration`) W_full is integrated with the full Gauss rule
   * and W_reduced with the reduced one; with full integration both take the full rule. Put the
   * stiff volumetric part (the λ term) in W_reduced, or the bodies lock as ν → 0.5. The internal
   * forces are f_a = −∫ P ∇N_a dA with P = ∂W/∂F of each part on its rule, so they are the exact
   * gradient of the discrete energy when first_piola_kirchhoff_*() is the derivative of energy_*().
   *
   * A law without a batched kernel runs through SoftBodies' generic path (one virtual call per
   * quadrature point); the built-in neo-Hookean law keeps its batched SIMD kernel. Register a law
   * by name in material_laws() (material_laws.h); doc/extending-material-laws.md has an example.
   */
  class MaterialLaw
  {
  public:
    virtual ~MaterialLaw() = default;

    /** Small-strain Lamé constants: the time step, the damping rates and the penalties scale with them. */
    virtual double lambda() const        = 0;
    virtual double shear_modulus() const = 0;

    /** The two parts of the strain energy per unit reference area. */
    virtual double energy_full(const Tensor22 &F) const    = 0;
    virtual double energy_reduced(const Tensor22 &F) const = 0;

    /** Their first Piola–Kirchhoff stresses ∂W_full/∂F and ∂W_reduced/∂F. */
    virtual Tensor22 first_piola_kirchhoff_full(const Tensor22 &F) const    = 0;
    virtual Tensor22 first_piola_kirchhoff_reduced(const Tensor22 &F) const = 0;

    /** P = ∂W/∂F, the sum of the two parts. */
    Tensor22 first_piola_kirchhoff(const Tensor22 &F) const
    {
      const Tensor22 a = first_piola_kirchhoff_full(F), b = first_piola_kirchhoff_reduced(F);
      return {{a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]}};
    }
  };
} // namespace softpack
