#pragma once

namespace softpack
{
  /** @brief The four rigid, frictionless walls: the lines x = x_min, x = x_max, y = y_min, y = y_max. */
  struct Domain
  {
    double x_min = 0, x_max = 1, y_min = 0, y_max = 1;

    double width() const { return x_max - x_min; }
    double height() const { return y_max - y_min; }
    double area() const { return width() * height(); }
    double centre_x() const { return 0.5 * (x_min + x_max); }
    double centre_y() const { return 0.5 * (y_min + y_max); }
  };

  /** Wall ids as SPEC §8 numbers them in contact lists: left, right, bottom, top. */
  enum WallId : int
  {
    wall_left   = -1,
    wall_right  = -2,
    wall_bottom = -3,
    wall_top    = -4
  };
} // namespace softpack
