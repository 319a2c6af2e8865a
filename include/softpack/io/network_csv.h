#pragma once

#include <softpack/analysis/contact_network.h>

#include <string>

namespace softpack
{
  /**
   * @brief The network in SPEC §8's CSV format: DIR/particles.csv (id,x,y,area,soft) and
   * DIR/contacts.csv (i,j,x,y,fx,fy), forces exerted by i on j, walls j = -1..-4.
   */
  void write_network_csv(const ContactNetwork &network, const std::string &directory);
} // namespace softpack
