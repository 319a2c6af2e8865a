#pragma once

#include <softpack/analysis/contact_network.h>
#include <softpack/analysis/periodic_box.h>

#include <optional>
#include <string>

namespace softpack
{
  /**
   * @brief Reads SPEC §8's CSV network (particles.csv: id,x,y,area,soft; contacts.csv:
   * i,j,x,y,fx,fy, the force exerted by i on j, walls j = −1..−4), as another code writes it.
   *
   * Columns are found by name (others are ignored); ids may be any distinct integers. A missing
   * column, a field that is not a finite number, a duplicate id, a contact naming an unknown
   * particle, or a contact listed twice (the same pair in either order, a particle twice with one
   * wall) throws InputError with the file and line(s). What the CSV does not hold is derived:
   * radius = √(area/π); normal force = f·n̂ with n̂ along the line of centres (to the contact point
   * for a wall), positive in compression; overlap 0. The domain is @p box if given, else the
   * periodic box, else the bounding box of the wall contact points on each side that has
   * any (and of the discs, x ± r, on a side without).
   */
  /**
   * The periodic box `softpack export` writes beside a periodic network (box.csv: one header
   * line `lx,ly,x0,y0` and one row); throws InputError naming the file if it is not that.
   */
  PeriodicBox read_periodic_box_csv(const std::string &file);

  ContactNetwork read_network_csv(const std::string &particles_file,
                                  const std::string &contacts_file,
                                  const PeriodicBox &periodic = {},
                                  const std::optional<Domain> &box = std::nullopt);
} // namespace softpack
