#include <softpack/base/parallel.h>
#include <softpack/base/input_error.h>
#include <softpack/contact/boundary_circle.h>
#include <softpack/dynamics/mixture_solver.h>
#include <softpack/io/checkpoint.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <tuple>

namespace softpack
{
  namespace
  {
    using Clock = std::chrono::steady_clock;
    double seconds_since(const Clock::time_point t0)
    {
      return std::chrono::duration<double>(Clock::now() - t0).count();
    }

    std::uint64_t pair_key(const std::uint32_t i, const std::uint32_t j)
    {
      return (std::uint64_t(i) << 32) | j;
    }
    std::uint64_t node_key(const std::size_t node, const int other)
    {
      return (std::uint64_t(1) << 63) | (std::uint64_t(node) << 24) | std::uint64_t(other + 8);
    }
  } // namespace

  // ---------------------------------------------------------------- broad phase

  void BodyPairList::build(const std::vector<double> &x, const std::vector<double> &y,
                           const std::vector<double> &r, const Domain &domain, const double skin)
  {
    const std::size_t n     = x.size();
    const double      r_max = n ? *std::max_element(r.begin(), r.end()) : 0;
    skin_length             = skin;
    cutoff                  = 2 * r_max + skin;
    const int    nx = std::max(1, static_cast<int>(domain.width() / cutoff));
    const int    ny = std::max(1, static_cast<int>(domain.height() / cutoff));
    const double hx = domain.width() / nx, hy = domain.height() / ny;
    std::vector<int> cell(n);
    std::vector<std::uint32_t> start(std::size_t(nx) * ny + 1, 0), members(n);
    for (std::size_t i = 0; i < n; ++i)
      {
        const int cx = std::clamp(static_cast<int>((x[i] - domain.x_min) / hx), 0, nx - 1);
        const int cy = std::clamp(static_cast<int>((y[i] - domain.y_min) / hy), 0, ny - 1);
        ++start[(cell[i] = cy * nx + cx) + 1];
      }
    for (std::size_t c = 1; c < start.size(); ++c)
      start[c] += start[c - 1];
    {
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (std::size_t i = 0; i < n; ++i)
        members[fill[cell[i]]++] = i;
    }
    first.clear();
    second.clear();
    std::vector<std::uint32_t> candidates;
    for (std::size_t i = 0; i < n; ++i)
      {
        candidates.clear();
        const int cx = cell[i] % nx, cy = cell[i] / nx;
        for (int b = std::max(0, cy - 1); b <= std::min(ny - 1, cy + 1); ++b)
          for (int a = std::max(0, cx - 1); a <= std::min(nx - 1, cx + 1); ++a)
            for (std::uint32_t k = start[b * nx + a]; k < start[b * nx + a + 1]; ++k)
              {
                const std::uint32_t j = members[k];
                if (j <= i)
                  continue;
                const double dx = x[j] - x[i], dy = y[j] - y[i], d = r[i] + r[j] + skin;
                if (dx * dx + dy * dy < d * d)
                  candidates.push_back(j);
              }
        std::sort(candidates.begin(), candidates.end());
        for (const auto j : candidates)
          {
            first.push_back(i);
            second.push_back(j);
          }
      }
    x_ref = x, y_ref = y, r_ref = r;
    affine_strain = 0;
    ++builds;
  }

  bool BodyPairList::needs_rebuild(const std::vector<double> &x, const std::vector<double> &y,
                                   const std::vector<double> &r) const
  {
    if (x_ref.size() != x.size())
      return true;
    double worst = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      worst = std::max(worst, std::hypot(x[i] - x_ref[i], y[i] - y_ref[i]) + std::max(0.0, r[i] - r_ref[i]));
    return 2 * worst + affine_strain * cutoff > skin_length;
  }

  void BodyPairList::apply_affine(const double s_x, const double s_y, const double c_x, const double c_y)
  {
    for (std::size_t i = 0; i < x_ref.size(); ++i)
      {
        x_ref[i] = c_x + (x_ref[i] - c_x) * s_x;
        y_ref[i] = c_y + (y_ref[i] - c_y) * s_y;
      }
    affine_strain += std::max(std::abs(1 - s_x), std::abs(1 - s_y));
  }

  // ---------------------------------------------------------------- the solver

  MixtureSolver::MixtureSolver(DiscSystem &d, SoftBodies &sb, std::vector<int> index, Domain &dom,
                               const Settings &settings)
    : discs(d)
    , soft(sb)
    , soft_index(std::move(index))
    , domain(dom)
    , s(settings)
  {
    body_of_soft.assign(soft.n_bodies(), 0);
    for (std::size_t i = 0; i < soft_index.size(); ++i)
      if (soft_index[i] >= 0)
        body_of_soft[soft_index[i]] = i;
    bound_x.assign(discs.size(), 0);
    bound_y.assign(discs.size(), 0);
    bound_r.assign(discs.size(), 0);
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
        bound_x[i] = discs.x[i], bound_y[i] = discs.y[i], bound_r[i] = std::sqrt(r2);
      }
    });
  }

  void MixtureSolver::initialise()
  {
    update_soft_bodies();
    springs.clear();
    spring_begin.assign(1, 0);
    rebuild_pairs();
    compute_forces();
  }

  void MixtureSolver::step(const double rate_x, const double rate_y)
  {
    const auto   t0   = Clock::now();
    const double dt = s.time_step, half = 0.5 * dt;
    const std::size_t n = discs.size(), nn = soft.n_nodes();
    for (std::size_t i = 0; i < n; ++i)
      if (soft_index[i] < 0)
        {
          discs.vx[i] += half * discs.fx[i] * discs.inv_mass[i];
          discs.vy[i] += half * discs.fy[i] * discs.inv_mass[i];
          discs.omega[i] += half * discs.torque[i] * discs.inv_inertia[i];
          discs.x[i] += dt * discs.vx[i];
          discs.y[i] += dt * discs.vy[i];
          discs.theta[i] += dt * discs.omega[i];
        }
    parallel::for_each_chunk(nn, node_chunk, [&](std::size_t, const std::size_t begin, const std::size_t end) {
      for (std::size_t k = begin; k < end; ++k)
        {
          soft.vx[k] += half * nfx[k] / soft.mass[k];
          soft.vy[k] += half * nfy[k] / soft.mass[k];
          soft.x[k] += dt * soft.vx[k];
          soft.y[k] += dt * soft.vy[k];
        }
    });
    if (rate_x != 0 || rate_y != 0)
      {
        const double sx = 1 - rate_x * dt, sy = 1 - rate_y * dt;
        const double cx = domain.centre_x(), cy = domain.centre_y();
        for (std::size_t i = 0; i < n; ++i)
          if (soft_index[i] < 0)
            {
              discs.x[i] = cx + (discs.x[i] - cx) * sx;
              discs.y[i] = cy + (discs.y[i] - cy) * sy;
            }
        parallel::for_each_chunk(nn, node_chunk, [&](std::size_t, const std::size_t begin, const std::size_t end) {
          for (std::size_t k = begin; k < end; ++k)
            {
              soft.x[k] = cx + (soft.x[k] - cx) * sx;
              soft.y[k] = cy + (soft.y[k] - cy) * sy;
            }
        });
        domain.x_min = cx + (domain.x_min - cx) * sx;
        domain.x_max = cx + (domain.x_max - cx) * sx;
        domain.y_min = cy + (domain.y_min - cy) * sy;
        domain.y_max = cy + (domain.y_max - cy) * sy;
        list.apply_affine(sx, sy, cx, cy);
      }
    update_soft_bodies();
    timers[3] += seconds_since(t0);

    const auto t1 = Clock::now();
    if (list.needs_rebuild(bound_x, bound_y, bound_r))
      rebuild_pairs();
    timers[0] += seconds_since(t1);

    compute_forces();

    const auto t2 = Clock::now();
    for (std::size_t i = 0; i < n; ++i)
      if (soft_index[i] < 0)
        {
          discs.vx[i] += half * discs.fx[i] * discs.inv_mass[i];
          discs.vy[i] += half * discs.fy[i] * discs.inv_mass[i];
          discs.omega[i] += half * discs.torque[i] * discs.inv_inertia[i];
        }
    parallel::for_each_chunk(nn, node_chunk, [&](std::size_t, const std::size_t begin, const std::size_t end) {
      for (std::size_t k = begin; k < end; ++k)
        {
          soft.vx[k] += half * nfx[k] / soft.mass[k];
          soft.vy[k] += half * nfy[k] / soft.mass[k];
        }
    });
    update_soft_bodies(); // mean velocities after the kick
    timers[3] += seconds_since(t2);
  }

  ContactLaw MixtureSolver::law_with_stiffness(const double k_normal) const
  {
    ContactLaw law           = s.law;
    law.normal_stiffness     = k_normal;
    law.tangential_stiffness = s.law.tangential_stiffness / s.law.normal_stiffness * k_normal;
    return law;
  }

  ContactLaw::Force MixtureSolver::spring_contact(ContactChunk &c, const std::uint64_t key, const ContactLaw &law,
                                                  const double overlap, const double vn, const double vt,
                                                  const double m_eff) const
  {
    // The pair's springs come in about the order of the last step: search on from the last
    // one found, then from the pair's first.
    double xi   = 0;
    auto   find = [&](const std::size_t from, const std::size_t to) {
      for (std::size_t k = from; k < to; ++k)
        if (springs[k].key == key)
          {
            xi = springs[k].xi, c.cursor = k + 1;
            return true;
          }
      return false;
    };
    if (!find(c.cursor, c.last_end))
      find(c.last_begin, c.cursor);
    const auto f = law.force(overlap, vn, vt, m_eff, s.time_step, xi);
    c.springs.push_back({key, xi});
    return f;
  }

  void MixtureSolver::node_against_disc(const std::size_t b, const std::size_t h, ContactChunk &c) const
  {
    // The boundary polygon of soft body b against the circle of disc h, integrated along each
    // segment with a composite midpoint rule of `points_per_segment` points: a curved disc can
    // bulge between two nodes, which a node-only check would not see. The geometry is
    // boundary_circle's, shared with the implicit solver; the law, history and records are here.
    constexpr unsigned int m = points_per_segment;
    const std::size_t i = body_of_soft[b];
    const double      r = discs.radius[h];
    const int         lo = std::min<int>(i, h), hi = std::max<int>(i, h);
    const double      sign = (int(i) == hi) ? 1 : -1; // records: force by lo on hi
    ContactLaw  law;
    std::size_t law_segment = std::size_t(-1);
    boundary_circle::for_each_point_inside(
      soft.shape(), soft.radius[b], soft.x, soft.y, soft.first_node(b), discs.x[h], discs.y[h], r, m,
      [&](const boundary_circle::Point &p) {
        const std::size_t ka = p.a, kc = p.c;
        const double      w0 = p.w0, w1 = p.w1, nx = p.nx, ny = p.ny, tx = -ny, ty = nx;
        const double      overlap = p.overlap, a = r - 0.5 * overlap;
        const double vx = w0 * soft.vx[ka] + w1 * soft.vx[kc], vy = w0 * soft.vy[ka] + w1 * soft.vy[kc];
        // Velocity of the boundary point relative to the disc's surface point under it.
        const double rvx = vx - (discs.vx[h] - discs.omega[h] * a * ny);
        const double rvy = vy - (discs.vy[h] + discs.omega[h] * a * nx);
        const double m_pt  = (w0 * soft.mass[ka] + w1 * soft.mass[kc]);
        const double m_eff = m_pt * discs.mass[h] / (m_pt + discs.mass[h]);
        if (p.segment != law_segment) // one law per segment: its points share the stiffness
          law = law_with_stiffness(s.line_stiffness * p.segment_length / m), law_segment = p.segment;
        const auto f = spring_contact(c, node_key(m * ka + p.q, int(h)), law, overlap, rvx * nx + rvy * ny,
                                      rvx * tx + rvy * ty, m_eff);
        const double fx = f.normal * nx + f.tangential * tx, fy = f.normal * ny + f.tangential * ty;
        c.node_forces.push_back({std::uint32_t(ka), w0 * fx, w0 * fy});
        c.node_forces.push_back({std::uint32_t(kc), w1 * fx, w1 * fy});
        c.disc_forces.push_back({std::uint32_t(h), -fx, -fy, -a * f.tangential});
        c.records.push_back({lo, hi, discs.x[h] + a * nx, discs.y[h] + a * ny, sign * fx, sign * fy, f.normal, overlap});
        c.touched = true;
      });
  }

  void MixtureSolver::nodes_against_segments(const std::size_t A, const std::size_t B, const double factor,
                                             ContactChunk &c) const
  {
    // Nodes of soft body A against the boundary segments of soft body B.
    const auto &tpl = soft.shape();
    const std::size_t nb = tpl.boundary_nodes.size();
    const std::size_t ia = body_of_soft[A], ib = body_of_soft[B];
    const std::size_t oa = soft.first_node(A), ob = soft.first_node(B);
    const int lo = std::min<int>(ia, ib), hi = std::max<int>(ia, ib);
    const double reach_b = bound_r[ib] + 1e-3 * bound_r[ib], reach_a = bound_r[ia] + 1e-3 * bound_r[ia];
    // Segments of B that reach into A's bounding circle.
    thread_local std::vector<unsigned int> segments;
    segments.clear();
    for (std::size_t kb = 0; kb < nb; ++kb)
      {
        const std::size_t p = ob + tpl.boundary_nodes[kb], q = ob + tpl.boundary_nodes[(kb + 1) % nb];
        double t, d2;
        closest_on_segment(bound_x[ia], bound_y[ia], soft.x[p], soft.y[p], soft.x[q], soft.y[q], t, d2);
        if (d2 < reach_a * reach_a)
          segments.push_back(kb);
      }
    if (segments.empty())
      return;
    for (std::size_t ka = 0; ka < nb; ++ka)
      {
        const std::size_t k = oa + tpl.boundary_nodes[ka];
        const double px = soft.x[k], py = soft.y[k];
        if ((px - bound_x[ib]) * (px - bound_x[ib]) + (py - bound_y[ib]) * (py - bound_y[ib]) >= reach_b * reach_b)
          continue;
        // Closest segment of B.
        double best = std::numeric_limits<double>::max(), best_s = 0;
        unsigned int best_seg = 0;
        for (const unsigned int kb : segments)
          {
            const std::size_t p = ob + tpl.boundary_nodes[kb], q = ob + tpl.boundary_nodes[(kb + 1) % nb];
            double t, d2;
            closest_on_segment(px, py, soft.x[p], soft.y[p], soft.x[q], soft.y[q], t, d2);
            if (d2 < best)
              best = d2, best_s = t, best_seg = kb;
          }
        const std::size_t p = ob + tpl.boundary_nodes[best_seg], q = ob + tpl.boundary_nodes[(best_seg + 1) % nb];
        const double ex = soft.x[q] - soft.x[p], ey = soft.y[q] - soft.y[p];
        // B's boundary runs anticlockwise: its outward normal is (e_y, −e_x)/|e|; only the sign
        // of the gap matters.
        if ((px - soft.x[p]) * ey - (py - soft.y[p]) * ex >= 0)
          continue;
        const double qx = soft.x[p] + best_s * ex, qy = soft.y[p] + best_s * ey;
        const double overlap = std::sqrt(best);
        if (overlap <= 0 || overlap > 0.5 * bound_r[ib])
          continue;
        const double nx = (qx - px) / overlap, ny = (qy - py) / overlap, tx = -ny, ty = nx;
        const double w0 = 1 - best_s, w1 = best_s;
        const double rvx = soft.vx[k] - (w0 * soft.vx[p] + w1 * soft.vx[q]);
        const double rvy = soft.vy[k] - (w0 * soft.vy[p] + w1 * soft.vy[q]);
        const double m_seg = w0 * soft.mass[p] + w1 * soft.mass[q];
        const double m_eff = soft.mass[k] * m_seg / (soft.mass[k] + m_seg);
        const auto   f     = spring_contact(
          c, node_key(k, int(ib)),
          law_with_stiffness(factor * s.line_stiffness * soft.radius[A] * tpl.boundary_tributary_length[ka]), overlap,
          rvx * nx + rvy * ny, rvx * tx + rvy * ty, m_eff);
        const double fx = f.normal * nx + f.tangential * tx, fy = f.normal * ny + f.tangential * ty;
        c.node_forces.push_back({std::uint32_t(k), fx, fy});
        c.node_forces.push_back({std::uint32_t(p), -(w0 * fx), -(w0 * fy)});
        c.node_forces.push_back({std::uint32_t(q), -(w1 * fx), -(w1 * fy)});
        const double sign = (int(ia) == hi) ? 1 : -1; // the force on the node is by B on A
        c.records.push_back({lo, hi, 0.5 * (px + qx), 0.5 * (py + qy), sign * fx, sign * fy, f.normal, overlap});
        c.touched = true;
      }
  }

  void MixtureSolver::ContactChunk::clear()
  {
    node_forces.clear();
    disc_forces.clear();
    stiffness_xx.clear();
    stiffness_yy.clear();
    records.clear();
    springs.clear();
    springs_end.clear();
  }

  void MixtureSolver::evaluate_pairs(const std::size_t begin, const std::size_t end, ContactChunk &c) const
  {
    const double k_n = s.law.normal_stiffness, e_star = s.soft_contact_modulus;
    for (std::size_t p = begin; p < end; ++p)
      {
        c.last_begin = c.cursor = spring_begin[p];
        c.last_end   = spring_begin[p + 1];
        c.touched    = false;
        const std::uint32_t i = list.first[p], j = list.second[p];
        const int si = soft_index[i], sj = soft_index[j];
        const double dx = bound_x[j] - bound_x[i], dy = bound_y[j] - bound_y[i];
        const double r_sum = bound_r[i] + bound_r[j], d2 = dx * dx + dy * dy;
        if (d2 < r_sum * r_sum)
          {
            if (si < 0 && sj < 0)
              {
                const double d = std::sqrt(d2), nx = dx / d, ny = dy / d, tx = -ny, ty = nx;
                const double overlap = r_sum - d;
                const double a_i = discs.radius[i] - 0.5 * overlap, a_j = discs.radius[j] - 0.5 * overlap;
                const double spin = discs.omega[i] * a_i + discs.omega[j] * a_j;
                const double rvx = discs.vx[j] - discs.vx[i] - spin * tx, rvy = discs.vy[j] - discs.vy[i] - spin * ty;
                const double m_eff = discs.mass[i] * discs.mass[j] / (discs.mass[i] + discs.mass[j]);
                const auto   f =
                  spring_contact(c, pair_key(i, j), s.law, overlap, rvx * nx + rvy * ny, rvx * tx + rvy * ty, m_eff);
                const double fx = f.normal * nx + f.tangential * tx, fy = f.normal * ny + f.tangential * ty;
                c.disc_forces.push_back({j, fx, fy, -a_j * f.tangential});
                c.disc_forces.push_back({i, -fx, -fy, -a_i * f.tangential});
                if (f.normal > 0)
                  c.records.push_back(
                    {int(i), int(j), discs.x[i] + a_i * nx, discs.y[i] + a_i * ny, fx, fy, f.normal, overlap});
                c.stiffness_xx.push_back(k_n * d2 * nx * nx * nx * nx);
                c.stiffness_yy.push_back(k_n * d2 * ny * ny * ny * ny);
              }
            else
              {
                if (si >= 0 && sj >= 0)
                  {
                    nodes_against_segments(si, sj, 0.5, c);
                    nodes_against_segments(sj, si, 0.5, c);
                  }
                else if (si >= 0)
                  node_against_disc(si, j, c);
                else
                  node_against_disc(sj, i, c);
                if (c.touched)
                  {
                    // The servo's stiffness estimate: k_n in series with E* per soft body of the pair.
                    const double k  = 1 / (1 / k_n + ((si >= 0) + (sj >= 0)) / e_star);
                    const double nx = dx / std::sqrt(d2), ny = dy / std::sqrt(d2);
                    c.stiffness_xx.push_back(k * d2 * nx * nx * nx * nx);
                    c.stiffness_yy.push_back(k * d2 * ny * ny * ny * ny);
                  }
              }
          }
        c.springs_end.push_back(c.springs.size());
      }
  }

  void MixtureSolver::rebuild_pairs()
  {
    // Both lists are sorted by (first, second): walk them side by side and carry each staying
    // pair's springs over (a pair that leaves the list is not in contact: it has none).
    const auto old_first = list.first, old_second = list.second;
    list.build(bound_x, bound_y, bound_r, domain, s.skin);
    std::vector<Spring>        carried;
    std::vector<std::uint32_t> begin{0};
    std::size_t                q = 0;
    for (std::size_t p = 0; p < list.n_pairs(); ++p)
      {
        const auto key = std::make_pair(list.first[p], list.second[p]);
        while (q < old_first.size() && std::make_pair(old_first[q], old_second[q]) < key)
          ++q;
        if (q < old_first.size() && std::make_pair(old_first[q], old_second[q]) == key && q + 1 < spring_begin.size())
          carried.insert(carried.end(), springs.begin() + spring_begin[q], springs.begin() + spring_begin[q + 1]);
        begin.push_back(carried.size());
      }
    springs.swap(carried);
    spring_begin.swap(begin);
  }

  std::vector<std::pair<std::uint64_t, double>> MixtureSolver::histories() const
  {
    std::vector<std::pair<std::uint64_t, double>> h;
    h.reserve(springs.size());
    for (const auto &sp : springs)
      h.emplace_back(sp.key, sp.xi);
    return h;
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
    spring_begin.assign(1, 0);
    double kxx = 0, kyy = 0;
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
        records.insert(records.end(), ch.records.begin(), ch.records.end());
        const std::uint32_t offset = springs.size();
        springs.insert(springs.end(), ch.springs.begin(), ch.springs.end());
        for (const auto e : ch.springs_end)
          spring_begin.push_back(offset + e);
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
        discs.fx[i] += wall(wall_left, r - (discs.x[i] - domain.x_min), discs.vx[i], w[0], discs.x[i] - domain.x_min, 1, 0);
        discs.fx[i] -= wall(wall_right, r - (domain.x_max - discs.x[i]), -discs.vx[i], w[1], domain.x_max - discs.x[i], -1, 0);
        discs.fy[i] += wall(wall_bottom, r - (discs.y[i] - domain.y_min), discs.vy[i], w[2], discs.y[i] - domain.y_min, 0, 1);
        discs.fy[i] -= wall(wall_top, r - (domain.y_max - discs.y[i]), -discs.vy[i], w[3], domain.y_max - discs.y[i], 0, -1);
        discs.fx[i] -= s.mass_damping * discs.mass[i] * discs.vx[i];
        discs.fy[i] -= s.mass_damping * discs.mass[i] * discs.vy[i];
      }
    timers[2] += seconds_since(t0);

    t0 = Clock::now();
    for (std::size_t b = 0; b < soft.n_bodies(); ++b)
      {
        const std::size_t i = body_of_soft[b], o = soft.first_node(b);
        if (bound_x[i] - bound_r[i] > domain.x_min && bound_x[i] + bound_r[i] < domain.x_max &&
            bound_y[i] - bound_r[i] > domain.y_min && bound_y[i] + bound_r[i] < domain.y_max)
          continue;
        std::array<bool, 4> touched{};
        for (std::size_t kb = 0; kb < tpl.boundary_nodes.size(); ++kb)
          {
            const std::size_t k = o + tpl.boundary_nodes[kb];
            const double kk = s.line_stiffness * soft.radius[b] * tpl.boundary_tributary_length[kb];
            const double c  = 2 * s.law.damping_ratio * std::sqrt(kk * soft.mass[k]);
            const double pen[4] = {domain.x_min - soft.x[k], soft.x[k] - domain.x_max, domain.y_min - soft.y[k],
                                   soft.y[k] - domain.y_max};
            const double vn[4] = {soft.vx[k], -soft.vx[k], soft.vy[k], -soft.vy[k]}; // along the inward normal
            const double nwx[4] = {1, -1, 0, 0}, nwy[4] = {0, 0, 1, -1};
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
        const double k_wall = 1 / (1 / k_n + 1 / e_star);
        const double l[4] = {discs.x[i] - domain.x_min, domain.x_max - discs.x[i], discs.y[i] - domain.y_min,
                             domain.y_max - discs.y[i]};
        for (int wi = 0; wi < 4; ++wi)
          if (touched[wi])
            (wi < 2 ? kxx : kyy) += k_wall * l[wi] * l[wi];
      }
    timers[0] += seconds_since(t0);

    wall_force = w;
    stiffness  = {{kxx / domain.area(), kyy / domain.area()}};
    last_node_contacts = records.size();
  }

  double MixtureSolver::wall_stress_xx() const
  {
    return 0.5 * (wall_force[0] + wall_force[1]) / domain.height();
  }

  double MixtureSolver::wall_stress_yy() const
  {
    return 0.5 * (wall_force[2] + wall_force[3]) / domain.width();
  }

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
            px += r.fn * r.x, py += r.fn * r.y;
            ov = std::max(ov, r.overlap);
          }
        a = b;
        if (fn <= 0)
          continue;
        net.contacts.push_back({r0.lo, r0.hi, px / fn, py / fn, fx, fy, fn, ov});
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
          const double px = soft.x[k], py = soft.y[k];
          for (std::size_t j = 0; j < discs.size(); ++j)
            {
              if (soft_index[j] == int(b))
                continue;
              if (soft_index[j] < 0)
                {
                  worst = std::max(worst, discs.radius[j] - std::hypot(px - discs.x[j], py - discs.y[j]));
                  // The disc bulging through the segment from this node to the next.
                  const std::size_t q = soft.first_node(b) + tpl.boundary_nodes[(ka + 1) % nb];
                  double t, d2;
                  closest_on_segment(discs.x[j], discs.y[j], px, py, soft.x[q], soft.y[q], t, d2);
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

  // ---------------------------------------------------------------- checkpoints

  void BodyPairList::save(Checkpoint &c, const std::string &prefix) const
  {
    c.put_integers(prefix + "first", first);
    c.put_integers(prefix + "second", second);
    c.put(prefix + "x_ref", x_ref);
    c.put(prefix + "y_ref", y_ref);
    c.put(prefix + "r_ref", r_ref);
    c.put(prefix + "scalars", std::vector<double>{skin_length, cutoff, affine_strain});
    c.put_integer(prefix + "builds", builds);
  }

  void BodyPairList::load(const Checkpoint &c, const std::string &prefix)
  {
    first        = c.get_integers<std::uint32_t>(prefix + "first");
    second       = c.get_integers<std::uint32_t>(prefix + "second");
    x_ref        = c.get_reals(prefix + "x_ref");
    y_ref        = c.get_reals(prefix + "y_ref");
    r_ref        = c.get_reals(prefix + "r_ref");
    const auto s = c.get_reals(prefix + "scalars");
    skin_length = s.at(0), cutoff = s.at(1), affine_strain = s.at(2);
    builds = c.get_integer(prefix + "builds");
  }

  void MixtureSolver::save(Checkpoint &c) const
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
  }

  void MixtureSolver::load(const Checkpoint &c)
  {
    if (c.get_real("mixture/time_step") != s.time_step)
      throw InputError("the checkpoint's time step differs from this run's: it was written by another "
                       "version of softpack");
    softpack::load(c, "discs/", discs);
    softpack::load(c, "", domain);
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
    // Back into pair order: a key names its two bodies (pair_key, node_key).
    const std::size_t nn_body = soft.shape().n_nodes();
    std::vector<std::tuple<std::uint32_t, std::uint32_t, Spring>> by_pair;
    for (std::size_t k = 0; k < keys.size(); ++k)
      {
        const auto key = static_cast<std::uint64_t>(keys[k]);
        std::uint32_t a, b;
        if (!(key >> 63))
          a = std::uint32_t(key >> 32), b = std::uint32_t(key & 0xffffffffu);
        else
          {
            const std::size_t node = (key >> 24) & ((std::uint64_t(1) << 39) - 1);
            b = std::uint32_t((key & 0xffffff) - 8);
            // Against a disc the node field is a segment point, m·(first node) + q.
            const std::size_t k_node = soft_index.at(b) < 0 ? node / points_per_segment : node;
            a = std::uint32_t(body_of_soft.at(k_node / nn_body));
          }
        by_pair.emplace_back(std::min(a, b), std::max(a, b), Spring{key, xi.at(k)});
      }
    std::stable_sort(by_pair.begin(), by_pair.end(), [](const auto &u, const auto &v) {
      return std::tie(std::get<0>(u), std::get<1>(u)) < std::tie(std::get<0>(v), std::get<1>(v));
    });
    springs.clear();
    spring_begin.assign(1, 0);
    std::size_t e = 0;
    for (std::size_t p = 0; p < list.n_pairs(); ++p)
      {
        const auto pair = std::make_pair(list.first[p], list.second[p]);
        while (e < by_pair.size() && std::make_pair(std::get<0>(by_pair[e]), std::get<1>(by_pair[e])) < pair)
          ++e; // not in the list: not in contact
        for (; e < by_pair.size() && std::make_pair(std::get<0>(by_pair[e]), std::get<1>(by_pair[e])) == pair; ++e)
          springs.push_back(std::get<2>(by_pair[e]));
        spring_begin.push_back(springs.size());
      }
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
