#pragma once

#include <softpack/analysis/contact_network.h>
#include <softpack/scene/disc_system.h>
#include <softpack/scene/domain.h>

#include <cstdint>
#include <string>
#include <vector>

namespace softpack
{
  class NeighbourList;

  /**
   * @brief A state saved in HDF5 (`final.h5`, checkpoints): bodies, walls, the contact network
   * with points and forces, and the tangential histories, so that a run can restart from it
   * and `softpack analyse` can read it. Layout in doc/user-guide.md.
   */
  struct Snapshot
  {
    DiscSystem     discs; // positions, velocities, radii, soft flags (masses from density)
    Domain         domain;
    ContactNetwork network;
    std::vector<std::uint32_t> history_first, history_second;
    std::vector<double>        history;
    double        time    = 0;
    unsigned long step    = 0;
    double        density = 0;
    std::string   parameters; // the prm text of the run that wrote it
  };

  /** Writes atomically: to PATH.tmp, then renamed. */
  void write_snapshot(const std::string &path,
                      const DiscSystem & discs,
                      const Domain &     domain,
                      const ContactNetwork &network,
                      const NeighbourList & neighbours,
                      double             time,
                      unsigned long      step,
                      double             density,
                      const std::string &parameters);

  /** The nodes of the soft bodies of a mixture, for `final.h5` (group `soft_nodes`). */
  struct SoftNodeState
  {
    std::vector<int>    body; // body id (as in `bodies`) of each node
    std::vector<double> x, y, vx, vy;
    std::vector<int>    boundary; // boundary node ids of one body's template, anticlockwise
  };

  /**
   * The same for a mixture: bodies (soft ones by their mass centroid, mean velocity and reference
   * radius; their deformed area in `area`), the aggregated contact network, the tangential
   * springs of disc–disc pairs (the per-node springs are not saved: a mixture cannot start from a
   * final.h5; an interrupted one resumes from its checkpoint.h5),
   * and the soft nodes.
   */
  void write_snapshot(const std::string &path,
                      const DiscSystem & discs,
                      const Domain &     domain,
                      const ContactNetwork &network,
                      const std::vector<std::uint32_t> &history_first,
                      const std::vector<std::uint32_t> &history_second,
                      const std::vector<double> &       history,
                      double             time,
                      unsigned long      step,
                      double             density,
                      const std::string &parameters,
                      const SoftNodeState &nodes);

  /**
   * Reads a snapshot; throws InputError, naming the file and what is wrong, if it is missing or is
   * not a complete softpack snapshot: an attribute or dataset missing or of another type or
   * length, a value that is not finite (a radius or area not positive, a body outside its
   * domain, a domain without area), a contact or tangential history that names a body it does not
   * hold, a pair of bodies (or a body and a wall) in two contacts.
   */
  Snapshot read_snapshot(const std::string &path);
} // namespace softpack
