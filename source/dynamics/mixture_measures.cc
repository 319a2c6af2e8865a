// What a mixture's state measures (MixtureSolver): kinetic energies, the contact network, the
// sphericities, the no-pass-through check, and the view of the state for snapshots.
#include <softpack/contact/boundary_circle.h>
#include <softpack/base/input_error.h>
#include <softpack/dynamics/mixture_solver.h>
#include <softpack/scene/periodic_cell.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace softpack
{
  std::vector<double> MixtureSolver::kinetic_energies() const
  {
    std::vector<double> ke(discs.size(), 0.0);
    const std::size_t nn = soft.shape().n_nodes();
    for (std::size_t i = 0; i < discs.size(); ++i)
      if (soft_index[i] < 0)
        ke[i] = 0.5 * discs.mass[i] * (discs.vx[i] * discs.vx[i] + discs.vy[i] * discs.vy[i]) +
                0.5 * discs.omega[i] * discs.omega[i] / discs.inv_inertia[i];
      else
        for (std::size_t k = soft.first_node(soft_index[i]), e = k + nn; k < e; ++k)
          ke[i] += 0.5 * soft.mass[k] * (soft.vx[k] * soft.vx[k] + soft.vy[k] * soft.vy[k]);
    return ke;
  }

  ContactNetwork MixtureSolver::network() const
  {
    ContactNetwork net;
    net.domain = domain;
    if (cell)
      {
        // The analysis' box: a rectangle, or a Lees–Edwards cell (b tilted by b_x; a along x).
        if (cell->a_y() != 0)
          throw InputError("the contact network of a periodic cell with a tilted a (a_y != 0) is not written yet");
        net.periodic = PeriodicBox{true, cell->a_x(), cell->b_y(), cell->origin_x(), cell->origin_y(), cell->b_x()};
      }
    for (std::size_t i = 0; i < discs.size(); ++i)
      {
        const double area = soft_index[i] < 0 ? M_PI * discs.radius[i] * discs.radius[i] : soft.area(soft_index[i]);
        net.bodies.push_back({discs.x[i], discs.y[i], area, bound_r[i], soft_index[i] >= 0});
      }
    // Records of one pair are contiguous, except those with walls: aggregate by (lo, hi).
    std::vector<std::size_t> order(records.size());
    for (std::size_t k = 0; k < order.size(); ++k)
      order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const auto &ra = records[a], &rb = records[b];
      return ra.lo != rb.lo ? ra.lo < rb.lo : ra.hi < rb.hi;
    });
    for (std::size_t a = 0; a < order.size();)
      {
        const auto &r0 = records[order[a]];
        double fx = 0, fy = 0, fn = 0, px = 0, py = 0, ov = 0;
        std::size_t b = a;
        for (; b < order.size() && records[order[b]].lo == r0.lo && records[order[b]].hi == r0.hi; ++b)
          {
            const auto &r = records[order[b]];
            fx += r.fx, fy += r.fy, fn += r.fn;
            double x = r.x, y = r.y;
            if (cell) // the points of one pair may lie beside either body's image: all beside lo's
              {
                double tx, ty;
                cell->image_shift(x - bound_x[r0.lo], y - bound_y[r0.lo], tx, ty);
                x += tx, y += ty;
              }
            px += r.fn * x, py += r.fn * y;
            ov = std::max(ov, r.overlap);
          }
        a = b;
        if (fn <= 0)
          continue;
        double cx = px / fn, cy = py / fn;
        if (cell) // the contact point in the cell
          cell->wrap(cx, cy);
        net.contacts.push_back({r0.lo, r0.hi, cx, cy, fx, fy, fn, ov});
      }
    return net;
  }

  std::vector<double> MixtureSolver::sphericities() const
  {
    std::vector<double> o(soft.n_bodies());
    for (std::size_t b = 0; b < soft.n_bodies(); ++b)
      {
        const double l = soft.perimeter(b);
        o[b] = 4 * M_PI * soft.area(b) / (l * l);
      }
    return o;
  }

  double MixtureSolver::max_interpenetration() const
  {
    const auto &tpl = soft.shape();
    const std::size_t nb = tpl.boundary_nodes.size();
    double worst = 0;
    for (std::size_t b = 0; b < soft.n_bodies(); ++b)
      for (std::size_t ka = 0; ka < nb; ++ka)
        {
          const std::size_t k = soft.first_node(b) + tpl.boundary_nodes[ka];
          for (std::size_t j = 0; j < discs.size(); ++j)
            {
              if (soft_index[j] == int(b))
                continue;
              // The node's image beside body j (periodic cell), else the node.
              double px = soft.x[k], py = soft.y[k], tx = 0, ty = 0;
              if (cell)
                cell->image_shift(bound_x[body_of_soft[b]] - bound_x[j], bound_y[body_of_soft[b]] - bound_y[j], tx, ty);
              px += tx, py += ty;
              if (soft_index[j] < 0)
                {
                  worst = std::max(worst, discs.radius[j] - std::hypot(px - discs.x[j], py - discs.y[j]));
                  // The disc bulging through the segment from this node to the next.
                  const std::size_t q = soft.first_node(b) + tpl.boundary_nodes[(ka + 1) % nb];
                  double t, d2;
                  closest_on_segment(discs.x[j], discs.y[j], px, py, soft.x[q] + tx, soft.y[q] + ty, t, d2);
                  worst = std::max(worst, discs.radius[j] - std::sqrt(d2));
                  continue;
                }
              // Inside the other body's boundary polygon (crossing number)? Depth: distance to it.
              const std::size_t o = soft.first_node(soft_index[j]);
              bool   inside = false;
              double d2_min = std::numeric_limits<double>::max();
              for (std::size_t kb = 0; kb < nb; ++kb)
                {
                  const std::size_t p = o + tpl.boundary_nodes[kb], q = o + tpl.boundary_nodes[(kb + 1) % nb];
                  const double ax = soft.x[p], ay = soft.y[p], bx = soft.x[q], by = soft.y[q];
                  if ((ay > py) != (by > py) && px < ax + (py - ay) * (bx - ax) / (by - ay))
                    inside = !inside;
                  double t, d2;
                  closest_on_segment(px, py, ax, ay, bx, by, t, d2);
                  d2_min = std::min(d2_min, d2);
                }
              if (inside)
                worst = std::max(worst, std::sqrt(d2_min));
            }
        }
    return worst;
  }

  std::optional<SoftBodyMeasures> MixtureSolver::soft_measures() const
  {
    return SoftBodyMeasures{soft.n_bodies(), soft.shape().n_nodes(), sphericities()};
  }

  std::string MixtureSolver::instability() const
  {
    if (min_j > 0)
      return "";
    return "soft body " + std::to_string(min_j_body) + " has an inverted element (J = " + std::to_string(min_j) +
           "): lower the Compression/Maximum strain rate or the Soft bodies/Safety factor";
  }

  PackingState MixtureSolver::state() const
  {
    PackingState st{discs, domain, {}, {}, {}, {}, cell};
    // The loaded springs of disc–disc pairs, by pair.
    std::vector<std::pair<std::uint64_t, double>> loaded;
    for (const auto &[key, xi] : springs.all())
      if (!spring_key::is_point(key) && xi != 0)
        loaded.emplace_back(key, xi);
    std::sort(loaded.begin(), loaded.end());
    for (const auto &[key, xi] : loaded)
      {
        st.history_first.push_back(spring_key::first(key));
        st.history_second.push_back(spring_key::second(key));
        st.history.push_back(xi);
      }
    // The nodes, each with its body's id.
    for (std::size_t b = 0; b < soft.n_bodies(); ++b)
      for (std::size_t k = 0; k < soft.shape().n_nodes(); ++k)
        st.nodes.body.push_back(body_of_soft[b]);
    st.nodes.x = soft.x, st.nodes.y = soft.y, st.nodes.vx = soft.vx, st.nodes.vy = soft.vy;
    for (const auto k : soft.shape().boundary_nodes)
      st.nodes.boundary.push_back(k);
    return st;
  }

  std::vector<std::pair<std::string, double>> MixtureSolver::timings() const
  {
    return {{"contacts", timers[0]}, {"soft forces", timers[1]}, {"hard forces", timers[2]}, {"integration", timers[3]}};
  }
} // namespace softpack
