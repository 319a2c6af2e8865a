#include <softpack/contact/contact_laws.h>
#include <softpack/contact/disc_pair_loop.h>
#include <softpack/contact/hookean_disc_law.h>
#include <softpack/contact/hertz_mindlin.h>

#include <memory>

namespace softpack
{
  ContactLaw hookean_contact_law(const ContactParameters &p)
  {
    ContactLaw law;
    law.normal_stiffness     = p.normal_modulus;
    law.tangential_stiffness = p.stiffness_ratio * p.normal_modulus;
    law.friction             = p.friction_coefficient;
    law.damping_ratio        = ContactLaw::damping_ratio_from_restitution(p.restitution);
    return law;
  }

  ContactLawRegistry &contact_laws()
  {
    static ContactLawRegistry registry = [] {
      ContactLawRegistry r("contact law");
      r.add("Hookean", [](const ContactParameters &p) {
        return std::make_unique<DiscContactLawOf<HookeanDiscLaw>>("Hookean", HookeanDiscLaw{hookean_contact_law(p)});
      });
      r.add("Hertz-Mindlin", [](const ContactParameters &p) {
        HertzMindlinDiscLaw law;
        law.effective_modulus = p.normal_modulus;
        law.stiffness_ratio   = p.stiffness_ratio;
        law.friction          = p.friction_coefficient;
        law.damping_ratio     = HertzMindlinDiscLaw::damping_ratio_from_restitution(p.restitution);
        return std::make_unique<DiscContactLawOf<HertzMindlinDiscLaw>>("Hertz-Mindlin", law);
      });
      return r;
    }();
    return registry;
  }
} // namespace softpack
