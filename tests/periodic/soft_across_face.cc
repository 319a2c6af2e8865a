// Soft bodies across the faces of a periodic cell (MixtureSolver with set_periodic_cell): a
// scene of two soft FE discs and a hard disc, all three pressed together, approaching, sliding
// and with friction, is stepped under a small affine compression
//  - between far walls and inside the cell, away from its faces: the same bits;
//  - with the soft body's centroid on the cell's corner, so that it straddles the corner and the
//    disc and the other soft body lie across the faces from it.
// Across the corner every body keeps its area and shape (nodes unwrapped about the body, the
// body wrapped as a whole), the forces on every node and on the disc equal those inside the
// cell to round-off, the contacts' Love–Weber stress (what the servo reads) equals the inside
// one and the network's, the centroids stay in the cell and the network carries the box with
// its contact points in the cell; the same with the contacts at the faces' Gauss points
// (Contact integration = faces), and across the top face of a sheared cell. Last, a cell narrower than twice the broad phase's cutoff is
// refused with a message.
#include <softpack/analysis/packing_metrics.h>
#include <softpack/base/input_error.h>
#include <softpack/dynamics/mixture_solver.h>
#include <softpack/material/neo_hookean.h>
#include <softpack/scene/periodic_cell.h>
#include <softpack/soft/soft_body_template.h>

#include "../checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

using namespace softpack;
using softpack_tests::check;

namespace
{
  const double R = 0.0025, rho = 2500, E = 5e6, nu = 0.495, k_n = 1e10, side = 12 * R;

  MixtureSolver::Settings settings(const NeoHookean &law, const bool faces = false)
  {
    MixtureSolver::Settings s;
    s.law.normal_stiffness     = k_n;
    s.law.tangential_stiffness = 0.9 * k_n;
    s.law.friction             = 0.3;
    s.law.damping_ratio        = 0.2;
    s.line_stiffness           = k_n / (2 * R);
    s.soft_contact_modulus     = E / (1 - nu * nu);
    s.mass_damping             = 0;
    s.internal_damping         = 2 * 0.5 * std::sqrt(law.shear_modulus() / rho) / R;
    s.skin                     = 0.1 * 2 * R;
    s.face_contacts            = faces;
    s.time_step                = 2e-8; // a fiftieth of the soft limit of these Q2 bodies with the node penalty
    return s;
  }

  // The direction of the template's boundary node nearest the angle @p theta: a disc there
  // touches the polygon at a node (between nodes, the polygon lies inside the circle).
  std::array<double, 2> node_direction(const SoftBodyTemplate &tpl, const double theta)
  {
    double best = 10, ux = 1, uy = 0;
    for (const unsigned int k : tpl.boundary_nodes)
      {
        const double a = std::atan2(tpl.reference_y[k], tpl.reference_x[k]);
        const double e = std::abs(std::remainder(a - theta, 2 * M_PI));
        if (e < best)
          best = e, ux = std::cos(a), uy = std::sin(a);
      }
    return {{ux, uy}};
  }

  // Soft body 0 at (mx, my); the hard disc 1 pressed against it at its boundary node nearest
  // 40°, overlap 5e-5 m (1 % of D: the disc's midpoint rule points, off the node along segments
  // 11° off the circle, are inside too); soft body 2 along 125° (10° off a node of either body,
  // so that a node meets the inside of a segment, not a tie of two), the circles overlapping by
  // 1.5e-4 m (the polygons' by about 6e-5 m); @p periodic: in the cell [0, side)², else between walls a cell away.
  struct Scene
  {
    const SoftBodyTemplate &shape;
    DiscSystem              discs;
    Domain                  domain;
    PeriodicCell            cell;
    SoftBodies              soft;
    std::vector<int>        soft_index{0, -1, 1};
    std::unique_ptr<MixtureSolver> solver;

    /** @p tilt: b = (tilt·side, side), a sheared cell (what simple shear makes of it). */
    Scene(const SoftBodyTemplate &tpl, const NeoHookean &law, const double mx, const double my, const bool periodic,
          const bool faces = false, const double tilt = 0)
      : shape(tpl)
      , soft(tpl, law, rho)
    {
      discs.resize(3);
      discs.set_disc(0, R, rho);
      discs.set_disc(1, 0.8 * R, rho);
      discs.set_disc(2, R, rho);
      discs.soft = {1, 0, 1};
      const double d1 = 1.8 * R - 5e-5, d2 = 2 * R - 1.5e-4;
      const auto   u1 = node_direction(tpl, 40 * M_PI / 180);
      const double u2[2] = {std::cos(125 * M_PI / 180), std::sin(125 * M_PI / 180)};
      discs.x  = {mx, mx + u1[0] * d1, mx + u2[0] * d2};
      discs.y  = {my, my + u1[1] * d1, my + u2[1] * d2};
      soft.add_body(discs.x[0], discs.y[0], R);
      soft.add_body(discs.x[2], discs.y[2], R);
      // Approaching and sliding: body 0 moves right, the disc spins, body 2 moves down-right.
      for (std::size_t k = 0; k < soft.n_nodes(); ++k)
        {
          const bool first = k < shape.n_nodes();
          soft.vx[k] = first ? 0.03 : 0.02;
          soft.vy[k] = first ? 0.01 : -0.03;
        }
      discs.vx    = {0, -0.02, 0};
      discs.vy    = {0, -0.01, 0};
      discs.omega = {0, 40.0, 0};
      domain      = periodic ? Domain{0, side, 0, side} : Domain{-side, 2 * side, -side, 2 * side};
      solver      = std::make_unique<MixtureSolver>(discs, soft, soft_index, domain, settings(law, faces));
      if (periodic)
        {
          cell = tilt == 0 ? PeriodicCell::rectangle(domain) : PeriodicCell(side, 0, tilt * side, side, 0, 0);
          solver->set_periodic_cell(cell);
        }
      solver->initialise();
    }

    /** @p strained: under an affine compression (the cell or the walls shrink). */
    void steps(const unsigned int n, const bool strained = true)
    {
      for (unsigned int k = 0; k < n; ++k)
        solver->step(strained ? 20.0 : 0.0, strained ? 10.0 : 0.0);
    }

    /** Node k of soft body b relative to its centroid. */
    std::array<double, 2> relative(const std::size_t b, const std::size_t k) const
    {
      const std::size_t i = b == 0 ? 0 : 2, n = soft.first_node(b) + k;
      return {{soft.x[n] - discs.x[i], soft.y[n] - discs.y[i]}};
    }
  };

  // Largest difference of the forces on every node and on the disc over the largest one.
  double force_difference(const Scene &a, const Scene &b)
  {
    double diff = 0, scale = 0;
    const auto &fa = a.solver->node_forces_x(), &ga = a.solver->node_forces_y();
    const auto &fb = b.solver->node_forces_x(), &gb = b.solver->node_forces_y();
    for (std::size_t k = 0; k < fa.size(); ++k)
      {
        diff  = std::max({diff, std::abs(fa[k] - fb[k]), std::abs(ga[k] - gb[k])});
        scale = std::max(scale, std::hypot(fa[k], ga[k]));
      }
    diff = std::max({diff, std::abs(a.discs.fx[1] - b.discs.fx[1]), std::abs(a.discs.fy[1] - b.discs.fy[1]),
                     std::abs(a.discs.torque[1] - b.discs.torque[1]) / R});
    scale = std::max(scale, std::hypot(a.discs.fx[1], a.discs.fy[1]));
    return diff / scale;
  }

  // Largest difference of the node positions about their centroids over R.
  double shape_difference(const Scene &a, const Scene &b)
  {
    double diff = 0;
    for (std::size_t body = 0; body < 2; ++body)
      for (std::size_t k = 0; k < a.shape.n_nodes(); ++k)
        {
          const auto p = a.relative(body, k), q = b.relative(body, k);
          diff = std::max(diff, std::hypot(p[0] - q[0], p[1] - q[1]));
        }
    return diff / R;
  }

  bool in_cell(const PeriodicCell &c, const double x, const double y)
  {
    double sa, sb;
    c.fractional(x - c.origin_x(), y - c.origin_y(), sa, sb);
    return sa >= 0 && sa < 1 && sb >= 0 && sb < 1;
  }
} // namespace

int main()
{
  const NeoHookean       law(E, nu);
  const SoftBodyTemplate shape(1, 2);
  const unsigned int     n = 20; // of 2e-8 s: the contacts last about 60 (the node penalty on a node's mass)

  std::printf("# Inside the cell, away from its faces, and between far walls, no strain: the same bits\n");
  Scene walls(shape, law, 0.5 * side, 0.5 * side, false), still(shape, law, 0.5 * side, 0.5 * side, true);
  walls.steps(n, false);
  still.steps(n, false);
  check("the bodies touch (network contacts: 0-1, 0-2)", still.solver->network().contacts.size(), 2, 0);
  check("|node and disc forces, periodic - walls| / force", force_difference(still, walls), 0, 0);
  check("|soft nodes, periodic - walls| / R", shape_difference(still, walls), 0, 0);
  {
    bool same = walls.solver->histories().size() == still.solver->histories().size();
    for (std::size_t k = 0; same && k < walls.solver->histories().size(); ++k)
      same = walls.solver->histories()[k] == still.solver->histories()[k];
    check("the tangential springs, periodic = walls", same, 1, 0);
    check("some springs are loaded", walls.solver->histories().size() > 0, 1, 0);
  }

  std::printf("# Soft body 0 on the cell's corner, under a compression of the cell: it straddles the corner,\n"
              "# the disc and body 2 lie across faces from it; against the same scene inside the cell\n");
  Scene middle(shape, law, 0.5 * side, 0.5 * side, true), corner(shape, law, side, side, true);
  {
    // Body 0 is kept whole about its centroid, on whichever side of the corner that lies.
    double x_min = 1, x_max = -1, y_min = 1, y_max = -1;
    for (std::size_t k = 0; k < shape.n_nodes(); ++k)
      {
        x_min = std::min(x_min, corner.soft.x[k]), x_max = std::max(x_max, corner.soft.x[k]);
        y_min = std::min(y_min, corner.soft.y[k]), y_max = std::max(y_max, corner.soft.y[k]);
      }
    const auto across = [](const double lo, const double hi) { return (lo < 0 && hi > 0) || (lo < side && hi > side); };
    check("body 0's nodes lie across an x face and a y face", across(x_min, x_max) && across(y_min, y_max), 1, 0);
    check("the broad phase pairs 0-1 and 0-2", corner.solver->pairs().n_pairs(), 2, 0);
  }
  middle.steps(n);
  corner.steps(n);
  // Round-off: the positions differ by whole cell sides, 6 D against a contact of 2e-5 m.
  check("|node and disc forces - inside| / force < 1e-6", force_difference(corner, middle) < 1e-6, 1, 0);
  check("|soft nodes about their centroids - inside| / R < 1e-9", shape_difference(corner, middle) < 1e-9, 1, 0);
  check("area of body 0 / inside", corner.soft.area(0) / middle.soft.area(0), 1, 1e-12);
  check("area of body 2 / inside", corner.soft.area(1) / middle.soft.area(1), 1, 1e-12);
  check("area of body 0 / its reference pi R^2 (compressed a little)", corner.soft.area(0) / (M_PI * R * R), 1, 2e-2);
  check("stress_xx / inside", corner.solver->wall_stress_xx() / middle.solver->wall_stress_xx(), 1, 1e-6);
  check("stress_yy / inside", corner.solver->wall_stress_yy() / middle.solver->wall_stress_yy(), 1, 1e-6);
  check("affine stiffness xx / inside", corner.solver->affine_stiffness_xx() / middle.solver->affine_stiffness_xx(), 1, 1e-9);
  {
    bool inside = true;
    for (std::size_t i = 0; i < 3; ++i)
      inside = inside && in_cell(corner.cell, corner.discs.x[i], corner.discs.y[i]);
    check("every centroid (and the disc) in the cell", inside, 1, 0);
    const ContactNetwork net = corner.solver->network();
    check("the network: two contacts, none with a wall",
          net.contacts.size() == 2 && std::all_of(net.contacts.begin(), net.contacts.end(), [](const auto &c) { return c.j >= 0; }),
          1, 0);
    check("the network carries the periodic box (lx / a_x)", net.periodic.enabled ? net.periodic.lx / corner.cell.a_x() : 0, 1, 0);
    bool points_in = true;
    for (const auto &c : net.contacts)
      points_in = points_in && in_cell(corner.cell, c.x, c.y);
    check("every contact point in the cell", points_in, 1, 0);
    const auto lw = love_weber_stress(net), lw_in = love_weber_stress(middle.solver->network());
    check("Love-Weber of the network xx / the servo's stress", lw[0] / corner.solver->wall_stress_xx(), 1, 1e-9);
    check("Love-Weber of the network yy / the servo's stress", lw[1] / corner.solver->wall_stress_yy(), 1, 1e-9);
    check("Love-Weber of the network xy / inside", lw[2] / lw_in[2], 1, 1e-6);
    check("compression positive: sigma_xx, sigma_yy > 0", corner.solver->wall_stress_xx() > 0 && corner.solver->wall_stress_yy() > 0, 1, 0);
    check("max interpenetration / inside", corner.solver->max_interpenetration() / middle.solver->max_interpenetration(), 1, 1e-6);
  }

  std::printf("# Contact integration = faces (4 Gauss points per face): soft-disc at the face points, across the corner\n");
  {
    const SoftBodyTemplate curved(1, 2, 0, 4);
    Scene inside(curved, law, 0.5 * side, 0.5 * side, true, true), across(curved, law, side, side, true, true);
    inside.steps(n);
    across.steps(n);
    check("the bodies touch (network contacts: 0-1, 0-2)", across.solver->network().contacts.size(), 2, 0);
    check("|node and disc forces - inside| / force < 1e-6", force_difference(across, inside) < 1e-6, 1, 0);
    check("|soft nodes about their centroids - inside| / R < 1e-9", shape_difference(across, inside) < 1e-9, 1, 0);
    check("stress_xx / inside", across.solver->wall_stress_xx() / inside.solver->wall_stress_xx(), 1, 1e-6);
    check("stress_yy / inside", across.solver->wall_stress_yy() / inside.solver->wall_stress_yy(), 1, 1e-6);
  }

  std::printf("# A sheared cell, b = (0.3 side, side): body 0 on its top face, the images shifted by b\n");
  {
    Scene sheared(shape, law, 0.65 * side, side, true, false, 0.3);
    sheared.steps(n);
    check("the bodies touch (network contacts: 0-1, 0-2)", sheared.solver->network().contacts.size(), 2, 0);
    check("|node and disc forces - rectangle, inside| / force < 1e-6", force_difference(sheared, middle) < 1e-6, 1, 0);
    check("|soft nodes about their centroids - inside| / R < 1e-9", shape_difference(sheared, middle) < 1e-9, 1, 0);
    check("stress_xx / rectangle, inside", sheared.solver->wall_stress_xx() / middle.solver->wall_stress_xx(), 1, 1e-6);
    bool inside = true;
    for (std::size_t i = 0; i < 3; ++i)
      inside = inside && in_cell(sheared.cell, sheared.discs.x[i], sheared.discs.y[i]);
    check("every centroid in the sheared cell", inside, 1, 0);
  }

  std::printf("# A cell narrower than twice the broad phase's cutoff (2 bounding diameters + skin) is refused\n");
  {
    DiscSystem d;
    d.resize(2);
    d.set_disc(0, R, rho);
    d.set_disc(1, R, rho);
    d.soft = {1, 0};
    d.x    = {R, 3.5 * R};
    d.y    = {R, R};
    SoftBodies soft(shape, law, rho);
    soft.add_body(R, R, R);
    Domain        box{0, 4 * R, 0, 20 * R}; // 4 R < 2 (2 R + skin)
    PeriodicCell  c = PeriodicCell::rectangle(box);
    MixtureSolver s(d, soft, {0, -1}, box, settings(law));
    s.set_periodic_cell(c);
    std::string message;
    try
      {
        s.initialise();
      }
    catch (const InputError &e)
      {
        message = e.what();
      }
    std::printf("message: %s\n", message.c_str());
    check("refused with a message naming the cell", message.find("periodic cell") != std::string::npos, 1, 0);
  }
  return softpack_tests::report();
}
