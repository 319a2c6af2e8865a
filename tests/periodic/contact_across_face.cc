// A contact across the faces of a periodic cell is the same contact as inside it: two discs in
// contact (approaching, sliding and spinning, so that the normal dashpot and the tangential
// spring work) are stepped inside a periodic cell, across its x face, across its corner, and
// between far walls; forces, torques, relative motion and the contacts' stress must agree to
// round-off (inside the cell: bit for bit with the walled solver). Also: the discs stay wrapped
// in the cell, the network carries the box, the stress the servo reads is the network's
// Love–Weber stress, a cell narrower than twice the pair cutoff is refused, and a sheared cell
// (the minimum image by fractional coordinates: what simple shear will need) gives the same
// contact across its top face.
#include <softpack/analysis/packing_metrics.h>
#include <softpack/base/input_error.h>
#include <softpack/contact/contact_law.h>
#include <softpack/dynamics/dem_solver.h>
#include <softpack/dynamics/time_step.h>
#include <softpack/scene/periodic_cell.h>

#include "../checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

using namespace softpack;
using softpack_tests::check;
using softpack_tests::check_below;

namespace
{
  const double r = 0.0025, side = 12 * r, skin = 0.1 * r;

  ContactLaw law()
  {
    ContactLaw l;
    l.normal_stiffness     = 1e10;
    l.tangential_stiffness = 0.9e10;
    l.friction             = 0.3;
    l.damping_ratio        = ContactLaw::damping_ratio_from_restitution(0.5);
    return l;
  }

  // Two discs in contact, the pair's midpoint at (mx, my), stepped under a small affine
  // compression (a small step: the contact lasts about 40 of them); @p periodic: in the cell
  // [0, side)², else between walls a cell away.
  struct Pair
  {
    DiscSystem                 discs;
    Domain                     domain;
    PeriodicCell               cell;
    std::unique_ptr<DemSolver> solver;

    /** @p shear: b = (shear·side, side), a sheared cell (what simple shear will make of it). */
    Pair(const double mx, const double my, const bool periodic, const double shear = 0)
    {
      discs.resize(2);
      discs.set_disc(0, r, 2500);
      discs.set_disc(1, 0.8 * r, 2500);
      const double d = 1.8 * r - 2e-7, ux = 0.8, uy = 0.6; // centre distance, direction
      discs.x  = {mx - 0.5 * d * ux, mx + 0.5 * d * ux};
      discs.y  = {my - 0.5 * d * uy, my + 0.5 * d * uy};
      discs.vx = {0.02, -0.03}; // approaching at 0.049 m/s, sliding at 0.018 m/s
      discs.vy = {-0.015, -0.03};
      discs.omega = {3.0, -5.0};
      domain = periodic ? Domain{0, side, 0, side} : Domain{-side, 2 * side, -side, 2 * side};
      const auto l  = law();
      const auto ts = estimate_time_step(discs.mass[1], l.normal_stiffness, l.tangential_stiffness, l.damping_ratio, 0.02);
      solver = std::make_unique<DemSolver>(discs, domain, l, 0.0, ts.step, skin);
      if (periodic)
        {
          cell = shear == 0 ? PeriodicCell::rectangle(domain) : PeriodicCell(side, 0, shear * side, side, 0, 0);
          solver->set_periodic_cell(cell);
        }
      solver->initialise();
    }

    void steps(const unsigned int n)
    {
      for (unsigned int k = 0; k < n; ++k)
        solver->step(20.0, 10.0); // affine compression: the cell (or the walls) shrinks
    }

    // Branch vector from disc 0 to disc 1 (its minimum image in the cell).
    std::array<double, 2> branch() const
    {
      double dx = discs.x[1] - discs.x[0], dy = discs.y[1] - discs.y[0];
      if (solver->periodic_cell())
        solver->periodic_cell()->minimum_image(dx, dy);
      return {{dx, dy}};
    }
  };

  // Largest difference of the forces and torques of two pairs over the largest force (torques
  // as forces at the radius).
  double force_difference(const Pair &a, const Pair &b)
  {
    double diff = 0, scale = 0;
    for (unsigned int i = 0; i < 2; ++i)
      {
        diff  = std::max({diff, std::abs(a.discs.fx[i] - b.discs.fx[i]), std::abs(a.discs.fy[i] - b.discs.fy[i]),
                          std::abs(a.discs.torque[i] - b.discs.torque[i]) / r});
        scale = std::max({scale, std::hypot(a.discs.fx[i], a.discs.fy[i])});
      }
    return diff / scale;
  }

  // Both discs at fractional coordinates in [0, 1)².
  bool inside(const Pair &p)
  {
    bool ok = true;
    for (unsigned int i = 0; i < 2; ++i)
      {
        double sa, sb;
        p.cell.fractional(p.discs.x[i] - p.cell.origin_x(), p.discs.y[i] - p.cell.origin_y(), sa, sb);
        ok = ok && sa >= 0 && sa < 1 && sb >= 0 && sb < 1;
      }
    return ok;
  }
} // namespace

int main()
{
  std::printf("# Two discs in contact inside a periodic cell and between walls, no strain: the same bits\n");
  {
    Pair walls(0.5 * side, 0.5 * side, false), middle(0.5 * side, 0.5 * side, true);
    for (unsigned int k = 0; k < 20; ++k)
      {
        walls.solver->step(0, 0);
        middle.solver->step(0, 0);
      }
    check("the pair is in contact (normal force / (k_n 2e-7 m))",
          std::hypot(middle.discs.fx[1], middle.discs.fy[1]) / (1e10 * 2e-7), 1.0, 0.9);
    check("|forces and torques, periodic - walls| / force", force_difference(middle, walls), 0, 0);
    check("the tangential spring is loaded (xi != 0)", middle.solver->neighbours().history.at(0) != 0, 1, 0);
    check("|springs, periodic - walls|", std::abs(middle.solver->neighbours().history[0] - walls.solver->neighbours().history[0]), 0, 0);
  }

  std::printf("# The same pair inside the cell, across its x face and across its corner, under a compression of the cell\n");
  Pair middle(0.5 * side, 0.5 * side, true), face(0.0, 0.5 * side, true), corner(side, side, true);
  check("across the face: the pair is in the list", face.solver->neighbours().n_pairs(), 1, 0);
  check("across the corner: the pair is in the list", corner.solver->neighbours().n_pairs(), 1, 0);
  check("across the face, at the start: |forces - inside| / force < 1e-12", force_difference(face, middle) < 1e-12, 1, 0);
  const unsigned int n = 20;
  middle.steps(n);
  face.steps(n);
  corner.steps(n);
  check("after the steps, still in contact", middle.solver->network().contacts.size(), 1, 0);
  check("the cell shrank (side / initial side)", middle.cell.a_x() / side, std::pow(1 - 20.0 * middle.solver->time_step(), n), 1e-12);
  for (const auto &[name, p] : {std::pair<const char *, const Pair *>{"face", &face}, {"corner", &corner}})
    {
      const std::string w = std::string("across the ") + name + ": ";
      // Round-off: the positions differ by whole cell sides, ~10 r against branches of ~2 r.
      check((w + "|forces and torques - inside| / force < 1e-9").c_str(), force_difference(*p, middle) < 1e-9, 1, 0);
      const auto   b = p->branch(), c = middle.branch();
      check((w + "|branch vector - inside| / r < 1e-12").c_str(), std::hypot(b[0] - c[0], b[1] - c[1]) / r < 1e-12, 1, 0);
      check((w + "|spring - inside| / |spring| < 1e-9").c_str(),
            std::abs(p->solver->neighbours().history[0] - middle.solver->neighbours().history[0]) /
                std::abs(middle.solver->neighbours().history[0]) < 1e-9, 1, 0);
      check((w + "stress_xx / inside").c_str(), p->solver->wall_stress_xx() / middle.solver->wall_stress_xx(), 1, 1e-9);
      check((w + "stress_yy / inside").c_str(), p->solver->wall_stress_yy() / middle.solver->wall_stress_yy(), 1, 1e-9);
      check((w + "affine stiffness xx / inside").c_str(), p->solver->affine_stiffness_xx() / middle.solver->affine_stiffness_xx(), 1, 1e-9);
      check((w + "both discs wrapped into the cell").c_str(), inside(*p), 1, 0);
      const ContactNetwork net = p->solver->network();
      check((w + "the network has the contact, no wall contact").c_str(), net.contacts.size() == 1 && net.contacts[0].j == 1, 1, 0);
      check((w + "the network carries the periodic box (lx / side)").c_str(), net.periodic.enabled ? net.periodic.lx / p->cell.a_x() : 0, 1, 0);
      const auto &k = net.contacts.at(0);
      check((w + "the contact point lies in the cell").c_str(),
            k.x >= net.periodic.x0 && k.x < net.periodic.x0 + net.periodic.lx && k.y >= net.periodic.y0 &&
              k.y < net.periodic.y0 + net.periodic.ly, 1, 0);
      const auto lw = love_weber_stress(net);
      check((w + "Love-Weber of the network xx / the servo's stress").c_str(), lw[0] / p->solver->wall_stress_xx(), 1, 1e-12);
      check((w + "Love-Weber of the network yy / the servo's stress").c_str(), lw[1] / p->solver->wall_stress_yy(), 1, 1e-12);
    }
  std::printf("# A sheared cell, b = (0.3 side, side): the pair across its top face, the image shifted by b\n");
  {
    Pair sheared(0.65 * side, side, true, 0.3), inside_again(0.5 * side, 0.5 * side, true);
    check("the pair is in the list", sheared.solver->neighbours().n_pairs(), 1, 0);
    sheared.steps(n);
    inside_again.steps(n);
    check("|forces and torques - rectangle, inside| / force < 1e-9", force_difference(sheared, inside_again) < 1e-9, 1, 0);
    const auto b = sheared.branch(), c = inside_again.branch();
    check("|branch vector - rectangle, inside| / r < 1e-12", std::hypot(b[0] - c[0], b[1] - c[1]) / r < 1e-12, 1, 0);
    check("stress_xx / rectangle, inside", sheared.solver->wall_stress_xx() / inside_again.solver->wall_stress_xx(), 1, 1e-9);
    check("both discs wrapped into the sheared cell", inside(sheared), 1, 0);
    check("b_x after the compression / (0.3 side (1 - 20 dt)^n)",
          sheared.cell.b_x() / (0.3 * side * std::pow(1 - 20.0 * sheared.solver->time_step(), n)), 1, 1e-12);
  }

  std::printf("# Compression positive: a compressed contact gives sigma_xx, sigma_yy > 0\n");
  check("sigma_xx > 0 and sigma_yy > 0", middle.solver->wall_stress_xx() > 0 && middle.solver->wall_stress_yy() > 0, 1, 0);

  std::printf("# A cell narrower than twice the pair cutoff (2 d_max + 2 skin) is refused\n");
  {
    DiscSystem d;
    d.resize(2);
    d.set_disc(0, r, 2500);
    d.set_disc(1, r, 2500);
    d.x = {r, 2.5 * r};
    d.y = {r, r};
    Domain       box{0, 4 * r + skin, 0, 10 * r};
    PeriodicCell cell = PeriodicCell::rectangle(box);
    DemSolver    s(d, box, law(), 0, 1e-7, skin);
    s.set_periodic_cell(cell);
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
