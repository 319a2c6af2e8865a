#include <softpack/material/saint_venant_kirchhoff.h>

namespace softpack
{
  namespace
  {
    // E = (FᵀF − I)/2 as {E00, E01 (= E10), E11}.
    std::array<double, 3> green_lagrange(const Tensor22 &F)
    {
      return {{0.5 * (F[0] * F[0] + F[2] * F[2] - 1), 0.5 * (F[0] * F[1] + F[2] * F[3]),
              0.5 * (F[1] * F[1] + F[3] * F[3] - 1)}};
    }

    // P = F S for a symmetric S = {S00, S01, S11}.
    Tensor22 times(const Tensor22 &F, const std::array<double, 3> &S)
    {
      return {{F[0] * S[0] + F[1] * S[1], F[0] * S[1] + F[1] * S[2], F[2] * S[0] + F[3] * S[1],
              F[2] * S[1] + F[3] * S[2]}};
    }
  } // namespace

  SaintVenantKirchhoff::SaintVenantKirchhoff(const double E, const double nu)
    : lame_lambda(E * nu / ((1 + nu) * (1 - 2 * nu)))
    , lame_mu(E / (2 * (1 + nu)))
  {}

  double SaintVenantKirchhoff::energy_full(const Tensor22 &F) const
  {
    const auto e = green_lagrange(F);
    return lame_mu * (e[0] * e[0] + 2 * e[1] * e[1] + e[2] * e[2]);
  }

  double SaintVenantKirchhoff::energy_reduced(const Tensor22 &F) const
  {
    const auto   e  = green_lagrange(F);
    const double tr = e[0] + e[2];
    return 0.5 * lame_lambda * tr * tr;
  }

  Tensor22 SaintVenantKirchhoff::first_piola_kirchhoff_full(const Tensor22 &F) const
  {
    const auto e = green_lagrange(F);
    return times(F, {{2 * lame_mu * e[0], 2 * lame_mu * e[1], 2 * lame_mu * e[2]}});
  }

  Tensor22 SaintVenantKirchhoff::first_piola_kirchhoff_reduced(const Tensor22 &F) const
  {
    const auto   e = green_lagrange(F);
    const double s = lame_lambda * (e[0] + e[2]);
    return times(F, {{s, 0, s}});
  }
} // namespace softpack
