#pragma once

#include <softpack/analysis/contact_network.h>

#include <string>

namespace softpack
{
  /**
   * @brief The network in SPEC §8's CSV format: DIR/particles.csv (id,x,y,area,soft) and
   * DIR/contacts.csv (i,j,x,y,fx,fy), forces exerted by i on j, walls j = -1..-4; a periodic
   * network also DIR/box.csv (lx,ly,x0,y0), which `softpack analyse --periodic DIR/box.csv` reads.
   */
  void write_network_csv(const ContactNetwork &network, const std::string &directory);
} // namespace softpack
