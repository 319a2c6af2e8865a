#include <softpack/base/parallel.h>
#include <softpack/material/neo_hookean_law.h>
#include <softpack/soft/soft_bodies.h>
#include <softpack/soft/soft_force_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace softpack
{
  namespace
  {
    /**
     * One body as the cells see it: its positions on every node of its cells, and where the
     * cells' forces go. Without hanging nodes these are the body's own slots; with them, an
     * expanded copy whose forces finish() condenses onto the free nodes.
     */
    class CellView
    {
    public:
      explicit CellView(const SoftBodyTemplate &t)
        : tpl(t)
      {
        if (tpl.has_hanging_nodes())
          for (auto *v : {&xe, &ye, &fxe, &fye})
            v->resize(tpl.n_expanded_nodes());
      }
      /** Points x, y at the body's positions (its first free node at @p bx, @p by). */
      void positions(const double *bx, const double *by)
      {
        if (!tpl.has_hanging_nodes())
          {
            x = bx, y = by;
            return;
          }
        tpl.expand(bx, by, xe.data(), ye.data());
        x = xe.data(), y = ye.data();
      }
      /** Points fx, fy where the cells add their forces, bound for the body's slots at @p bfx, @p bfy. */
      void forces(double *bfx, double *bfy)
      {
        out_x = bfx, out_y = bfy;
        if (!tpl.has_hanging_nodes())
          {
            fx = bfx, fy = bfy;
            return;
          }
        std::fill(fxe.begin(), fxe.end(), 0.0);
        std::fill(fye.begin(), fye.end(), 0.0);
        fx = fxe.data(), fy = fye.data();
      }
      void finish() const
      {
        if (tpl.has_hanging_nodes())
          tpl.condense(fxe.data(), fye.data(), out_x, out_y);
      }
      const double *x = nullptr, *y = nullptr;
      double       *fx = nullptr, *fy = nullptr;

    private:
      const SoftBodyTemplate &tpl;
      std::vector<double>     xe, ye, fxe, fye;
      double                 *out_x = nullptr, *out_y = nullptr;
    };
  } // namespace

  SoftBodies::SoftBodies(const SoftBodyTemplate &t, const NeoHookean &material, const double rho,
                         const bool selective_integration)
    : SoftBodies(t, std::make_shared<const NeoHookeanLaw>(material), rho, selective_integration)
  {}

  SoftBodies::SoftBodies(const SoftBodyTemplate &t, std::shared_ptr<const MaterialLaw> material, const double rho,
                         const bool selective_integration)
    : tpl(t)
    , law(std::move(material))
    , neo_hookean(dynamic_cast<const NeoHookeanLaw *>(law.get()))
    , density(rho)
    , selective(selective_integration)
  {
    if (!law)
      throw std::invalid_argument("SoftBodies: no material law");
  }

  const NeoHookean &SoftBodies::material() const
  {
    if (!neo_hookean)
      throw std::logic_error("SoftBodies::material(): the bodies' material law is not the neo-Hookean one");
    return neo_hookean->neo_hookean();
  }

  std::size_t SoftBodies::add_body(const double cx, const double cy, const double r)
  {
    for (std::size_t k = 0; k < tpl.n_nodes(); ++k)
      {
        x.push_back(cx + r * tpl.reference_x[k]);
        y.push_back(cy + r * tpl.reference_y[k]);
        vx.push_back(0);
        vy.push_back(0);
        mass.push_back(density * r * r * tpl.lumped_mass[k]);
      }
    radius.push_back(r);
    return radius.size() - 1;
  }

  double SoftBodies::internal_forces(std::vector<double> &fx, std::vector<double> &fy, std::size_t &worst_body) const
  {
    if (!neo_hookean)
      return internal_forces_generic(fx, fy, worst_body);
    // Batches of soft_kernel::lanes bodies, one batch per chunk of the parallel loop: every
    // body's forces are computed by the same code whatever the number of threads, so they are
    // bit-identical on 1 or 2 threads; the smallest J is reduced in batch order.
    using soft_kernel::lanes;
    fx.resize(n_nodes());
    fy.resize(n_nodes());
    const std::size_t   n_batches = (n_bodies() + lanes - 1) / lanes;
    std::vector<double> batch_min_j(n_batches);
    std::vector<std::size_t> batch_body(n_batches);
    const auto         &volumetric = selective ? tpl.reduced : tpl.full;
    soft_kernel::Batch  common{};
    common.n_shape    = tpl.nodes_per_cell();
    common.n_nodes    = tpl.n_expanded_nodes();
    common.n_cells    = tpl.n_cells();
    common.cell_nodes = tpl.cell_nodes.data();
    common.n_full     = tpl.full.n_points;
    common.n_reduced  = selective ? volumetric.n_points : 0;
    common.w_full = tpl.full.weight.data(), common.gx_full = tpl.full.grad_x.data(), common.gy_full = tpl.full.grad_y.data();
    common.w_reduced = volumetric.weight.data(), common.gx_reduced = volumetric.grad_x.data(),
    common.gy_reduced = volumetric.grad_y.data();
    common.G = material().shear_modulus(), common.lambda = material().lambda();
    parallel::for_each_chunk(n_batches, 1, [&](std::size_t, const std::size_t begin, const std::size_t end) {
      thread_local std::vector<double> scratch;
      // With hanging nodes the kernel runs on expanded copies of the bodies (one per lane),
      // condensed onto the free nodes after it.
      thread_local std::vector<double> expanded;
      const bool        hanging = tpl.has_hanging_nodes();
      const std::size_t n_exp   = tpl.n_expanded_nodes();
      if (hanging)
        expanded.resize(4 * lanes * n_exp);
      for (std::size_t batch = begin; batch < end; ++batch)
        {
          soft_kernel::Batch b = common;
          const std::size_t  first = batch * lanes;
          b.n_lanes = static_cast<unsigned int>(std::min<std::size_t>(lanes, n_bodies() - first));
          for (unsigned int l = 0; l < b.n_lanes; ++l)
            {
              const std::size_t o = first_node(first + l);
              b.x[l] = &x[o], b.y[l] = &y[o], b.fx[l] = &fx[o], b.fy[l] = &fy[o], b.r[l] = radius[first + l];
              if (hanging)
                {
                  double *e = &expanded[4 * l * n_exp];
                  tpl.expand(&x[o], &y[o], e, e + n_exp);
                  b.x[l] = e, b.y[l] = e + n_exp, b.fx[l] = e + 2 * n_exp, b.fy[l] = e + 3 * n_exp;
                }
            }
          soft_kernel::run(b, scratch);
          if (hanging)
            for (unsigned int l = 0; l < b.n_lanes; ++l)
              {
                const std::size_t o = first_node(first + l);
                const double     *e = &expanded[4 * l * n_exp];
                tpl.condense(e + 2 * n_exp, e + 3 * n_exp, &fx[o], &fy[o]);
              }
          batch_min_j[batch] = std::numeric_limits<double>::max();
          for (unsigned int l = 0; l < b.n_lanes; ++l)
            if (b.min_j[l] < batch_min_j[batch])
              batch_min_j[batch] = b.min_j[l], batch_body[batch] = first + l;
        }
    });
    double min_j = std::numeric_limits<double>::max();
    for (std::size_t batch = 0; batch < n_batches; ++batch)
      if (batch_min_j[batch] < min_j)
        min_j = batch_min_j[batch], worst_body = batch_body[batch];
    return min_j;
  }

  double SoftBodies::internal_forces_generic(std::vector<double> &fx, std::vector<double> &fy,
                                             std::size_t &worst_body) const
  {
    // One body per item of the parallel loop: each body's forces by the same code whatever the
    // number of threads; the smallest J reduced in body order.
    const unsigned int  n_shape = tpl.nodes_per_cell();
    const MaterialLaw  &m       = *law;
    fx.assign(n_nodes(), 0.0);
    fy.assign(n_nodes(), 0.0);
    std::vector<double> body_min_j(n_bodies(), std::numeric_limits<double>::max());
    parallel::for_each_chunk(n_bodies(), 1, [&](std::size_t, const std::size_t begin, const std::size_t end) {
      std::vector<double> ex(n_shape), ey(n_shape), gx(n_shape), gy(n_shape);
      CellView            view(tpl);
      for (std::size_t b = begin; b < end; ++b)
        {
          const std::size_t offset = first_node(b);
          const double      r = radius[b], inv_r = 1 / r;
          view.positions(&x[offset], &y[offset]);
          view.forces(&fx[offset], &fy[offset]);
          for (std::size_t c = 0; c < tpl.n_cells(); ++c)
            {
              const unsigned int *nodes = &tpl.cell_nodes[c * n_shape];
              for (unsigned int a = 0; a < n_shape; ++a)
                {
                  ex[a] = view.x[nodes[a]];
                  ey[a] = view.y[nodes[a]];
                  gx[a] = gy[a] = 0;
                }
              // The full rule carries P_full, the reduced one P_reduced (both the full rule without
              // selective integration).
              for (const bool reduced : {false, true})
                {
                  const auto &rule = reduced && selective ? tpl.reduced : tpl.full;
                  for (unsigned int q = 0; q < rule.n_points; ++q)
                    {
                      const std::size_t cq = c * rule.n_points + q;
                      const double *dx = &rule.grad_x[cq * n_shape], *dy = &rule.grad_y[cq * n_shape];
                      Tensor22      F{{0, 0, 0, 0}};
                      for (unsigned int a = 0; a < n_shape; ++a)
                        {
                          F[0] += ex[a] * dx[a];
                          F[1] += ex[a] * dy[a];
                          F[2] += ey[a] * dx[a];
                          F[3] += ey[a] * dy[a];
                        }
                      for (double &f : F)
                        f *= inv_r;
                      body_min_j[b] = std::min(body_min_j[b], F[0] * F[3] - F[1] * F[2]);
                      const Tensor22 P = reduced ? m.first_piola_kirchhoff_reduced(F) : m.first_piola_kirchhoff_full(F);
                      // f_a = − ∫ P ∇N_a dA, ∇N = g/r, dA = w r²: factor w r.
                      const double w = rule.weight[cq] * r;
                      for (unsigned int a = 0; a < n_shape; ++a)
                        {
                          gx[a] -= w * (P[0] * dx[a] + P[1] * dy[a]);
                          gy[a] -= w * (P[2] * dx[a] + P[3] * dy[a]);
                        }
                    }
                }
              for (unsigned int a = 0; a < n_shape; ++a)
                {
                  view.fx[nodes[a]] += gx[a];
                  view.fy[nodes[a]] += gy[a];
                }
            }
          view.finish();
        }
    });
    double min_j = std::numeric_limits<double>::max();
    for (std::size_t b = 0; b < n_bodies(); ++b)
      if (body_min_j[b] < min_j)
        min_j = body_min_j[b], worst_body = b;
    return min_j;
  }

  double SoftBodies::internal_forces_scalar(std::vector<double> &fx, std::vector<double> &fy,
                                            std::size_t &worst_body) const
  {
    if (!neo_hookean)
      return internal_forces_generic(fx, fy, worst_body);
    const unsigned int n_shape = tpl.nodes_per_cell();
    const double       G = material().shear_modulus(), lambda = material().lambda();
    double             min_j = std::numeric_limits<double>::max();
    fx.assign(n_nodes(), 0.0);
    fy.assign(n_nodes(), 0.0);
    std::vector<double> ex(n_shape), ey(n_shape), gx(n_shape), gy(n_shape);
    CellView            view(tpl);

    for (std::size_t b = 0; b < n_bodies(); ++b)
      {
        const std::size_t offset = first_node(b);
        const double      r = radius[b], inv_r = 1 / r;
        view.positions(&x[offset], &y[offset]);
        view.forces(&fx[offset], &fy[offset]);
        for (std::size_t c = 0; c < tpl.n_cells(); ++c)
          {
            const unsigned int *nodes = &tpl.cell_nodes[c * n_shape];
            for (unsigned int a = 0; a < n_shape; ++a)
              {
                ex[a] = view.x[nodes[a]];
                ey[a] = view.y[nodes[a]];
                gx[a] = gy[a] = 0;
              }
            // One pass per rule: the full rule carries G(F − F⁻ᵀ), the reduced one λ ln J F⁻ᵀ.
            for (const bool volumetric : {false, true})
              {
                const auto &rule = volumetric && selective ? tpl.reduced : tpl.full;
                for (unsigned int q = 0; q < rule.n_points; ++q)
                  {
                    const std::size_t cq = c * rule.n_points + q;
                    const double *dx = &rule.grad_x[cq * n_shape], *dy = &rule.grad_y[cq * n_shape];
                    double F00 = 0, F01 = 0, F10 = 0, F11 = 0;
                    for (unsigned int a = 0; a < n_shape; ++a)
                      {
                        F00 += ex[a] * dx[a];
                        F01 += ex[a] * dy[a];
                        F10 += ey[a] * dx[a];
                        F11 += ey[a] * dy[a];
                      }
                    F00 *= inv_r, F01 *= inv_r, F10 *= inv_r, F11 *= inv_r;
                    const double J = F00 * F11 - F01 * F10;
                    if (J < min_j)
                      {
                        min_j      = J;
                        worst_body = b;
                      }
                    // F⁻ᵀ = [[F11, −F10], [−F01, F00]] / J
                    const double i00 = F11 / J, i01 = -F10 / J, i10 = -F01 / J, i11 = F00 / J;
                    double P00, P01, P10, P11;
                    if (volumetric)
                      {
                        const double s = lambda * std::log(std::max(J, 1e-300));
                        P00 = s * i00, P01 = s * i01, P10 = s * i10, P11 = s * i11;
                      }
                    else
                      {
                        P00 = G * (F00 - i00), P01 = G * (F01 - i01), P10 = G * (F10 - i10), P11 = G * (F11 - i11);
                      }
                    // f_a = − ∫ P ∇N_a dA, ∇N = g/r, dA = w r²: factor w r.
                    const double w = rule.weight[cq] * r;
                    for (unsigned int a = 0; a < n_shape; ++a)
                      {
                        gx[a] -= w * (P00 * dx[a] + P01 * dy[a]);
                        gy[a] -= w * (P10 * dx[a] + P11 * dy[a]);
                      }
                  }
              }
            for (unsigned int a = 0; a < n_shape; ++a)
              {
                view.fx[nodes[a]] += gx[a];
                view.fy[nodes[a]] += gy[a];
              }
          }
        view.finish();
      }
    return min_j;
  }

  double SoftBodies::add_wall_penalty(const Domain &box, const double k_wall, std::vector<double> &fx,
                                      std::vector<double> &fy, std::array<double, 4> &wall_force) const
  {
    constexpr double   push_x[4] = {1, -1, 0, 0}, push_y[4] = {0, 0, 1, -1}; // inward wall normals
    const auto        &faces     = tpl.boundary_faces;
    const unsigned int m         = faces.nodes_per_face;
    double             energy    = 0;
    for (std::size_t body = 0; body < n_bodies(); ++body)
      {
        const std::size_t offset = first_node(body);
        for (unsigned int f = 0; f < faces.n_faces; ++f)
          for (unsigned int q = 0; q < faces.n_points; ++q)
            {
              const std::size_t fq = f * faces.n_points + q;
              const auto [px, py, tx, ty] = face_point(body, f, q);
              // Current length element: |dx/ds| ds (the radius cancels).
              const double ds   = std::hypot(tx, ty) * faces.weight[fq];
              const double d[4] = {box.x_min - px, px - box.x_max, box.y_min - py, py - box.y_max};
              for (unsigned int w = 0; w < 4; ++w)
                if (d[w] > 0)
                  {
                    const double f_line = k_wall * d[w] * ds;
                    wall_force[w] += f_line;
                    energy += 0.5 * f_line * d[w];
                    for (unsigned int a = 0; a < m; ++a)
                      {
                        const std::size_t i     = offset + faces.nodes[f * m + a];
                        const double      share = faces.value[fq * m + a] * f_line;
                        fx[i] += share * push_x[w];
                        fy[i] += share * push_y[w];
                      }
                  }
            }
      }
    return energy;
  }

  double SoftBodies::deepest_wall_overlap(const Domain &box) const
  {
    const auto &faces   = tpl.boundary_faces;
    double      deepest = 0;
    for (std::size_t body = 0; body < n_bodies(); ++body)
      for (unsigned int f = 0; f < faces.n_faces; ++f)
        for (unsigned int q = 0; q < faces.n_points; ++q)
          {
            const auto p = face_point(body, f, q);
            deepest      = std::max({deepest, box.x_min - p.x, p.x - box.x_max, box.y_min - p.y, p.y - box.y_max});
          }
    // The nodes too: with the penalty on the quadrature points alone, a node can sink between them.
    for (std::size_t body = 0; body < n_bodies(); ++body)
      for (const unsigned int k : tpl.boundary_nodes)
        {
          const std::size_t i = first_node(body) + k;
          deepest = std::max({deepest, box.x_min - x[i], x[i] - box.x_max, box.y_min - y[i], y[i] - box.y_max});
        }
    return deepest;
  }

  double SoftBodies::strain_energy() const
  {
    // W = G/2 (tr C − 2 − 2 ln J) on the full rule + λ/2 (ln J)² on the volumetric rule
    // (another law: its W_full and W_reduced).
    const unsigned int n_shape = tpl.nodes_per_cell();
    const double       G = law->shear_modulus(), lambda = law->lambda();
    double             w_sum = 0;
    CellView           view(tpl);
    for (std::size_t b = 0; b < n_bodies(); ++b)
      {
        const std::size_t offset = first_node(b);
        view.positions(&x[offset], &y[offset]);
        const double      inv_r = 1 / radius[b], r2 = radius[b] * radius[b];
        for (std::size_t c = 0; c < tpl.n_cells(); ++c)
          for (const bool volumetric : {false, true})
            {
              const auto &rule = volumetric && selective ? tpl.reduced : tpl.full;
              for (unsigned int q = 0; q < rule.n_points; ++q)
                {
                  const std::size_t cq = c * rule.n_points + q;
                  double F00 = 0, F01 = 0, F10 = 0, F11 = 0;
                  for (unsigned int a = 0; a < n_shape; ++a)
                    {
                      const unsigned int k = tpl.cell_nodes[c * n_shape + a];
                      F00 += view.x[k] * rule.grad_x[cq * n_shape + a];
                      F01 += view.x[k] * rule.grad_y[cq * n_shape + a];
                      F10 += view.y[k] * rule.grad_x[cq * n_shape + a];
                      F11 += view.y[k] * rule.grad_y[cq * n_shape + a];
                    }
                  F00 *= inv_r, F01 *= inv_r, F10 *= inv_r, F11 *= inv_r;
                  double density_w;
                  if (neo_hookean)
                    {
                      const double ln_j = std::log(F00 * F11 - F01 * F10);
                      density_w = volumetric ? 0.5 * lambda * ln_j * ln_j :
                                               0.5 * G * (F00 * F00 + F01 * F01 + F10 * F10 + F11 * F11 - 2 - 2 * ln_j);
                    }
                  else
                    density_w = volumetric ? law->energy_reduced({{F00, F01, F10, F11}}) :
                                             law->energy_full({{F00, F01, F10, F11}});
                  w_sum += density_w * rule.weight[cq] * r2;
                }
            }
      }
    return w_sum;
  }

  double SoftBodies::area(const std::size_t b) const
  {
    const unsigned int n_shape = tpl.nodes_per_cell();
    const std::size_t  offset  = first_node(b);
    double             a_sum   = 0;
    CellView           view(tpl);
    view.positions(&x[offset], &y[offset]);
    for (std::size_t c = 0; c < tpl.n_cells(); ++c)
      for (unsigned int q = 0; q < tpl.full.n_points; ++q)
        {
          const std::size_t cq = c * tpl.full.n_points + q;
          double F00 = 0, F01 = 0, F10 = 0, F11 = 0;
          for (unsigned int a = 0; a < n_shape; ++a)
            {
              const unsigned int k = tpl.cell_nodes[c * n_shape + a];
              F00 += view.x[k] * tpl.full.grad_x[cq * n_shape + a];
              F01 += view.x[k] * tpl.full.grad_y[cq * n_shape + a];
              F10 += view.y[k] * tpl.full.grad_x[cq * n_shape + a];
              F11 += view.y[k] * tpl.full.grad_y[cq * n_shape + a];
            }
          // J dA with ∇ = g/r and dA = w r²: (F·/r²) w r² = det of the raw sums × w.
          a_sum += (F00 * F11 - F01 * F10) * tpl.full.weight[cq];
        }
    return a_sum;
  }

  double SoftBodies::perimeter(const std::size_t b) const
  {
    // The length of the curved boundary faces (Gauss rule along each face), not the polygon of
    // the boundary nodes, which is shorter: 4πA/L² of an undeformed disc would exceed 1.
    const auto &faces  = tpl.boundary_faces;
    double      length = 0;
    for (unsigned int f = 0; f < faces.n_faces; ++f)
      for (unsigned int q = 0; q < faces.n_points; ++q)
        {
          const auto p = face_point(b, f, q);
          length += std::hypot(p.tx, p.ty) * faces.weight[f * faces.n_points + q];
        }
    return length;
  }

  SoftBodies::FacePoint SoftBodies::face_point(const std::size_t b, const unsigned int f, const unsigned int q) const
  {
    const auto        &faces = tpl.boundary_faces;
    const unsigned int m     = faces.nodes_per_face;
    const std::size_t  fq    = f * faces.n_points + q;
    FacePoint          p{0, 0, 0, 0};
    for (unsigned int a = 0; a < m; ++a)
      {
        const std::size_t i = first_node(b) + faces.nodes[f * m + a];
        p.x += faces.value[fq * m + a] * x[i];
        p.y += faces.value[fq * m + a] * y[i];
        p.tx += faces.derivative[fq * m + a] * x[i];
        p.ty += faces.derivative[fq * m + a] * y[i];
      }
    return p;
  }

  double SoftBodies::max_frequency(const double r, const double k_wall) const
  {
    SoftBodies probe(tpl, law, density, selective);
    probe.add_body(0, 0, r);
    return probe.max_frequencies(k_wall, 200)[0];
  }

  std::vector<double> SoftBodies::max_frequencies(const double k_wall, const unsigned int iterations) const
  {
    // All bodies at once, each with its own vector: one batched internal_forces() call per
    // difference serves every body (the bodies do not interact in it).
    SoftBodies         probe(*this);
    const std::size_t  n = n_nodes(), nb = tpl.n_nodes(), n_bodies_here = n_bodies();
    const auto        &x0 = x, &y0 = y;
    std::vector<double> ux(n), uy(n), fpx, fpy, fmx, fmy, wx, wy, lambda(n_bodies_here, 0.0);
    // Every body the same start: its ω_max does not depend on the bodies before it.
    for (std::size_t b = 0; b < n_bodies_here; ++b)
      {
        std::mt19937                           rng(1);
        std::uniform_real_distribution<double> u(-1, 1);
        for (std::size_t k = b * nb; k < (b + 1) * nb; ++k)
          ux[k] = u(rng), uy[k] = u(rng);
      }
    const auto        &faces = tpl.boundary_faces;
    const unsigned int m     = faces.nodes_per_face;
    std::size_t        unused;
    for (unsigned int it = 0; it < iterations; ++it)
      {
        for (std::size_t b = 0; b < n_bodies_here; ++b)
          {
            const std::size_t o = b * nb;
            const double      h = 1e-9 * radius[b];
            double            norm = 0;
            for (std::size_t k = o; k < o + nb; ++k)
              norm += ux[k] * ux[k] + uy[k] * uy[k];
            norm = std::sqrt(norm);
            for (std::size_t k = o; k < o + nb; ++k)
              {
                ux[k] /= norm, uy[k] /= norm;
                probe.x[k] = x0[k] + h * ux[k], probe.y[k] = y0[k] + h * uy[k];
              }
          }
        probe.internal_forces(fpx, fpy, unused);
        for (std::size_t b = 0; b < n_bodies_here; ++b)
          {
            const double h = 1e-9 * radius[b];
            for (std::size_t k = b * nb; k < (b + 1) * nb; ++k)
              probe.x[k] = x0[k] - h * ux[k], probe.y[k] = y0[k] - h * uy[k];
          }
        probe.internal_forces(fmx, fmy, unused);
        // The wall penalty on the whole boundary in both directions, K_w u = k_wall ∫ N_a u(s) ds
        // (e⊗e ≤ I, reference lengths as add_wall_penalty()): it bounds the penalty of any set of
        // wall contacts from above.
        wx.assign(n, 0.0), wy.assign(n, 0.0);
        for (std::size_t b = 0; k_wall > 0 && b < n_bodies_here; ++b)
          for (unsigned int f = 0; f < faces.n_faces; ++f)
            for (unsigned int q = 0; q < faces.n_points; ++q)
              {
                const std::size_t  fq = f * faces.n_points + q, o = b * nb;
                const double      *N  = &faces.value[fq * m];
                const unsigned int *nodes = &faces.nodes[f * m];
                double             sx = 0, sy = 0;
                for (unsigned int a = 0; a < m; ++a)
                  sx += N[a] * ux[o + nodes[a]], sy += N[a] * uy[o + nodes[a]];
                const double k_ds = k_wall * faces.weight[fq] * radius[b];
                for (unsigned int a = 0; a < m; ++a)
                  wx[o + nodes[a]] += k_ds * N[a] * sx, wy[o + nodes[a]] += k_ds * N[a] * sy;
              }
        // u ← M⁻¹ (K + K_w) u with K u = −(f(+h) − f(−h))/(2h); for unit u, |M⁻¹ K u| tends to the
        // largest eigenvalue ω²_max (M⁻¹K is similar to the symmetric M^-½ K M^-½).
        for (std::size_t b = 0; b < n_bodies_here; ++b)
          {
            const double h      = 1e-9 * radius[b];
            double       growth = 0;
            for (std::size_t k = b * nb; k < (b + 1) * nb; ++k)
              {
                ux[k] = (-(fpx[k] - fmx[k]) / (2 * h) + wx[k]) / probe.mass[k];
                uy[k] = (-(fpy[k] - fmy[k]) / (2 * h) + wy[k]) / probe.mass[k];
                growth += ux[k] * ux[k] + uy[k] * uy[k];
              }
            lambda[b] = std::sqrt(growth);
          }
      }
    for (double &l : lambda)
      l = std::sqrt(l);
    return lambda;
  }
} // namespace softpack
