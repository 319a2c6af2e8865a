#pragma once

#include <softpack/analysis/contact_network.h>
#include <softpack/scene/disc_system.h>

#include <string>
#include <utility>
#include <vector>

namespace softpack
{
  /**
   * @brief ParaView output: per frame a VTU of the particles (points with radius, velocity,
   * spin, soft flag: show them with a Glyph filter scaled by radius) and a VTU of the contact
   * network (a line per contact with its normal force), listed in particles.pvd and contacts.pvd.
   * In a periodic box the discs are where they are (wrapped into the cell) and a contact across a
   * face is drawn from the first disc to the second's image beside it.
   * Written through deal.II's DataOutBase.
   */
  class ParaViewWriter
  {
  public:
    explicit ParaViewWriter(std::string directory);

    void write(const DiscSystem &discs, const ContactNetwork &network, double time);

    /** The times of the frames written so far; resume() continues after them (a restart). */
    std::vector<double> frame_times() const;
    void                resume(const std::vector<double> &frame_times);

  private:
    std::string directory;
    unsigned int frame = 0;
    std::vector<std::pair<double, std::string>> particle_frames, contact_frames;
  };
} // namespace softpack
