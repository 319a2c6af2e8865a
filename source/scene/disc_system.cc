#include <softpack/scene/disc_system.h>

#include <cmath>

namespace softpack
{
  void DiscSystem::set_disc(const std::size_t i, const double r, const double density)
  {
    radius[i]      = r;
    mass[i]        = density * M_PI * r * r;
    inv_mass[i]    = 1.0 / mass[i];
    inv_inertia[i] = 2.0 / (mass[i] * r * r);
  }

  double DiscSystem::total_area() const
  {
    double a = 0;
    for (const double r : radius)
      a += M_PI * r * r;
    return a;
  }

  void DiscSystem::renumber(const std::vector<std::size_t> &order)
  {
    auto apply = [&](auto &v) {
      auto old = v;
      for (std::size_t k = 0; k < order.size(); ++k)
        v[k] = old[order[k]];
    };
    for (auto *v : {&x, &y, &vx, &vy, &omega, &theta, &fx, &fy, &torque, &radius, &mass, &inv_mass, &inv_inertia})
      apply(*v);
    apply(soft);
  }
} // namespace softpack
