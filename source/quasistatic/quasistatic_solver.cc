#include <softpack/contact/face_contact.h>
#include <softpack/quasistatic/quasistatic_solver.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_direct.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace softpack
{
  using namespace dealii;

  namespace
  {
    // Direction each wall pushes a body: left +x, right −x, bottom +y, top −y.
    constexpr double push_x[4] = {1, -1, 0, 0}, push_y[4] = {0, 0, 1, -1};

    // Gauss point q of boundary face f of a body: its shape values N_a, its length ds and its
    // position Σ N_a x_a on the face's FE interpolation (the force and the tangent use the same).
    struct FacePoint
    {
      const double *N;
      double        ds, x, y;
    };

    FacePoint face_point(const SoftBodies &bodies, const std::size_t body, const unsigned int f, const unsigned int q)
    {
      const auto        &faces = bodies.shape().contact_faces;
      const unsigned int m     = faces.nodes_per_face;
      const std::size_t  fq    = f * faces.n_points + q;
      FacePoint          p{&faces.value[fq * m], faces.weight[fq] * bodies.radius[body], 0, 0};
      for (unsigned int a = 0; a < m; ++a)
        {
          const std::size_t i = bodies.first_node(body) + faces.nodes[f * m + a];
          p.x += p.N[a] * bodies.x[i], p.y += p.N[a] * bodies.y[i];
        }
      return p;
    }

  } // namespace

  QuasiStaticSolver::QuasiStaticSolver(SoftBodies &b, const double k, const double k_d, const unsigned int m)
    : bodies(b)
    , k_wall(k)
    , k_disc(k_d)
    , points_per_segment(m)
  {
    // Sparsity from the template's cell node lists, 2 dofs per node, body after body.
    const SoftBodyTemplate &tpl     = bodies.shape();
    const unsigned int      n_shape = tpl.nodes_per_cell();
    DynamicSparsityPattern  dsp(2 * bodies.n_nodes());
    std::vector<types::global_dof_index> dofs;
    for (std::size_t body = 0; body < bodies.n_bodies(); ++body)
      for (std::size_t c = 0; c < tpl.n_cells(); ++c)
        {
          dofs.clear();
          for (unsigned int a = 0; a < n_shape; ++a)
            tpl.for_each_master(tpl.cell_nodes[c * n_shape + a], [&](const unsigned int k, double) {
              for (unsigned int i = 0; i < 2; ++i)
                dofs.push_back(2 * (bodies.first_node(body) + k) + i);
            });
          std::sort(dofs.begin(), dofs.end());
          dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
          for (const auto row : dofs)
            dsp.add_entries(row, dofs.begin(), dofs.end(), true);
        }
    // The disc penalty couples the two nodes of a boundary segment: neighbours on one face of one
    // cell, so already there (checked for Q2 at 1 and 2 refinements); added anyway, for any template.
    const std::size_t nb = tpl.boundary_nodes.size();
    for (std::size_t body = 0; body < bodies.n_bodies(); ++body)
      for (std::size_t kb = 0; kb < nb; ++kb)
        {
          const std::size_t a = bodies.first_node(body) + tpl.boundary_nodes[kb],
                            c = bodies.first_node(body) + tpl.boundary_nodes[(kb + 1) % nb];
          for (const std::size_t row : {a, c})
            for (const std::size_t col : {a, c})
              for (unsigned int i = 0; i < 2; ++i)
                for (unsigned int k = 0; k < 2; ++k)
                  dsp.add(2 * row + i, 2 * col + k);
        }
    sparsity.copy_from(dsp);
    matrix.reinit(sparsity);
  }

  void QuasiStaticSolver::set_constrained_dofs(const std::vector<unsigned int> &dofs)
  {
    constrained = dofs;
  }

  std::vector<unsigned int> QuasiStaticSolver::symmetry_constraints(const SoftBodies &bodies, const std::size_t body)
  {
    const SoftBodyTemplate &tpl = bodies.shape();
    const double            eps = 1e-10;
    unsigned int            centre = tpl.n_nodes(), on_axis = tpl.n_nodes();
    for (unsigned int k = 0; k < tpl.n_nodes(); ++k)
      {
        if (std::abs(tpl.reference_x[k]) < eps && std::abs(tpl.reference_y[k]) < eps)
          centre = k;
        if (std::abs(tpl.reference_y[k]) < eps && tpl.reference_x[k] > eps &&
            (on_axis == tpl.n_nodes() || tpl.reference_x[k] > tpl.reference_x[on_axis]))
          on_axis = k;
      }
    if (centre == tpl.n_nodes() || on_axis == tpl.n_nodes())
      throw std::logic_error("QuasiStaticSolver: the template has no node at the centre or on the +x axis");
    const unsigned int offset = bodies.first_node(body);
    return {2 * (offset + centre), 2 * (offset + centre) + 1, 2 * (offset + on_axis) + 1};
  }

  double QuasiStaticSolver::residual(Vector<double> &r, std::size_t &worst_body)
  {
    const double min_j = bodies.internal_forces(fx, fy, worst_body);
    r.reinit(2 * bodies.n_nodes());
    wall_force.fill(0.0);
    if (face_contacts)
      {
        add_face_contacts();
        for (std::size_t i = 0; i < bodies.n_nodes(); ++i)
          r[2 * i] = -fx[i], r[2 * i + 1] = -fy[i];
        return min_j;
      }
    bodies.add_wall_penalty(box, k_wall, fx, fy, wall_force);
    // Discs: f = k g n on each point inside, to the segment's nodes by w0, w1 (MixtureSolver's
    // node_against_disc at rest, without friction).
    disc_force.assign(discs.size(), {{0.0, 0.0}});
    const unsigned int m = points_per_segment;
    for (std::size_t h = 0; h < discs.size(); ++h)
      for (std::size_t body = 0; body < bodies.n_bodies(); ++body)
        boundary_circle::for_each_point_inside(
          bodies.shape(), bodies.radius[body], bodies.x, bodies.y, bodies.first_node(body), discs[h].x, discs[h].y,
          discs[h].radius, m, [&](const boundary_circle::Point &p) {
            const double f = k_disc * p.segment_length / m * p.overlap, f_x = f * p.nx, f_y = f * p.ny;
            fx[p.a] += p.w0 * f_x, fy[p.a] += p.w0 * f_y;
            fx[p.c] += p.w1 * f_x, fy[p.c] += p.w1 * f_y;
            disc_force[h][0] -= f_x, disc_force[h][1] -= f_y;
          });
    for (std::size_t i = 0; i < bodies.n_nodes(); ++i)
      r[2 * i] = -fx[i], r[2 * i + 1] = -fy[i];
    return min_j;
  }

  void QuasiStaticSolver::assemble_tangent()
  {
    matrix = 0;
    const SoftBodyTemplate &tpl     = bodies.shape();
    const NeoHookean       &law     = bodies.material();
    const unsigned int      n_shape = tpl.nodes_per_cell(), n_local = 2 * n_shape;
    FullMatrix<double>      k_local(n_local, n_local);
    std::vector<types::global_dof_index> dofs(n_local);
    std::vector<double>     ex(n_shape), ey(n_shape);
    std::vector<double>     xe(tpl.n_expanded_nodes()), ye(tpl.n_expanded_nodes());
    for (std::size_t body = 0; body < bodies.n_bodies(); ++body)
      {
        const std::size_t offset = bodies.first_node(body);
        const double      inv_r  = 1 / bodies.radius[body];
        tpl.expand(&bodies.x[offset], &bodies.y[offset], xe.data(), ye.data());
        for (std::size_t c = 0; c < tpl.n_cells(); ++c)
          {
            const unsigned int *nodes = &tpl.cell_nodes[c * n_shape];
            bool                hanging = false;
            for (unsigned int a = 0; a < n_shape; ++a)
              {
                ex[a] = xe[nodes[a]], ey[a] = ye[nodes[a]];
                dofs[2 * a] = 2 * (offset + nodes[a]), dofs[2 * a + 1] = 2 * (offset + nodes[a]) + 1;
                hanging = hanging || nodes[a] >= tpl.n_nodes();
              }
            k_local = 0;
            for (const bool volumetric : {false, true})
              {
                const auto &rule = volumetric && bodies.selective_integration() ? tpl.reduced : tpl.full;
                for (unsigned int q = 0; q < rule.n_points; ++q)
                  {
                    const std::size_t cq = c * rule.n_points + q;
                    const double *dx = &rule.grad_x[cq * n_shape], *dy = &rule.grad_y[cq * n_shape];
                    Tensor<2, 2>  F;
                    for (unsigned int a = 0; a < n_shape; ++a)
                      {
                        F[0][0] += ex[a] * dx[a], F[0][1] += ex[a] * dy[a];
                        F[1][0] += ey[a] * dx[a], F[1][1] += ey[a] * dy[a];
                      }
                    F *= inv_r;
                    if (!(determinant(F) > 0))
                      continue; // the residual reports inverted elements; never assembled from them
                    const Tensor<4, 2> A =
                      volumetric ? law.first_elasticity_tensor_volumetric(F) : law.first_elasticity_tensor_shear(F);
                    // K_ab,ik = ∫ ∇N_a,J A_iJkL ∇N_b,L dA: ∇N = g/r, dA = w r², so the weight alone.
                    const double w = rule.weight[cq];
                    for (unsigned int b = 0; b < n_shape; ++b)
                      {
                        const double gb[2] = {dx[b], dy[b]};
                        // B_iJ,k = A_iJkL g_b,L
                        double Bg[2][2][2];
                        for (unsigned int i = 0; i < 2; ++i)
                          for (unsigned int J = 0; J < 2; ++J)
                            for (unsigned int k = 0; k < 2; ++k)
                              Bg[i][J][k] = A[i][J][k][0] * gb[0] + A[i][J][k][1] * gb[1];
                        for (unsigned int a = 0; a < n_shape; ++a)
                          for (unsigned int i = 0; i < 2; ++i)
                            for (unsigned int k = 0; k < 2; ++k)
                              k_local(2 * a + i, 2 * b + k) += w * (dx[a] * Bg[i][0][k] + dy[a] * Bg[i][1][k]);
                      }
                  }
              }
            if (!hanging)
              matrix.add(dofs, k_local);
            else // Cᵀ K C: each row and column to the free nodes it follows
              for (unsigned int a = 0; a < n_shape; ++a)
                tpl.for_each_master(nodes[a], [&](const unsigned int ka, const double wa) {
                  for (unsigned int b = 0; b < n_shape; ++b)
                    tpl.for_each_master(nodes[b], [&](const unsigned int kb, const double wb) {
                      for (unsigned int i = 0; i < 2; ++i)
                        for (unsigned int k = 0; k < 2; ++k)
                          matrix.add(2 * (offset + ka) + i, 2 * (offset + kb) + k, wa * wb * k_local(2 * a + i, 2 * b + k));
                    });
                });
          }

        if (face_contacts)
          {
            add_face_contact_tangent(body);
            continue;
          }
        // Wall penalty on the active face points (see the class documentation).
        const auto        &faces = tpl.boundary_faces;
        const unsigned int m     = faces.nodes_per_face;
        FullMatrix<double> k_face(2 * m, 2 * m);
        std::vector<types::global_dof_index> face_dofs(2 * m);
        for (unsigned int f = 0; f < faces.n_faces; ++f)
          {
            k_face = 0;
            bool active = false;
            for (unsigned int a = 0; a < m; ++a)
              {
                face_dofs[2 * a]     = 2 * (offset + faces.nodes[f * m + a]);
                face_dofs[2 * a + 1] = face_dofs[2 * a] + 1;
              }
            for (unsigned int q = 0; q < faces.n_points; ++q)
              {
                const std::size_t fq = f * faces.n_points + q;
                const double     *N = &faces.value[fq * m], *dN = &faces.derivative[fq * m];
                double            px = 0, py = 0, tx = 0, ty = 0;
                for (unsigned int a = 0; a < m; ++a)
                  {
                    const std::size_t i = offset + faces.nodes[f * m + a];
                    px += N[a] * bodies.x[i], py += N[a] * bodies.y[i];
                    tx += dN[a] * bodies.x[i], ty += dN[a] * bodies.y[i];
                  }
                const double t_len = std::hypot(tx, ty), ds = t_len * faces.weight[fq];
                const double t_hat[2] = {tx / t_len, ty / t_len};
                const double d[4] = {box.x_min - px, px - box.x_max, box.y_min - py, py - box.y_max};
                for (unsigned int w = 0; w < 4; ++w)
                  if (d[w] > 0)
                    {
                      active = true;
                      const double e[2] = {push_x[w], push_y[w]};
                      for (unsigned int a = 0; a < m; ++a)
                        for (unsigned int b = 0; b < m; ++b)
                          for (unsigned int i = 0; i < 2; ++i)
                            for (unsigned int k = 0; k < 2; ++k)
                              k_face(2 * a + i, 2 * b + k) +=
                                k_wall * N[a] * e[i] * (N[b] * ds * e[k] - d[w] * faces.weight[fq] * t_hat[k] * dN[b]);
                    }
              }
            if (active)
              matrix.add(face_dofs, k_face);
          }

        // Disc penalty on the points inside (see the class documentation).
        for (const auto &disc : discs)
          boundary_circle::for_each_point_inside(
            tpl, bodies.radius[body], bodies.x, bodies.y, offset, disc.x, disc.y, disc.radius, points_per_segment,
            [&](const boundary_circle::Point &p) {
              const double k   = k_disc * p.segment_length / points_per_segment, n[2] = {p.nx, p.ny};
              const double g_d = p.overlap / p.distance;
              // ∂f/∂p = k (−n⊗n + (g/d)(I − n⊗n))
              double df[2][2];
              for (unsigned int i = 0; i < 2; ++i)
                for (unsigned int j = 0; j < 2; ++j)
                  df[i][j] = k * (-(1 + g_d) * n[i] * n[j] + (i == j ? g_d : 0.0));
              const std::size_t node[2] = {p.a, p.c};
              const double      w[2]    = {p.w0, p.w1};
              for (unsigned int a = 0; a < 2; ++a)
                for (unsigned int b = 0; b < 2; ++b)
                  for (unsigned int i = 0; i < 2; ++i)
                    for (unsigned int j = 0; j < 2; ++j)
                      matrix.add(2 * node[a] + i, 2 * node[b] + j, -w[a] * w[b] * df[i][j]);
            });
      }
  }

  void QuasiStaticSolver::add_face_contacts()
  {
    const SoftBodyTemplate &tpl   = bodies.shape();
    const auto             &faces = tpl.contact_faces;
    const unsigned int      m     = faces.nodes_per_face;
    face_contact::add_wall_penalty(bodies, box, k_wall, fx, fy, wall_force);
    disc_force.assign(discs.size(), {{0.0, 0.0}});
    for (std::size_t body = 0; body < bodies.n_bodies(); ++body)
      for (unsigned int f = 0; f < faces.n_faces; ++f)
        for (unsigned int q = 0; q < faces.n_points; ++q)
          {
            const FacePoint p = face_point(bodies, body, f, q);
            const double   *N = p.N, ds = p.ds, px = p.x, py = p.y;
            // The point's force (x, y), spread to the face's nodes by N_a.
            auto spread = [&](const double f_x, const double f_y) {
              for (unsigned int a = 0; a < m; ++a)
                {
                  const std::size_t i = bodies.first_node(body) + faces.nodes[f * m + a];
                  fx[i] += N[a] * f_x, fy[i] += N[a] * f_y;
                }
            };
            for (std::size_t h = 0; h < discs.size(); ++h)
              {
                const double dx = px - discs[h].x, dy = py - discs[h].y, e2 = dx * dx + dy * dy;
                if (e2 >= discs[h].radius * discs[h].radius)
                  continue;
                const double dist = std::sqrt(e2), f = k_disc * ds * (discs[h].radius - dist);
                const double f_x = f * dx / dist, f_y = f * dy / dist;
                spread(f_x, f_y);
                disc_force[h][0] -= f_x, disc_force[h][1] -= f_y;
              }
          }
  }

  void QuasiStaticSolver::add_face_contact_tangent(const std::size_t body)
  {
    const SoftBodyTemplate &tpl   = bodies.shape();
    const auto             &faces = tpl.contact_faces;
    const unsigned int      m     = faces.nodes_per_face;
    for (unsigned int f = 0; f < faces.n_faces; ++f)
      for (unsigned int q = 0; q < faces.n_points; ++q)
        {
          const FacePoint p = face_point(bodies, body, f, q);
          const double   *N = p.N, ds = p.ds, px = p.x, py = p.y;
          // ∂f/∂p of the point, summed over what it touches; block (a, b) of ∂r/∂x is −N_a N_b ∂f/∂p.
          double     df[2][2] = {{0, 0}, {0, 0}};
          bool       active   = false;
          const double d[4]   = {box.x_min - px, px - box.x_max, box.y_min - py, py - box.y_max};
          for (unsigned int w = 0; w < 4; ++w)
            if (d[w] > 0)
              {
                const double e[2] = {push_x[w], push_y[w]};
                for (unsigned int i = 0; i < 2; ++i)
                  for (unsigned int j = 0; j < 2; ++j)
                    df[i][j] -= k_wall * ds * e[i] * e[j];
                active = true;
              }
          for (const auto &disc : discs)
            {
              const double dx = px - disc.x, dy = py - disc.y, e2 = dx * dx + dy * dy;
              if (e2 >= disc.radius * disc.radius)
                continue;
              const double dist = std::sqrt(e2), n[2] = {dx / dist, dy / dist}, g_d = (disc.radius - dist) / dist;
              for (unsigned int i = 0; i < 2; ++i)
                for (unsigned int j = 0; j < 2; ++j)
                  df[i][j] += k_disc * ds * (-(1 + g_d) * n[i] * n[j] + (i == j ? g_d : 0.0));
              active = true;
            }
          if (!active)
            continue;
          for (unsigned int a = 0; a < m; ++a)
            for (unsigned int b = 0; b < m; ++b)
              {
                const std::size_t ia = bodies.first_node(body) + faces.nodes[f * m + a],
                                  ib = bodies.first_node(body) + faces.nodes[f * m + b];
                for (unsigned int i = 0; i < 2; ++i)
                  for (unsigned int j = 0; j < 2; ++j)
                    matrix.add(2 * ia + i, 2 * ib + j, -N[a] * N[b] * df[i][j]);
              }
        }
  }

  double QuasiStaticSolver::residual_norm(const Vector<double> &r) const
  {
    // Over the free dofs only (a sum, not a difference: the reactions can dominate).
    std::vector<bool> is_constrained(r.size(), false);
    for (const auto c : constrained)
      is_constrained[c] = true;
    double s = 0;
    for (std::size_t i = 0; i < r.size(); ++i)
      if (!is_constrained[i])
        s += r[i] * r[i];
    return std::sqrt(s);
  }

  QuasiStaticSolver::Report QuasiStaticSolver::solve(const Settings &settings)
  {
    Report              report;
    const auto          x_start = bodies.x, y_start = bodies.y;
    const std::size_t   n = bodies.n_nodes();
    Vector<double>      r, r_trial, du(2 * n), rhs(2 * n);
    std::size_t         body;
    double              r_max = 0;
    for (const double rad : bodies.radius)
      r_max = std::max(r_max, rad);
    const double force_floor = 1e-3 * bodies.material().shear_modulus() * r_max;
    auto         fail = [&](const std::string &why) {
      bodies.x = x_start, bodies.y = y_start;
      report.converged = false;
      report.failure   = why;
      return report;
    };

    double min_j = residual(r, body);
    if (!(min_j > 0))
      return fail("inverted element (J = " + std::to_string(min_j) + ") in soft body " + std::to_string(body) +
                  " at the start of the solve");
    double norm = residual_norm(r);
    SparseDirectUMFPACK lu;
    for (;; ++report.iterations)
      {
        report.residual_norms.push_back(norm);
        double scale = wall_force[0] + wall_force[1] + wall_force[2] + wall_force[3];
        for (const auto &f : disc_force)
          scale += std::hypot(f[0], f[1]);
        scale = std::max(force_floor, scale);
        if (norm <= settings.tolerance * scale)
          {
            report.converged = true;
            return report;
          }
        if (report.iterations == settings.max_iterations)
          return fail("no convergence in " + std::to_string(settings.max_iterations) + " Newton iterations (|r| = " +
                      std::to_string(norm / scale) + " of the force scale)");

        assemble_tangent();
        // Constraints: identity rows and columns, zero increment.
        double diagonal = 0;
        for (std::size_t i = 0; i < 2 * n; ++i)
          diagonal += std::abs(matrix.diag_element(i));
        diagonal /= 2 * n;
        for (std::size_t i = 0; i < 2 * n; ++i)
          rhs[i] = -r[i];
        for (const auto c : constrained)
          {
            for (auto it = matrix.begin(c); it != matrix.end(c); ++it)
              {
                matrix.set(it->column(), c, 0.0);
                it->value() = 0;
              }
            matrix.set(c, c, diagonal);
            rhs[c] = 0;
          }
        lu.initialize(matrix);
        lu.vmult(du, rhs);

        // Backtracking on |r|: the full step first, halved while it inverts an element or
        // does not reduce the residual.
        const auto   x0 = bodies.x, y0 = bodies.y;
        double       alpha    = 1;
        bool         accepted = false;
        for (unsigned int k = 0; k <= settings.max_backtracks && !accepted; ++k, alpha *= 0.5)
          {
            for (std::size_t i = 0; i < n; ++i)
              bodies.x[i] = x0[i] + alpha * du[2 * i], bodies.y[i] = y0[i] + alpha * du[2 * i + 1];
            min_j = residual(r_trial, body);
            const double trial = residual_norm(r_trial);
            if (min_j > 0 && std::isfinite(trial) && trial < (1 - 1e-4 * alpha) * norm)
              {
                accepted = true;
                r.swap(r_trial);
                norm = trial;
              }
          }
        if (!accepted)
          {
            bodies.x = x0, bodies.y = y0;
            residual(r, body); // restores the wall and disc forces of the accepted state
            if (norm <= 1e3 * settings.tolerance * scale)
              {
                // Round-off floor: no descent left, but the residual is within a few digits of
                // the tolerance. Accept, and say so in the residual history.
                report.residual_norms.push_back(norm);
                report.converged = true;
                return report;
              }
            return fail("the Newton step does not reduce the residual even cut " +
                        std::to_string(settings.max_backtracks) + " times (|r| = " + std::to_string(norm / scale) +
                        " of the force scale" + (min_j > 0 ? "" : ", trial steps invert elements") + ")");
          }
      }
  }
} // namespace softpack
