#pragma once

#include <memory>

namespace softpack
{
  struct Parameters;
  class LoadingProtocol;

  /**
   * The loading protocol `biaxial compression` (issue 15, doc/user-guide.md "Biaxial test"): the
   * isotropic compression of SPEC §2 to a jammed state at σ₀ between four walls, then, in the
   * same run, the geotechnical biaxial test: the top and bottom walls approach at the constant
   * axial strain rate of Biaxial/Inertial number while the servo holds σ_xx = σ₀ on the side
   * walls, to Biaxial/Axial strain; biaxial.csv gets its time series (strains, stresses, q/p, φ,
   * z̄, n̄, S) and summary.json its peak, steady state and dilatancy.
   */
  std::unique_ptr<LoadingProtocol> make_biaxial_compression(const Parameters &p);
} // namespace softpack
