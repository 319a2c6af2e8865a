#pragma once

#include <softpack/analysis/periodic_box.h>
#include <softpack/scene/domain.h>

#include <vector>

namespace softpack
{
  /**
   * @brief The packing as the analysis sees it: bodies with centroid and area, and one contact
   * per body pair with its point and force. Nothing of the simulator; `softpack analyse` builds
   * it from a snapshot or from CSV files of another code.
   */
  struct ContactNetwork
  {
    struct Body
    {
      double x, y;   // centroid
      double area;   // solid area (deformed, for a soft body)
      double radius; // of the bounding circle
      bool   soft;
    };

    struct Contact
    {
      int    i, j;   // bodies; j < 0: a wall (WallId)
      double x, y;   // contact point
      double fx, fy; // force exerted by i on j
      double normal_force; // magnitude of the normal part
      double overlap;
    };

    std::vector<Body>    bodies;
    std::vector<Contact> contacts;
    Domain               domain;   // the walls, or the periodic box
    PeriodicBox          periodic; // enabled: body–body branch vectors are minimum images

    /** The area of the domain: of the walls' box, or of the periodic box. */
    double area() const { return periodic.enabled ? periodic.area() : domain.area(); }
  };
} // namespace softpack
