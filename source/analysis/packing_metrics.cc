#include <softpack/analysis/packing_metrics.h>

#include <cmath>

namespace softpack
{
  std::array<double, 3> love_weber_stress(const ContactNetwork &net)
  {
    double sxx = 0, syy = 0, sxy = 0, syx = 0;
    for (const auto &c : net.contacts)
      {
        const auto &bi = net.bodies[c.i];
        double      lx, ly;
        if (c.j >= 0)
          {
            // The branch vector; in a periodic box, its minimum image.
            const Vector2 l = net.periodic.difference({{net.bodies[c.j].x, net.bodies[c.j].y}}, {{bi.x, bi.y}});
            lx = l[0];
            ly = l[1];
          }
        else
          {
            lx = c.x - bi.x;
            ly = c.y - bi.y;
          }
        sxx += lx * c.fx;
        syy += ly * c.fy;
        sxy += lx * c.fy;
        syx += ly * c.fx;
      }
    const double a = net.area();
    return {{sxx / a, syy / a, 0.5 * (sxy + syx) / a}};
  }

  std::array<double, 2> principal_values(const std::array<double, 3> &s)
  {
    const double mean = 0.5 * (s[0] + s[1]);
    const double r    = std::hypot(0.5 * (s[0] - s[1]), s[2]);
    return {{mean + r, mean - r}};
  }

  PackingMetrics compute_packing_metrics(const ContactNetwork &net, const double threshold)
  {
    PackingMetrics m;
    const std::size_t n = net.bodies.size();
    double solid = 0, diameters = 0;
    for (const auto &b : net.bodies)
      {
        solid += b.area;
        diameters += 2 * b.radius;
      }
    m.phi           = solid / net.area();
    m.mean_diameter = n ? diameters / n : 0;

    // Contacts that bear force, and the count per body.
    std::vector<std::size_t> bearing;
    std::vector<unsigned int> count(n, 0);
    double overlap_sum = 0;
    for (std::size_t k = 0; k < net.contacts.size(); ++k)
      {
        const auto &c = net.contacts[k];
        if (c.normal_force <= threshold)
          continue;
        bearing.push_back(k);
        overlap_sum += c.overlap;
        ++count[c.i];
        if (c.j >= 0)
          ++count[c.j];
      }
    m.n_force_bearing = bearing.size();
    m.mean_overlap    = bearing.empty() ? 0 : overlap_sum / bearing.size();

    // Adjacency of body-body contacts, to remove rattlers repeatedly.
    std::vector<std::size_t> offset(n + 1, 0), adjacent;
    for (const auto k : bearing)
      if (net.contacts[k].j >= 0)
        {
          ++offset[net.contacts[k].i + 1];
          ++offset[net.contacts[k].j + 1];
        }
    for (std::size_t i = 1; i <= n; ++i)
      offset[i] += offset[i - 1];
    adjacent.resize(offset[n]);
    {
      std::vector<std::size_t> fill(offset.begin(), offset.end() - 1);
      for (const auto k : bearing)
        if (net.contacts[k].j >= 0)
          {
            adjacent[fill[net.contacts[k].i]++] = net.contacts[k].j;
            adjacent[fill[net.contacts[k].j]++] = net.contacts[k].i;
          }
    }
    m.rattler.assign(n, 0);
    std::vector<std::size_t> queue;
    for (std::size_t i = 0; i < n; ++i)
      if (count[i] < 2)
        {
          m.rattler[i] = 1;
          queue.push_back(i);
        }
    while (!queue.empty())
      {
        const std::size_t i = queue.back();
        queue.pop_back();
        for (std::size_t a = offset[i]; a < offset[i + 1]; ++a)
          {
            const std::size_t j = adjacent[a];
            if (m.rattler[j])
              continue;
            if (--count[j] < 2)
              {
                m.rattler[j] = 1;
                queue.push_back(j);
              }
          }
      }

    unsigned long ends = 0; // contact ends on non-rattlers
    for (const auto k : bearing)
      {
        const auto &c = net.contacts[k];
        if (c.j < 0)
          ends += !m.rattler[c.i];
        else if (!m.rattler[c.i] && !m.rattler[c.j])
          ends += 2;
      }
    for (const char r : m.rattler)
      m.n_rattlers += r;
    const std::size_t n_kept = n - m.n_rattlers;
    m.z         = n_kept ? double(ends) / n_kept : 0;
    m.eta       = n ? double(m.n_rattlers) / n : 0;
    m.phi_prime = (1 - m.eta) * m.phi;

    m.stress             = love_weber_stress(net);
    const auto principal = principal_values(m.stress);
    m.stress_major       = principal[0];
    m.stress_minor       = principal[1];
    return m;
  }
} // namespace softpack
