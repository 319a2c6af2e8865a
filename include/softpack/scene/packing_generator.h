#pragma once

#include <softpack/scene/disc_system.h>
#include <softpack/scene/domain.h>

namespace softpack
{
  struct ParticleParameters;

  /**
   * @brief A random gas: N discs with uniform diameters placed by random sequential addition
   * (seeded) in a square at the requested packing fraction; a fraction κ of them, chosen at
   * random, is flagged soft.
   */
  void generate_random_gas(const ParticleParameters &p, DiscSystem &discs, Domain &domain);
} // namespace softpack
