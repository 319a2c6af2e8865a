#pragma once

#include <softpack/base/named_registry.h>
#include <softpack/base/parameters.h>
#include <softpack/contact/contact_law.h>
#include <softpack/contact/disc_contact_law.h>

namespace softpack
{
  /** @brief The disc–disc contact laws by name (`Contact/Contact law`). */
  using ContactLawRegistry = NamedRegistry<DiscContactLaw, ContactParameters>;

  /**
   * The registry, with the built-in laws "Hookean" (ContactLaw, the default) and "Hertz-Mindlin"
   * (HertzMindlinDiscLaw) added on first use, through the same add() a user's law takes:
   * ```
   *   softpack::contact_laws().add("My law", [](const softpack::ContactParameters &p) {
   *     return std::make_unique<softpack::DiscContactLawOf<MyLaw>>("My law", MyLaw{p.normal_modulus});
   *   });
   * ```
   */
  ContactLawRegistry &contact_laws();

  /**
   * The Hookean + Coulomb law of the parameters: k_n, k_t = (k_t/k_n) k_n, μ, and ζ from the
   * restitution coefficient. The walls and the soft-body contacts use it whatever the disc–disc law.
   */
  ContactLaw hookean_contact_law(const ContactParameters &p);
} // namespace softpack
