#pragma once

#include <softpack/scene/disc_system.h>
#include <softpack/scene/domain.h>
#include <softpack/scene/periodic_cell.h>

#include <cstdint>
#include <vector>

namespace softpack
{
  /** @brief The nodes of the soft bodies of a mixture, as a snapshot holds them (group `soft_nodes`). */
  struct SoftNodeState
  {
    std::vector<int>    body; // body id (as in `bodies`) of each node
    std::vector<double> x, y, vx, vy;
    std::vector<int>    boundary; // boundary node ids of one body's template, anticlockwise
  };

  /**
   * @brief A view of a packing's state for a snapshot: the bodies (soft ones by their mass
   * centroid, mean velocity and reference radius), the walls, the loaded tangential springs of
   * disc–disc pairs, the soft nodes (empty without soft bodies), and the periodic cell (null
   * between walls; then `domain` is its bounding box). A solver hands it out; io/ writes it.
   */
  struct PackingState
  {
    const DiscSystem &         discs;
    const Domain &             domain;
    std::vector<std::uint32_t> history_first, history_second;
    std::vector<double>        history;
    SoftNodeState              nodes;
    const PeriodicCell *       cell = nullptr;
  };
} // namespace softpack
