#include <softpack/analysis/contact_network.h>
#include <softpack/contact/contact_law.h>
#include <softpack/dynamics/wall_contacts.h>
#include <softpack/scene/disc_system.h>
#include <softpack/scene/domain.h>

#include <algorithm>
#include <cmath>

namespace softpack
{
  void append_wall_contacts(ContactNetwork &net, const DiscSystem &discs, const Domain &domain, const ContactLaw &law)
  {
    const double k_n = law.normal_stiffness;
    for (std::size_t i = 0; i < discs.size(); ++i)
      {
        const double r   = discs.radius[i];
        const double c_i = 2 * law.damping_ratio * std::sqrt(k_n * discs.mass[i]);
        auto add = [&](int wall, double overlap, double v_normal, double nwx, double nwy) {
          if (overlap <= 0)
            return;
          const double f = std::max(0.0, k_n * overlap - c_i * v_normal);
          if (f <= 0)
            return;
          const double l = r - 0.5 * overlap; // centre to the middle of the overlap
          net.contacts.push_back({int(i), wall, discs.x[i] - l * nwx, discs.y[i] - l * nwy, -f * nwx, -f * nwy, f,
                                  overlap});
        };
        add(wall_left, r - (discs.x[i] - domain.x_min), discs.vx[i], 1, 0);
        add(wall_right, r - (domain.x_max - discs.x[i]), -discs.vx[i], -1, 0);
        add(wall_bottom, r - (discs.y[i] - domain.y_min), discs.vy[i], 0, 1);
        add(wall_top, r - (domain.y_max - discs.y[i]), -discs.vy[i], 0, -1);
      }
  }
} // namespace softpack
