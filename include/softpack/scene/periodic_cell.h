#pragma once

#include <softpack/scene/domain.h>

#include <cmath>

namespace softpack
{
  /**
   * @brief A periodic cell (SPEC §9): edge vectors a and b, the columns of h, from an origin o.
   * A point at fractional position s ∈ [0, 1)² is at x = o + h s; two points interact by their
   * minimum image.
   *
   * h is state: a compression scales it, a simple shear tilts b (Lees–Edwards by the deforming
   * cell). The inverse is kept beside it because every pair of every step needs it. The shear
   * rate γ̇ (the streaming velocity γ̇ (y − y_c) along x) rides along, so that the pair loops
   * can add the affine part of each relative velocity (velocities are peculiar).
   */
  class PeriodicCell
  {
  public:
    PeriodicCell() = default;

    /** The cell with edges a = (a_x, a_y), b = (b_x, b_y) from (x0, y0); det h must be > 0. */
    PeriodicCell(double a_x, double a_y, double b_x, double b_y, double x0, double y0);

    /** The rectangle of @p box: a = (width, 0), b = (0, height) from its lower left corner. */
    static PeriodicCell rectangle(const Domain &box);

    double a_x() const { return h00; }
    double a_y() const { return h10; }
    double b_x() const { return h01; }
    double b_y() const { return h11; }
    double origin_x() const { return x0; }
    double origin_y() const { return y0; }

    /** |det h|. */
    double area() const { return std::abs(h00 * h11 - h01 * h10); }
    /** Whether h is diagonal (the cell a rectangle along x and y). */
    bool rectangular() const { return h01 == 0 && h10 == 0; }

    /** Distances between the two pairs of opposite faces: |det h|/|b| across a, |det h|/|a| across b. */
    double width_a() const { return area() / std::hypot(h01, h11); }
    double width_b() const { return area() / std::hypot(h00, h10); }

    /** Fractional coordinates of a difference vector: s = h⁻¹ d. */
    void fractional(const double dx, const double dy, double &sa, double &sb) const
    {
      sa = i00 * dx + i01 * dy;
      sb = i10 * dx + i11 * dy;
    }

    /** Replaces a difference vector by its minimum image (fractional parts in [−½, ½]). */
    void minimum_image(double &dx, double &dy) const
    {
      if (diagonal) // the same bits as below, without the products by the zeros
        {
          dx -= h00 * nearest_integer(i00 * dx);
          dy -= h11 * nearest_integer(i11 * dy);
          return;
        }
      double sa, sb;
      fractional(dx, dy, sa, sb);
      const double na = nearest_integer(sa), nb = nearest_integer(sb);
      dx -= h00 * na + h01 * nb;
      dy -= h10 * na + h11 * nb;
    }

    /**
     * The lattice vector t = −h round(h⁻¹ d) that takes a difference d to its minimum image d + t
     * (bit for bit what minimum_image() gives): the image shift of a pair of whole bodies.
     */
    void image_shift(const double dx, const double dy, double &tx, double &ty) const
    {
      if (diagonal)
        {
          tx = -(h00 * nearest_integer(i00 * dx));
          ty = -(h11 * nearest_integer(i11 * dy));
          return;
        }
      double sa, sb;
      fractional(dx, dy, sa, sb);
      const double na = nearest_integer(sa), nb = nearest_integer(sb);
      tx = -(h00 * na + h01 * nb);
      ty = -(h10 * na + h11 * nb);
    }

    /**
     * The lattice vector t that wrap() would add to a point (0, 0 for a point inside): a soft
     * body is wrapped as a whole, all its nodes by the t of its centroid.
     */
    void wrap_shift(const double x, const double y, double &tx, double &ty) const
    {
      double sa, sb;
      fractional(x - x0, y - y0, sa, sb);
      tx = ty = 0;
      if (sa >= 0 && sa < 1 && sb >= 0 && sb < 1)
        return;
      const double na = std::floor(sa), nb = std::floor(sb);
      tx = -(h00 * na + h01 * nb);
      ty = -(h10 * na + h11 * nb);
    }

    /**
     * Moves a point into the cell (fractional coordinates in [0, 1)) by whole edge vectors; a
     * point already inside is left bit for bit as it is.
     */
    void wrap(double &x, double &y) const
    {
      double sa, sb;
      fractional(x - x0, y - y0, sa, sb);
      if (sa >= 0 && sa < 1 && sb >= 0 && sb < 1)
        return;
      const double na = std::floor(sa), nb = std::floor(sb);
      x -= h00 * na + h01 * nb;
      y -= h10 * na + h11 * nb;
    }

    /** An affine strain about (c_x, c_y): h → diag(s_x, s_y) h, o → c + diag(s_x, s_y)(o − c). */
    void scale(double s_x, double s_y, double c_x, double c_y);

    /**
     * A simple shear by @p g about the height @p c_y: every point moves by g (y − c_y) along x,
     * so a_x += g a_y, b_x += g b_y, o_x += g (o_y − c_y).
     */
    void shear(double g, double c_y);

    /**
     * With a along x (a_y = 0): b → b − n a with n the nearest integer to b_x / a_x, so that
     * |b_x| ≤ a_x / 2. The lattice (every minimum image) is the same; the cell is the least
     * tilted one of it, so its widths across the faces stay near the rectangle's (the
     * Lees–Edwards flip). Returns n (0: nothing changed, the bits kept).
     */
    long reduce_tilt();

    /** The shear rate γ̇ [1/s] of the streaming velocity γ̇ (y − y_c) x̂ (0: none). */
    double shear_rate() const { return gamma_dot; }
    void   set_shear_rate(const double rate) { gamma_dot = rate; }

    /** The smallest box along x and y holding the cell (the cell itself when it is a rectangle). */
    Domain bounding_box() const;

  private:
    void invert();

    // std::nearbyint, without its library call in the common case: differences of two points in
    // the cell have |s| < 1 (ties go to 0 in both).
    static double nearest_integer(const double s)
    {
      if (std::abs(s) < 1.5)
        return double(int(s > 0.5) - int(s < -0.5));
      return std::nearbyint(s);
    }

    double h00 = 1, h10 = 0, h01 = 0, h11 = 1; // h = [a b]
    double x0 = 0, y0 = 0;
    double i00 = 1, i01 = 0, i10 = 0, i11 = 1; // h⁻¹
    bool   diagonal = true;                     // h diagonal: rectangular()
    double gamma_dot = 0;                       // shear rate of the streaming velocity
  };
} // namespace softpack
