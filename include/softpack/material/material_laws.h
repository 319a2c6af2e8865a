#pragma once

#include <softpack/base/named_registry.h>
#include <softpack/base/parameters.h>
#include <softpack/material/material_law.h>

namespace softpack
{
  /** @brief The soft bodies' material laws by name (`Soft material/Material law`). */
  using MaterialLawRegistry = NamedRegistry<MaterialLaw, SoftMaterialParameters>;

  /**
   * The registry, with the built-in laws "neo-Hookean" (NeoHookeanLaw, the default) and
   * "Saint Venant-Kirchhoff" (SaintVenantKirchhoff) added on first use, through the same add()
   * a user's law takes:
   * ```
   *   softpack::material_laws().add("My law", [](const softpack::SoftMaterialParameters &p) {
   *     return std::make_unique<MyLaw>(p.youngs_modulus, p.poissons_ratio);
   *   });
   * ```
   */
  MaterialLawRegistry &material_laws();
} // namespace softpack
