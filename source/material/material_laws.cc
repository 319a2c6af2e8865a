#include <softpack/material/material_laws.h>
#include <softpack/material/neo_hookean_law.h>
#include <softpack/material/saint_venant_kirchhoff.h>

#include <memory>

namespace softpack
{
  MaterialLawRegistry &material_laws()
  {
    static MaterialLawRegistry registry = [] {
      MaterialLawRegistry r("material law");
      r.add("neo-Hookean", [](const SoftMaterialParameters &p) {
        return std::make_unique<NeoHookeanLaw>(NeoHookean(p.youngs_modulus, p.poissons_ratio));
      });
      r.add("Saint Venant-Kirchhoff", [](const SoftMaterialParameters &p) {
        return std::make_unique<SaintVenantKirchhoff>(p.youngs_modulus, p.poissons_ratio);
      });
      return r;
    }();
    return registry;
  }
} // namespace softpack
