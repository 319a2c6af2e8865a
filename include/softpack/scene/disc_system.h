#pragma once

#include <cstddef>
#include <vector>

namespace softpack
{
  /**
   * @brief The rigid discs, stored as one array per quantity (structure of arrays) so the
   * force and integration loops stream through memory.
   *
   * Two translations and one rotation per disc; masses and inertia are per unit thickness.
   */
  struct DiscSystem
  {
    std::vector<double> x, y;       // centre [m]
    std::vector<double> vx, vy;     // velocity [m/s]
    std::vector<double> omega;      // angular velocity [rad/s], anticlockwise positive
    std::vector<double> theta;      // rotation angle [rad]
    std::vector<double> fx, fy, torque;
    std::vector<double> radius, mass, inv_mass, inv_inertia;
    std::vector<char>   soft; // flagged soft by the scene (simulated as soft bodies by a later module)

    std::size_t size() const { return x.size(); }

    void resize(std::size_t n)
    {
      for (auto *v : {&x, &y, &vx, &vy, &omega, &theta, &fx, &fy, &torque, &radius, &mass, &inv_mass,
                      &inv_inertia})
        v->assign(n, 0.0);
      soft.assign(n, 0);
    }

    /** Sets radius-dependent quantities from the radius and the density (disc: I = m r²/2). */
    void set_disc(std::size_t i, double r, double density);

    double total_area() const;

    /** Renumbers the discs: disc k becomes the old disc order[k] (every field moves with it). */
    void renumber(const std::vector<std::size_t> &order);
  };
} // namespace softpack
