// The mixture's step: integration of the discs and the nodes, the forces (internal, damping,
// contacts gathered in a fixed order, walls) and the state in and out of a StateArchive.
#include <softpack/base/input_error.h>
#include <softpack/base/parallel.h>
#include <softpack/base/state_archive.h>
#include <softpack/dynamics/disc_integration.h>
#include <softpack/dynamics/mixture_solver.h>
#include <softpack/scene/periodic_cell.h>
#include <softpack/scene/scene_archive.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace softpack
{
  namespace
  {
    using Clock = std::chrono::steady_clock;
    double seconds_since(const Clock::time_point t0)
    {
      return std::chrono::duration<double>(Clock::now() - t0).count();
    }
  } // namespace

  MixtureSolver::MixtureSolver(DiscSystem &d, SoftBodies &sb, std::vector<int> index, Domain &dom,
                               const Settings &settings)
    : discs(d)
    , soft(sb)
    , soft_index(std::move(index))
    , domain(dom)
    , s(settings)
  {
    if (s.face_contacts && soft.shape().contact_faces.n_points == 0)
      throw std::logic_error("MixtureSolver: face contacts need a template built with contact face points");
    if (s.face_contacts)
      face_curve.emplace(soft.shape().contact_faces);
    body_of_soft.assign(soft.n_bodies(), 0);
    for (std::size_t i = 0; i < soft_index.size(); ++i)
      if (soft_index[i] >= 0)
        body_of_soft[soft_index[i]] = i;
    bound_x.assign(discs.size(), 0);
    bound_y.assign(discs.size(), 0);
    bound_r.assign(discs.size(), 0);
    for (std::size_t i = 0; i < soft_index.size(); ++i)
      if (soft_index[i] < 0)
        rigid.push_back(i);
  }

  namespace
  {
    // Work per chunk of the parallel loops: enough to pay for a task, a fixed size so that
    // results do not depend on the number of threads.
    constexpr std::size_t body_chunk = 16, node_chunk = 2048, pair_chunk = 64;
  } // namespace

  void MixtureSolver::update_soft_bodies()
  {
    const std::size_t nn = soft.shape().n_nodes();
    // Each body writes only its own entries: the same bits on any number of threads.
    parallel::for_each_chunk(discs.size(), body_chunk, [&](std::size_t, const std::size_t begin, const std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      {
        if (soft_index[i] < 0)
          {
            bound_x[i] = discs.x[i], bound_y[i] = discs.y[i], bound_r[i] = discs.radius[i];
            continue;
          }
        const std::size_t o = soft.first_node(soft_index[i]);
        double m = 0, mx = 0, my = 0, mvx = 0, mvy = 0;
        for (std::size_t k = o; k < o + nn; ++k)
          {
            m += soft.mass[k];
            mx += soft.mass[k] * soft.x[k];
            my += soft.mass[k] * soft.y[k];
            mvx += soft.mass[k] * soft.vx[k];
            mvy += soft.mass[k] * soft.vy[k];
          }
        discs.x[i] = mx / m, discs.y[i] = my / m, discs.vx[i] = mvx / m, discs.vy[i] = mvy / m;
        double r2 = 0;
        for (const unsigned int k : soft.shape().boundary_nodes)
          {
            const double dx = soft.x[o + k] - discs.x[i], dy = soft.y[o + k] - discs.y[i];
            r2 = std::max(r2, dx * dx + dy * dy);
          }
        double bulge = 0;
        if (s.face_contacts) // a curved face can bulge past its nodes: its contact points too
          {
            const auto        &faces = soft.shape().contact_faces;
            const unsigned int mf    = faces.nodes_per_face;
            if (mf == 3)
              {
                // Q2: x(ξ) = (1 − ξ) x_0 + ξ x_1 + N_2(ξ) (x_2 − (x_0 + x_1)/2) with 0 ≤ N_2 ≤ 1 (vertices
                // first, deal.II's face order), so |x(ξ) − c| ≤ max |x_a − c| + |x_2 − (x_0 + x_1)/2|:
                // the farthest node plus the largest face sagitta (≈ 2 % of R undeformed), no point
                // evaluated.
                double s2 = 0;
                for (unsigned int f = 0; f < faces.n_faces; ++f)
                  {
                    const unsigned int *nodes = &faces.nodes[f * 3];
                    const double sx = soft.x[o + nodes[2]] - 0.5 * (soft.x[o + nodes[0]] + soft.x[o + nodes[1]]);
                    const double sy = soft.y[o + nodes[2]] - 0.5 * (soft.y[o + nodes[0]] + soft.y[o + nodes[1]]);
                    s2 = std::max(s2, sx * sx + sy * sy);
                  }
                bulge = std::sqrt(s2);
              }
            else
              for (std::size_t fq = 0; fq < std::size_t(faces.n_faces) * faces.n_points; ++fq)
                {
                  const unsigned int *nodes = &faces.nodes[(fq / faces.n_points) * mf];
                  double              dx = -discs.x[i], dy = -discs.y[i];
                  for (unsigned int a = 0; a < mf; ++a)
                    dx += faces.value[fq * mf + a] * soft.x[o + nodes[a]], dy += faces.value[fq * mf + a] * soft.y[o + nodes[a]];
                  r2 = std::max(r2, dx * dx + dy * dy);
                }
          }
        bound_x[i] = discs.x[i], bound_y[i] = discs.y[i], bound_r[i] = std::sqrt(r2) + bulge;
      }
    });
  }

  void MixtureSolver::set_periodic_cell(PeriodicCell &c)
  {
    cell = &c;
    list.set_periodic(cell);
    domain = cell->bounding_box();
  }

  void MixtureSolver::wrap_into_cell()
  {
    if (!cell)
      return;
    for (const std::uint32_t i : rigid)
      {
        cell->wrap(discs.x[i], discs.y[i]);
        bound_x[i] = discs.x[i], bound_y[i] = discs.y[i];
      }
    // A soft body as a whole, by its centroid: the nodes stay one piece about it.
    const std::size_t nn    = soft.shape().n_nodes();
    bool              moved = false;
    for (std::size_t b = 0; b < soft.n_bodies(); ++b)
      {
        double tx, ty;
        cell->wrap_shift(discs.x[body_of_soft[b]], discs.y[body_of_soft[b]], tx, ty);
        if (tx == 0 && ty == 0)
          continue;
        for (std::size_t k = soft.first_node(b), e = k + nn; k < e; ++k)
          soft.x[k] += tx, soft.y[k] += ty;
        moved = true;
      }
    if (moved)
      update_soft_bodies();
  }

  void MixtureSolver::strain_boundary(const AffineStep &affine)
  {
    if (cell)
      {
        cell->scale(affine.sx, affine.sy, affine.cx, affine.cy);
        domain = cell->bounding_box();
      }
    else
      affine.apply(domain);
  }

  bool MixtureSolver::set_shear_rate(const double rate)
  {
    if (!cell || cell->a_y() != 0)
      return false;
    cell->set_shear_rate(rate);
    return true;
  }

  double MixtureSolver::shear_rate() const
  {
    return cell ? cell->shear_rate() : 0.0;
  }

  void MixtureSolver::sllod_half_kick()
  {
    const double g = 0.5 * cell->shear_rate() * s.time_step;
    for (const std::uint32_t i : rigid)
      discs.vx[i] -= g * discs.vy[i];
    parallel::for_each_chunk(soft.n_nodes(), node_chunk, [&](std::size_t, const std::size_t begin, const std::size_t end) {
      for (std::size_t k = begin; k < end; ++k)
        soft.vx[k] -= g * soft.vy[k];
    });
  }

  void MixtureSolver::initialise()
  {
    update_soft_bodies();
    wrap_into_cell();
    springs.clear();
    rebuild_pairs();
    compute_forces();
  }

  void MixtureSolver::step(const double rate_x, const double rate_y)
  {
    const auto   t0   = Clock::now();
    const double dt = s.time_step, half = 0.5 * dt;
    const std::size_t nn = soft.n_nodes();
    const bool sheared = shear_rate() != 0;
    if (sheared)
      sllod_half_kick();
    disc_integration::kick_and_drift(discs, rigid, dt);
    parallel::for_each_chunk(nn, node_chunk, [&](std::size_t, const std::size_t begin, const std::size_t end) {
      for (std::size_t k = begin; k < end; ++k)
        {
          soft.vx[k] += half * nfx[k] / soft.mass[k];
          soft.vy[k] += half * nfy[k] / soft.mass[k];
          soft.x[k] += dt * soft.vx[k];
          soft.y[k] += dt * soft.vy[k];
        }
    });
    if (sheared)
      {
        // The streaming velocity over the step, about the cell's mid-height (where it is 0).
        const double g = cell->shear_rate() * dt, c_y = domain.centre_y();
        for (const std::uint32_t i : rigid)
          discs.x[i] += g * (discs.y[i] - c_y);
        parallel::for_each_chunk(nn, node_chunk, [&](std::size_t, const std::size_t begin, const std::size_t end) {
          for (std::size_t k = begin; k < end; ++k)
            soft.x[k] += g * (soft.y[k] - c_y);
        });
        cell->shear(g, c_y);
        list.apply_shear(g, c_y);
        cell->reduce_tilt(); // the same lattice: every pair's minimum image unchanged
        domain = cell->bounding_box();
      }
    if (rate_x != 0 || rate_y != 0)
      {
        const AffineStep affine(domain, rate_x, rate_y, dt);
        affine.apply(discs.x, discs.y, rigid);
        affine.apply(soft.x, soft.y);
        strain_boundary(affine);
        list.apply_affine(affine.sx, affine.sy, affine.cx, affine.cy);
      }
    update_soft_bodies();
    wrap_into_cell();
    timers[3] += seconds_since(t0);

    const auto t1 = Clock::now();
    if (list.needs_rebuild(bound_x, bound_y, bound_r))
      rebuild_pairs();
    timers[0] += seconds_since(t1);

    compute_forces();

    const auto t2 = Clock::now();
    disc_integration::kick(discs, rigid, dt);
    parallel::for_each_chunk(nn, node_chunk, [&](std::size_t, const std::size_t begin, const std::size_t end) {
      for (std::size_t k = begin; k < end; ++k)
        {
          soft.vx[k] += half * nfx[k] / soft.mass[k];
          soft.vy[k] += half * nfy[k] / soft.mass[k];
        }
    });
    if (sheared)
      sllod_half_kick();
    update_soft_bodies(); // mean velocities after the kick
    timers[3] += seconds_since(t2);
  }
  SoftStepLimit MixtureSolver::soft_step_limit() const
  {
    SoftStepLimit limit{std::numeric_limits<double>::infinity(), 0, 0};
    if (!(s.soft_safety_factor > 0) || soft.n_bodies() == 0)
      return limit;
    // 40 iterations from a fixed start: ω_max to ~1 % here (the deformed body of the issue-13
    // note: 2.01× the undeformed one after 40 and after 2000); the safety factor covers the rest.
    const std::vector<double> omega = soft.max_frequencies(s.soft_wall_stiffness, 40);
    const std::size_t         b     = std::max_element(omega.begin(), omega.end()) - omega.begin();
    limit.omega = std::sqrt(omega[b] * omega[b] + s.soft_penalty_omega2);
    limit.step  = s.soft_safety_factor * 2 / limit.omega;
    limit.body  = body_of_soft[b];
    return limit;
  }

  void MixtureSolver::lower_time_step(const double dt)
  {
    if (!(dt > 0 && dt < s.time_step))
      throw std::logic_error("lower_time_step: the step may only be lowered");
    s.time_step = dt;
  }

  void MixtureSolver::scale_gas(const double scale)
  {
    // Hard discs and walls scaled; each soft body moved rigidly with its centroid (not strained).
    const AffineStep affine = AffineStep::scaling(domain, scale);
    affine.apply(discs.x, discs.y, rigid);
    const std::size_t nn = soft.shape().n_nodes();
    for (std::size_t b = 0; b < soft.n_bodies(); ++b)
      {
        const std::size_t i  = body_of_soft[b], o = soft.first_node(b);
        const double      dx = affine.cx + (discs.x[i] - affine.cx) * scale - discs.x[i];
        const double      dy = affine.cy + (discs.y[i] - affine.cy) * scale - discs.y[i];
        for (std::size_t k = o; k < o + nn; ++k)
          soft.x[k] += dx, soft.y[k] += dy;
      }
    strain_boundary(affine);
    update_soft_bodies();
    wrap_into_cell();
    rebuild_pairs();
    compute_forces();
  }

  VelocityPower MixtureSolver::velocity_power() const
  {
    VelocityPower sum = disc_integration::velocity_power(discs, rigid);
    const std::size_t nn = soft.n_nodes();
    std::vector<VelocityPower> parts(parallel::n_chunks(nn, node_chunk));
    parallel::for_each_chunk(nn, node_chunk, [&](const std::size_t c, const std::size_t begin, const std::size_t end) {
      VelocityPower q;
      for (std::size_t k = begin; k < end; ++k)
        {
          q.power += nfx[k] * soft.vx[k] + nfy[k] * soft.vy[k];
          q.velocity2 += soft.mass[k] * (soft.vx[k] * soft.vx[k] + soft.vy[k] * soft.vy[k]);
          q.acceleration2 += (nfx[k] * nfx[k] + nfy[k] * nfy[k]) / soft.mass[k];
        }
      parts[c] = q;
    });
    for (const auto &q : parts)
      sum += q;
    return sum;
  }

  void MixtureSolver::steer_velocities(const double keep, const double toward)
  {
    disc_integration::steer(discs, rigid, keep, toward);
    parallel::for_each_chunk(soft.n_nodes(), node_chunk, [&](std::size_t, const std::size_t begin, const std::size_t end) {
      for (std::size_t k = begin; k < end; ++k)
        {
          soft.vx[k] = keep * soft.vx[k] + toward * nfx[k] / soft.mass[k];
          soft.vy[k] = keep * soft.vy[k] + toward * nfy[k] / soft.mass[k];
        }
    });
    update_soft_bodies(); // the soft bodies' mean velocities
  }

  void MixtureSolver::rebuild_pairs()
  {
    const auto old_first = list.first, old_second = list.second;
    list.build(bound_x, bound_y, bound_r, domain, s.skin);
    springs.carry_over(old_first, old_second, list);
  }

  void MixtureSolver::compute_forces()
  {
    const std::size_t n = discs.size();
    const auto &      tpl = soft.shape();
    const double      k_n = s.law.normal_stiffness;

    // Soft internal forces, then damping of their nodes.
    auto t0 = Clock::now();
    min_j = soft.n_bodies() ? soft.internal_forces(nfx, nfy, min_j_body) : 1.0;
    if (soft.n_bodies())
      min_j_body = body_of_soft[min_j_body];
    const std::size_t nn = tpl.n_nodes();
    parallel::for_each_chunk(soft.n_bodies(), body_chunk, [&](std::size_t, const std::size_t begin, const std::size_t end) {
    for (std::size_t b = begin; b < end; ++b)
      {
        const std::size_t i = body_of_soft[b], o = soft.first_node(b);
        // Rigid motion: mean velocity and ω = Σ m r×v / Σ m r².
        double L = 0, I = 0;
        for (std::size_t k = o; k < o + nn; ++k)
          {
            const double rx = soft.x[k] - discs.x[i], ry = soft.y[k] - discs.y[i];
            L += soft.mass[k] * (rx * (soft.vy[k] - discs.vy[i]) - ry * (soft.vx[k] - discs.vx[i]));
            I += soft.mass[k] * (rx * rx + ry * ry);
          }
        const double w = I > 0 ? L / I : 0;
        discs.omega[i] = w;
        for (std::size_t k = o; k < o + nn; ++k)
          {
            const double rx = soft.x[k] - discs.x[i], ry = soft.y[k] - discs.y[i];
            const double ux = soft.vx[k] - (discs.vx[i] - w * ry), uy = soft.vy[k] - (discs.vy[i] + w * rx);
            nfx[k] -= soft.mass[k] * (s.mass_damping * soft.vx[k] + s.internal_damping * ux);
            nfy[k] -= soft.mass[k] * (s.mass_damping * soft.vy[k] + s.internal_damping * uy);
          }
      }
    });
    timers[1] += std::chrono::duration<double>(Clock::now() - t0).count();

    // Contacts between bodies: chunks of pairs in parallel, then what each chunk adds applied
    // chunk after chunk (the serial order of every sum, so the same bits on any thread count).
    t0 = Clock::now();
    for (std::size_t i = 0; i < n; ++i)
      if (soft_index[i] < 0)
        discs.fx[i] = discs.fy[i] = discs.torque[i] = 0;
    const std::size_t n_chunks = parallel::n_chunks(list.n_pairs(), pair_chunk);
    if (chunks.size() < n_chunks)
      chunks.resize(n_chunks);
    parallel::for_each_chunk(list.n_pairs(), pair_chunk, [&](const std::size_t c, const std::size_t begin, const std::size_t end) {
      chunks[c].clear();
      evaluate_pairs(begin, end, chunks[c]);
    });
    records.clear();
    springs.clear();
    double kxx = 0, kyy = 0;
    std::array<double, 4> sigma{};
    const double e_star = s.soft_contact_modulus;
    for (std::size_t c = 0; c < n_chunks; ++c)
      {
        const ContactChunk &ch = chunks[c];
        for (const auto &f : ch.node_forces)
          nfx[f.node] += f.fx, nfy[f.node] += f.fy;
        for (const auto &f : ch.disc_forces)
          discs.fx[f.disc] += f.fx, discs.fy[f.disc] += f.fy, discs.torque[f.disc] += f.torque;
        for (std::size_t k = 0; k < ch.stiffness_xx.size(); ++k)
          kxx += ch.stiffness_xx[k], kyy += ch.stiffness_yy[k];
        for (unsigned int k = 0; k < 4; ++k)
          sigma[k] += ch.stress[k];
        records.insert(records.end(), ch.records.begin(), ch.records.end());
        springs.append(ch.springs, ch.springs_end);
      }
    timers[0] += seconds_since(t0);

    // Walls (frictionless) and the damping of the discs.
    t0 = Clock::now();
    std::array<double, 4> w{};
    const double c_wall = 2 * s.law.damping_ratio * std::sqrt(k_n);
    for (std::size_t i = 0; i < n; ++i)
      {
        if (soft_index[i] >= 0)
          continue;
        const double r = discs.radius[i], c_i = c_wall * std::sqrt(discs.mass[i]);
        auto wall = [&](int id, double overlap, double v_normal, double &f_out, double l, double nwx, double nwy) {
          if (overlap <= 0)
            return 0.0;
          const double f = std::max(0.0, k_n * overlap - c_i * v_normal);
          f_out += f;
          (nwx != 0 ? kxx : kyy) += k_n * l * l;
          if (f > 0)
            {
              const double a = r - 0.5 * overlap;
              records.push_back({int(i), id, discs.x[i] - a * nwx, discs.y[i] - a * nwy, -f * nwx, -f * nwy, f, overlap});
            }
          return f;
        };
        if (!cell)
          {
        discs.fx[i] += wall(wall_left, r - (discs.x[i] - domain.x_min), discs.vx[i], w[0], discs.x[i] - domain.x_min, 1, 0);
        discs.fx[i] -= wall(wall_right, r - (domain.x_max - discs.x[i]), -discs.vx[i], w[1], domain.x_max - discs.x[i], -1, 0);
        discs.fy[i] += wall(wall_bottom, r - (discs.y[i] - domain.y_min), discs.vy[i], w[2], discs.y[i] - domain.y_min, 0, 1);
        discs.fy[i] -= wall(wall_top, r - (domain.y_max - discs.y[i]), -discs.vy[i], w[3], domain.y_max - discs.y[i], 0, -1);
          }
        discs.fx[i] -= s.mass_damping * discs.mass[i] * discs.vx[i];
        discs.fy[i] -= s.mass_damping * discs.mass[i] * discs.vy[i];
      }
    timers[2] += seconds_since(t0);

    t0 = Clock::now();
    for (std::size_t b = 0; b < (cell ? 0 : soft.n_bodies()); ++b)
      {
        const std::size_t i = body_of_soft[b];
        if (bound_x[i] - bound_r[i] > domain.x_min && bound_x[i] + bound_r[i] < domain.x_max &&
            bound_y[i] - bound_r[i] > domain.y_min && bound_y[i] + bound_r[i] < domain.y_max)
          continue;
        const std::array<bool, 4> touched = soft_against_walls(b, w);
        const double k_wall = 1 / (1 / k_n + 1 / e_star);
        const double l[4] = {discs.x[i] - domain.x_min, domain.x_max - discs.x[i], discs.y[i] - domain.y_min,
                             domain.y_max - discs.y[i]};
        for (int wi = 0; wi < 4; ++wi)
          if (touched[wi])
            (wi < 2 ? kxx : kyy) += k_wall * l[wi] * l[wi];
      }
    timers[0] += seconds_since(t0);

    wall_force = w;
    if (cell)
      {
        // Love–Weber over the cell, compression positive (as the hard discs' periodic servo).
        const double a = cell->area();
        stiffness      = {{kxx / a, kyy / a}};
        contact_stress = {{sigma[0] / a, sigma[1] / a, 0.5 * (sigma[2] + sigma[3]) / a}};
      }
    else
      stiffness = {{kxx / domain.area(), kyy / domain.area()}};
    last_node_contacts = records.size();
  }

  std::array<bool, 4> MixtureSolver::soft_against_walls(const std::size_t b, std::array<double, 4> &w)
  {
    const auto       &tpl = soft.shape();
    const std::size_t i = body_of_soft[b], o = soft.first_node(b);
    const double      nwx[4] = {1, -1, 0, 0}, nwy[4] = {0, 0, 1, -1}; // inward wall normals
    std::array<bool, 4> touched{};
    if (!s.face_contacts)
      {
        for (std::size_t kb = 0; kb < tpl.boundary_nodes.size(); ++kb)
          {
            const std::size_t k = o + tpl.boundary_nodes[kb];
            const double kk = s.line_stiffness * soft.radius[b] * tpl.boundary_tributary_length[kb];
            const double c  = 2 * s.law.damping_ratio * std::sqrt(kk * soft.mass[k]);
            const double pen[4] = {domain.x_min - soft.x[k], soft.x[k] - domain.x_max, domain.y_min - soft.y[k],
                                   soft.y[k] - domain.y_max};
            const double vn[4] = {soft.vx[k], -soft.vx[k], soft.vy[k], -soft.vy[k]}; // along the inward normal
            for (int wi = 0; wi < 4; ++wi)
              if (pen[wi] > 0)
                {
                  const double f = std::max(0.0, kk * pen[wi] - c * vn[wi]);
                  if (f <= 0)
                    continue;
                  nfx[k] += f * nwx[wi], nfy[k] += f * nwy[wi];
                  w[wi] += f;
                  touched[wi] = true;
                  records.push_back({int(i), -1 - wi, soft.x[k] + 0.5 * pen[wi] * nwx[wi],
                                     soft.y[k] + 0.5 * pen[wi] * nwy[wi], -f * nwx[wi], -f * nwy[wi], f, pen[wi]});
                }
          }
        return touched;
      }
    // Along the faces: at each Gauss point the face's interpolation of positions and velocities;
    // penalty k_line w_q R (w_q the point's reference length on the unit disc), dashpot at the
    // contact damping ratio with the point's share of the boundary mass, w_q Σ_a N_a m_a / ℓ_a
    // (ℓ_a = ∫ N_a ds: the mass per unit boundary length at the point times its length).
    const auto        &faces = tpl.contact_faces;
    const unsigned int m     = faces.nodes_per_face;
    for (unsigned int f = 0; f < faces.n_faces; ++f)
      for (unsigned int q = 0; q < faces.n_points; ++q)
        {
          const std::size_t fq = f * faces.n_points + q;
          const double     *N  = &faces.value[fq * m];
          double            px = 0, py = 0, vx = 0, vy = 0, mass_per_length = 0;
          for (unsigned int a = 0; a < m; ++a)
            {
              const unsigned int t = faces.nodes[f * m + a];
              const std::size_t  k = o + t;
              px += N[a] * soft.x[k], py += N[a] * soft.y[k];
              vx += N[a] * soft.vx[k], vy += N[a] * soft.vy[k];
              mass_per_length += N[a] * soft.mass[k] / tpl.boundary_node_length[t];
            }
          const double pen[4] = {domain.x_min - px, px - domain.x_max, domain.y_min - py, py - domain.y_max};
          if (std::max({pen[0], pen[1], pen[2], pen[3]}) <= 0)
            continue;
          const double kk = s.line_stiffness * soft.radius[b] * faces.weight[fq];
          const double c  = 2 * s.law.damping_ratio * std::sqrt(kk * std::max(0.0, faces.weight[fq] * mass_per_length));
          const double vn[4] = {vx, -vx, vy, -vy};
          for (int wi = 0; wi < 4; ++wi)
            if (pen[wi] > 0)
              {
                const double fn = std::max(0.0, kk * pen[wi] - c * vn[wi]);
                if (fn <= 0)
                  continue;
                for (unsigned int a = 0; a < m; ++a)
                  {
                    const std::size_t k = o + faces.nodes[f * m + a];
                    nfx[k] += N[a] * fn * nwx[wi], nfy[k] += N[a] * fn * nwy[wi];
                  }
                w[wi] += fn;
                touched[wi] = true;
                records.push_back({int(i), -1 - wi, px + 0.5 * pen[wi] * nwx[wi], py + 0.5 * pen[wi] * nwy[wi],
                                   -fn * nwx[wi], -fn * nwy[wi], fn, pen[wi]});
              }
        }
    return touched;
  }

  double MixtureSolver::wall_stress_xx() const
  {
    if (cell)
      return contact_stress[0];
    return 0.5 * (wall_force[0] + wall_force[1]) / domain.height();
  }

  double MixtureSolver::wall_stress_yy() const
  {
    if (cell)
      return contact_stress[1];
    return 0.5 * (wall_force[2] + wall_force[3]) / domain.width();
  }
  void MixtureSolver::save(StateArchive &c) const
  {
    softpack::save(c, "discs/", discs);
    softpack::save(c, "", domain);
    c.put("soft/x", soft.x);
    c.put("soft/y", soft.y);
    c.put("soft/vx", soft.vx);
    c.put("soft/vy", soft.vy);
    c.put("mixture/nfx", nfx);
    c.put("mixture/nfy", nfy);
    c.put("mixture/bound_x", bound_x);
    c.put("mixture/bound_y", bound_y);
    c.put("mixture/bound_r", bound_r);
    list.save(c, "mixture/list/");
    // Tangential springs, by key (the file does not depend on how they are held in memory).
    auto sorted = histories();
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::int64_t> keys;
    std::vector<double>       xi;
    for (const auto &[key, value] : sorted)
      {
        keys.push_back(static_cast<std::int64_t>(key));
        xi.push_back(value);
      }
    c.put_integers("mixture/history_key", keys);
    c.put("mixture/history_xi", xi);
    std::vector<std::int64_t> lo, hi;
    std::vector<double>       r[6];
    for (const auto &rec : records)
      {
        lo.push_back(rec.lo), hi.push_back(rec.hi);
        const double v[6] = {rec.x, rec.y, rec.fx, rec.fy, rec.fn, rec.overlap};
        for (int k = 0; k < 6; ++k)
          r[k].push_back(v[k]);
      }
    c.put_integers("mixture/records/lo", lo);
    c.put_integers("mixture/records/hi", hi);
    const char *names[6] = {"x", "y", "fx", "fy", "fn", "overlap"};
    for (int k = 0; k < 6; ++k)
      c.put(std::string("mixture/records/") + names[k], r[k]);
    c.put("mixture/wall_force", std::vector<double>(wall_force.begin(), wall_force.end()));
    c.put("mixture/stiffness", std::vector<double>(stiffness.begin(), stiffness.end()));
    c.put("mixture/min_jacobian", min_j);
    c.put_integer("mixture/body_of_min_jacobian", min_j_body);
    c.put_integer("mixture/node_contacts", last_node_contacts);
    c.put("mixture/timers", std::vector<double>(timers.begin(), timers.end()));
    c.put("mixture/time_step", s.time_step);
    if (s.face_contacts) // the default's checkpoint keeps its entries
      c.put_integer("mixture/contact_face_points", soft.shape().contact_faces.n_points);
    if (cell) // only then: a walled checkpoint keeps its layout
      {
        softpack::save(c, "mixture/", *cell, contact_stress);
      }
  }

  void MixtureSolver::load(const StateArchive &c)
  {
    // The run may have lowered its step for deformed soft bodies (soft_step_limit()), never raised it.
    if (const double saved = c.get_real("mixture/time_step"); saved > s.time_step || !(saved > 0))
      throw InputError("the checkpoint's time step differs from this run's: it was written by another "
                       "version of softpack");
    else
      s.time_step = saved;
    {
      // The springs' keys name nodes or face points: a checkpoint of the other contact integration
      // (or another number of points) cannot be continued.
      const long here = s.face_contacts ? long(soft.shape().contact_faces.n_points) : 0;
      const long there = c.has("mixture/contact_face_points") ? long(c.get_integer("mixture/contact_face_points")) : 0;
      if (here != there)
        throw InputError("the checkpoint was written with Soft bodies/Contact integration = " +
                         (there ? "faces, " + std::to_string(there) + " points" : std::string("nodes")) +
                         ", this run has " + (here ? "faces, " + std::to_string(here) + " points" : std::string("nodes")) +
                         ": continue it with the same entries");
    }
    softpack::load(c, "discs/", discs);
    softpack::load(c, "", domain);
    if (cell != nullptr) // the cell is state; a walled checkpoint has none
      {
        softpack::load(c, "mixture/", *cell, contact_stress);
        domain = cell->bounding_box();
      }
    else if (c.has("mixture/periodic_cell"))
      throw InputError("the checkpoint has a periodic cell: it was written by a run with Domain/Boundary = periodic");
    const std::size_t nn = soft.n_nodes();
    soft.x  = c.get_reals("soft/x");
    soft.y  = c.get_reals("soft/y");
    soft.vx = c.get_reals("soft/vx");
    soft.vy = c.get_reals("soft/vy");
    nfx     = c.get_reals("mixture/nfx");
    nfy     = c.get_reals("mixture/nfy");
    for (const auto *v : {&soft.x, &soft.y, &soft.vx, &soft.vy, &nfx, &nfy})
      if (v->size() != nn)
        throw InputError("the checkpoint holds another number of soft nodes than the scene (" +
                         std::to_string(nn) + ")");
    bound_x = c.get_reals("mixture/bound_x");
    bound_y = c.get_reals("mixture/bound_y");
    bound_r = c.get_reals("mixture/bound_r");
    list.load(c, "mixture/list/");
    const auto  keys = c.get_integers<std::int64_t>("mixture/history_key");
    const auto &xi   = c.get_reals("mixture/history_xi");
    std::vector<std::pair<std::uint64_t, double>> by_key;
    for (std::size_t k = 0; k < keys.size(); ++k)
      by_key.emplace_back(static_cast<std::uint64_t>(keys[k]), xi.at(k));
    // A key names its two bodies; against a disc, a point key's point is a segment point,
    // m·(first node) + q.
    const std::size_t nn_body = soft.shape().n_nodes();
    springs.regroup(
      by_key,
      [&](const std::uint64_t key) {
        std::uint32_t a, b;
        if (!spring_key::is_point(key))
          a = spring_key::first(key), b = spring_key::second(key);
        else
          {
            b                      = std::uint32_t(spring_key::other_of(key));
            const std::size_t node = spring_key::point_of(key);
            if (s.face_contacts) // a face point against a disc or a soft body: (body, face, q)
              a = std::uint32_t(body_of_soft.at(
                node / (std::size_t(soft.shape().contact_faces.n_faces) * soft.shape().contact_faces.n_points)));
            else
              {
                const std::size_t k_node = soft_index.at(b) < 0 ? node / points_per_segment : node;
                a = std::uint32_t(body_of_soft.at(k_node / nn_body));
              }
          }
        return std::make_pair(std::min(a, b), std::max(a, b));
      },
      list);
    const auto lo = c.get_integers<int>("mixture/records/lo"), hi = c.get_integers<int>("mixture/records/hi");
    const char *names[6] = {"x", "y", "fx", "fy", "fn", "overlap"};
    const std::vector<double> *r[6];
    for (int k = 0; k < 6; ++k)
      r[k] = &c.get_reals(std::string("mixture/records/") + names[k]);
    records.clear();
    for (std::size_t k = 0; k < lo.size(); ++k)
      records.push_back({lo[k], hi.at(k), r[0]->at(k), r[1]->at(k), r[2]->at(k), r[3]->at(k), r[4]->at(k),
                         r[5]->at(k)});
    const auto &w = c.get_reals("mixture/wall_force"), &k = c.get_reals("mixture/stiffness");
    for (unsigned int a = 0; a < 4; ++a)
      wall_force[a] = w.at(a);
    stiffness          = {{k.at(0), k.at(1)}};
    min_j              = c.get_real("mixture/min_jacobian");
    min_j_body         = c.get_integer("mixture/body_of_min_jacobian");
    last_node_contacts = c.get_integer("mixture/node_contacts");
    const auto &t      = c.get_reals("mixture/timers");
    for (unsigned int a = 0; a < 4; ++a)
      timers[a] = t.at(a);
  }
} // namespace softpack
