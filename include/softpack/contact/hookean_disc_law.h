#pragma once

#include <softpack/contact/contact_law.h>

namespace softpack
{
  /** @brief The Hookean + Coulomb law (ContactLaw) in the form disc_pair_loop() takes. */
  struct HookeanDiscLaw
  {
    ContactLaw law;

    ContactLaw::Force force(const double overlap, const double v_n, const double v_t, const double m_eff, double,
                            double, const double dt, double &xi) const
    {
      return law.force(overlap, v_n, v_t, m_eff, dt, xi);
    }

    double relative_stiffness(double, double, double) const { return 1.0; }
  };
} // namespace softpack
