#include <softpack/base/input_error.h>
#include <softpack/base/parallel.h>
#include <softpack/base/state_archive.h>
#include <softpack/contact/disc_pair_loop.h>
#include <softpack/contact/hookean_disc_law.h>
#include <softpack/dynamics/dem_solver.h>
#include <softpack/dynamics/disc_integration.h>
#include <softpack/dynamics/wall_contacts.h>
#include <softpack/scene/scene_archive.h>

#include <cmath>

namespace softpack
{
  namespace
  {
    constexpr std::size_t chunk_size = 512;
  }

  DemSolver::DemSolver(DiscSystem &d,
                       Domain &    dom,
                       const ContactLaw &l,
                       const double mass_damping,
                       const double time_step,
                       const double s)
    : discs(d)
    , domain(dom)
    , law(l)
    , pair_law(std::make_unique<DiscContactLawOf<HookeanDiscLaw>>("Hookean", HookeanDiscLaw{l}))
    , alpha(mass_damping)
    , dt(time_step)
    , skin(s)
    , every_disc(disc_integration::all(d.size()))
  {}

  void DemSolver::set_disc_contact_law(std::unique_ptr<DiscContactLaw> disc_law)
  {
    pair_law = std::move(disc_law);
  }

  void DemSolver::set_periodic_cell(PeriodicCell &c)
  {
    cell = &c;
    list.set_periodic(cell);
    domain = cell->bounding_box();
  }

  void DemSolver::initialise()
  {
    wrap_into_cell();
    list.build(discs, domain, skin);
    compute_forces();
  }

  void DemSolver::initialise(const std::vector<std::uint32_t> &first,
                             const std::vector<std::uint32_t> &second,
                             const std::vector<double> &       history)
  {
    wrap_into_cell();
    list.build(discs, domain, skin);
    for (std::size_t k = 0; k < history.size(); ++k)
      list.set_history(first[k], second[k], history[k]);
    compute_forces();
  }

  bool DemSolver::set_shear_rate(const double rate)
  {
    if (!cell || cell->a_y() != 0)
      return false;
    cell->set_shear_rate(rate);
    return true;
  }

  void DemSolver::sllod_half_kick()
  {
    const double g = 0.5 * cell->shear_rate() * dt;
    parallel::for_each_chunk(discs.size(), chunk_size, [&](std::size_t, std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i)
        discs.vx[i] -= g * discs.vy[i];
    });
  }

  void DemSolver::step(const double rate_x, const double rate_y)
  {
    const bool sheared = cell && cell->shear_rate() != 0;
    if (sheared)
      sllod_half_kick();
    disc_integration::kick_and_drift(discs, every_disc, dt);
    if (sheared)
      {
        // The streaming velocity over the step, about the cell's mid-height (where it is 0).
        const double g = cell->shear_rate() * dt, c_y = domain.centre_y();
        parallel::for_each_chunk(discs.size(), chunk_size, [&](std::size_t, std::size_t b, std::size_t e) {
          for (std::size_t i = b; i < e; ++i)
            discs.x[i] += g * (discs.y[i] - c_y);
        });
        cell->shear(g, c_y);
        list.apply_shear(g, c_y);
        cell->reduce_tilt(); // the same lattice: every pair's minimum image unchanged
        domain = cell->bounding_box();
      }
    if (rate_x != 0 || rate_y != 0)
      {
        const AffineStep affine(domain, rate_x, rate_y, dt);
        apply(affine);
        list.apply_affine(affine.sx, affine.sy, affine.cx, affine.cy);
      }
    wrap_into_cell();
    if (list.needs_rebuild(discs))
      list.build(discs, domain, skin);
    compute_forces();
    disc_integration::kick(discs, every_disc, dt);
    if (sheared)
      sllod_half_kick();
  }

  void DemSolver::scale_gas(const double scale)
  {
    apply(AffineStep::scaling(domain, scale));
    wrap_into_cell();
    list.build(discs, domain, skin);
    compute_forces();
  }

  void DemSolver::apply(const AffineStep &affine)
  {
    affine.apply(discs.x, discs.y);
    if (cell)
      {
        cell->scale(affine.sx, affine.sy, affine.cx, affine.cy);
        domain = cell->bounding_box();
      }
    else
      affine.apply(domain);
  }

  void DemSolver::wrap_into_cell()
  {
    if (!cell)
      return;
    parallel::for_each_chunk(discs.size(), chunk_size, [&](std::size_t, std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i)
        {
          const double x = discs.x[i], y = discs.y[i];
          cell->wrap(discs.x[i], discs.y[i]);
          if (discs.x[i] != x || discs.y[i] != y) // the list measures displacements from a reference: move it too
            list.shift_reference(i, discs.x[i] - x, discs.y[i] - y);
        }
    });
  }

  VelocityPower DemSolver::velocity_power() const
  {
    return disc_integration::velocity_power(discs, every_disc);
  }

  void DemSolver::steer_velocities(const double keep, const double toward)
  {
    disc_integration::steer(discs, every_disc, keep, toward);
  }

  void DemSolver::compute_forces()
  {
    // Pair forces from the disc–disc law: one virtual call per step, the law inlined in its
    // pair loop (disc_pair_loop.h); the affine stiffness in partial sums per chunk of pairs.
    DiscPairForces pairs{pair_fx, pair_fy, pair_tq_first, pair_tq_second, {}, {}};
    pair_law->pair_forces(discs, list, dt, pairs);
    const auto &chunk_stiffness = pairs.stiffness_sums;

    // Gather per disc in a fixed order; walls; mass-proportional damping.
    const std::size_t n = discs.size();
    const bool        periodic = cell != nullptr;
    std::vector<std::array<double, 6>> chunk_walls(parallel::n_chunks(n, chunk_size));
    const double k_n = law.normal_stiffness;
    const double c_wall = 2 * law.damping_ratio * std::sqrt(k_n);
    parallel::for_each_chunk(n, chunk_size, [&](std::size_t c, std::size_t b, std::size_t e) {
      std::array<double, 6> w{}; // four wall forces, two wall stiffness sums
      for (std::size_t i = b; i < e; ++i)
        {
          double fx = 0, fy = 0, tq = 0;
          list.gather(i, pair_fx, pair_fy, pair_tq_first, pair_tq_second, fx, fy, tq);
          const double r = discs.radius[i], c_i = c_wall * std::sqrt(discs.mass[i]);
          // Wall normal n_w points into the domain; f = k_n δ - c v·n_w, no adhesion.
          auto wall = [&](double overlap, double v_normal, double &f_out, double &k_out, double l) {
            if (overlap <= 0)
              return 0.0;
            const double f = std::max(0.0, k_n * overlap - c_i * v_normal);
            f_out += f;
            k_out += l * l;
            return f;
          };
          if (!periodic)
            {
              fx += wall(r - (discs.x[i] - domain.x_min), discs.vx[i], w[0], w[4], discs.x[i] - domain.x_min);
              fx -= wall(r - (domain.x_max - discs.x[i]), -discs.vx[i], w[1], w[4], domain.x_max - discs.x[i]);
              fy += wall(r - (discs.y[i] - domain.y_min), discs.vy[i], w[2], w[5], discs.y[i] - domain.y_min);
              fy -= wall(r - (domain.y_max - discs.y[i]), -discs.vy[i], w[3], w[5], domain.y_max - discs.y[i]);
            }
          discs.fx[i]     = fx - alpha * discs.mass[i] * discs.vx[i];
          discs.fy[i]     = fy - alpha * discs.mass[i] * discs.vy[i];
          discs.torque[i] = tq;
        }
      chunk_walls[c] = w;
    });

    std::array<double, 6> walls{};
    for (const auto &w : chunk_walls)
      for (unsigned int k = 0; k < 6; ++k)
        walls[k] += w[k];
    for (unsigned int k = 0; k < 4; ++k)
      wall_force[k] = walls[k];
    std::array<double, 2> ks{{walls[4], walls[5]}};
    for (const auto &s : chunk_stiffness)
      {
        ks[0] += s[0];
        ks[1] += s[1];
      }
    const double a = periodic ? cell->area() : domain.area();
    stiffness  = {{k_n * ks[0] / a, k_n * ks[1] / a}};
    if (periodic)
      {
        // Love–Weber over the cell: σ = (1/|det h|) Σ_p d_p ⊗ f_p, compression positive.
        std::array<double, 4> s{};
        for (const auto &c : pairs.stress_sums)
          for (unsigned int k = 0; k < 4; ++k)
            s[k] += c[k];
        contact_stress = {{s[0] / a, s[1] / a, 0.5 * (s[2] + s[3]) / a}};
      }
  }

  double DemSolver::wall_stress_xx() const
  {
    if (cell)
      return contact_stress[0];
    return 0.5 * (wall_force[0] + wall_force[1]) / domain.height();
  }

  double DemSolver::wall_stress_yy() const
  {
    if (cell)
      return contact_stress[1];
    return 0.5 * (wall_force[2] + wall_force[3]) / domain.width();
  }

  std::vector<double> DemSolver::kinetic_energies() const
  {
    std::vector<double> ke(discs.size());
    for (std::size_t i = 0; i < discs.size(); ++i)
      ke[i] = 0.5 * discs.mass[i] * (discs.vx[i] * discs.vx[i] + discs.vy[i] * discs.vy[i]) +
              0.5 * discs.omega[i] * discs.omega[i] / discs.inv_inertia[i];
    return ke;
  }

  ContactNetwork DemSolver::network() const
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
    net.bodies.reserve(discs.size());
    for (std::size_t i = 0; i < discs.size(); ++i)
      net.bodies.push_back({discs.x[i], discs.y[i], M_PI * discs.radius[i] * discs.radius[i],
                            discs.radius[i], discs.soft[i] != 0});

    for (std::size_t p = 0; p < list.n_pairs(); ++p)
      {
        if (pair_fx[p] == 0 && pair_fy[p] == 0)
          continue;
        const std::uint32_t i = list.first[p], j = list.second[p];
        double dx = discs.x[j] - discs.x[i], dy = discs.y[j] - discs.y[i];
        if (cell)
          cell->minimum_image(dx, dy);
        const double d = std::sqrt(dx * dx + dy * dy), nx = dx / d, ny = dy / d;
        const double overlap = discs.radius[i] + discs.radius[j] - d;
        const double f_n     = pair_fx[p] * nx + pair_fy[p] * ny;
        if (overlap <= 0 || f_n <= 0)
          continue;
        const double a_i = discs.radius[i] - 0.5 * overlap;
        double       cx = discs.x[i] + a_i * nx, cy = discs.y[i] + a_i * ny;
        if (cell) // the contact point in the cell too
          cell->wrap(cx, cy);
        net.contacts.push_back({int(i), int(j), cx, cy, pair_fx[p], pair_fy[p], f_n, overlap});
      }
    if (cell)
      return net;

    append_wall_contacts(net, discs, domain, law);
    return net;
  }

  void DemSolver::save(StateArchive &c) const
  {
    softpack::save(c, "discs/", discs);
    softpack::save(c, "", domain);
    list.save(c, "dem/list/");
    c.put("dem/pair_fx", pair_fx);
    c.put("dem/pair_fy", pair_fy);
    c.put("dem/pair_tq_first", pair_tq_first);
    c.put("dem/pair_tq_second", pair_tq_second);
    c.put("dem/wall_force", std::vector<double>(wall_force.begin(), wall_force.end()));
    c.put("dem/stiffness", std::vector<double>(stiffness.begin(), stiffness.end()));
    c.put("dem/time_step", dt);
    if (cell) // only then: a walled checkpoint keeps its layout
      {
        softpack::save(c, "dem/", *cell, contact_stress);
      }
  }

  void DemSolver::load(const StateArchive &c)
  {
    if (c.get_real("dem/time_step") != dt)
      throw InputError("the checkpoint's time step differs from this run's: it was written by another "
                       "version of softpack or from another initial state");
    softpack::load(c, "discs/", discs);
    softpack::load(c, "", domain);
    list.load(c, "dem/list/");
    pair_fx        = c.get_reals("dem/pair_fx");
    pair_fy        = c.get_reals("dem/pair_fy");
    pair_tq_first  = c.get_reals("dem/pair_tq_first");
    pair_tq_second = c.get_reals("dem/pair_tq_second");
    const auto &w = c.get_reals("dem/wall_force"), &k = c.get_reals("dem/stiffness");
    for (unsigned int a = 0; a < 4; ++a)
      wall_force[a] = w.at(a);
    stiffness = {{k.at(0), k.at(1)}};
    if (cell)
      {
        softpack::load(c, "dem/", *cell, contact_stress);
        domain = cell->bounding_box();
      }
  }

  PackingState DemSolver::state() const
  {
    PackingState st{discs, domain, {}, {}, {}, {}, cell};
    for (std::size_t p = 0; p < list.n_pairs(); ++p)
      if (list.history[p] != 0)
        {
          st.history_first.push_back(list.first[p]);
          st.history_second.push_back(list.second[p]);
          st.history.push_back(list.history[p]);
        }
    return st;
  }
} // namespace softpack
