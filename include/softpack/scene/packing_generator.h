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
   *
   * @p periodic: the square is a periodic cell: centres anywhere in it and overlaps by the minimum
   * image (no seam of lower density where the walls' gas keeps its centres r from an edge).
   */
  void generate_random_gas(const ParticleParameters &p, DiscSystem &discs, Domain &domain, bool periodic = false);
} // namespace softpack
