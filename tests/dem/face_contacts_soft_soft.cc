// Soft against soft along the faces (MixtureSolver::Settings::face_contacts, doc/theory.md "Soft
// against soft along the faces") on the packing default template (Q2, 0 refinements, 2 boundary
// refinements, 8 contact points per face), two identical undeformed bodies, against the node law:
// (a) pressed together by an overlap δ = 0.02 R: the force is the exact circles' penalty integral
//     k ∫ d n ds within the bound from the face geometry and the rule, it is the same with the two
//     bodies numbered the other way round and under any rotation of the two (to round-off), and
//     each body's contact loads sum to minus the other's (action = reaction, to round-off);
// (b) one body orbiting the other at the same overlap: the force is continuous (consecutive
//     samples within the bound of a point's overlap and normal changes, and of the kinks between
//     faces), where the node law jumps by a node passing a corner of the other's polygon;
// (c) frictional (μ = 0.5): the orbiting body's springs build and saturate, the friction part of
//     the force reaching μ Σ f_n within the spread of the contact normals.
#include <softpack/dynamics/mixture_solver.h>

#include "../checks.h"

#include <deal.II/base/quadrature_lib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace softpack;
using softpack_tests::check;
using softpack_tests::check_below;

namespace
{
  const double R = 0.0025, rho = 2500, E = 5e6, nu = 0.495, k_n = 1e10, k_line = k_n / (2 * R);

  // Two soft bodies of radius R, far from the walls, frozen: no damping, so that the forces are
  // the positions' (and the springs') alone.
  struct Pair
  {
    DiscSystem    discs;
    Domain        domain{-20 * R, 20 * R, -20 * R, 20 * R};
    SoftBodies    soft;
    MixtureSolver solver;
    Pair(const SoftBodyTemplate &tpl, const NeoHookean &law, const bool faces, const double mu = 0)
      : soft(tpl, law, rho)
      , solver(make(faces, mu))
    {}

  private:
    MixtureSolver make(const bool faces, const double mu)
    {
      discs.resize(2);
      for (std::size_t i = 0; i < 2; ++i)
        discs.set_disc(i, R, rho);
      discs.x.assign(2, 0.0), discs.y.assign(2, 0.0), discs.soft.assign(2, 1);
      soft.add_body(0, 0, R), soft.add_body(0, 0, R);
      MixtureSolver::Settings s;
      s.law.normal_stiffness     = k_n;
      s.law.tangential_stiffness = 0.9 * k_n;
      s.law.friction             = mu;
      s.law.damping_ratio        = 0;
      s.line_stiffness           = k_line;
      s.soft_contact_modulus     = E / (1 - nu * nu);
      s.time_step                = 1e-8;
      s.skin                     = 0.1 * R;
      s.face_contacts            = faces;
      return MixtureSolver(discs, soft, {0, 1}, domain, s);
    }
  };

  // Body b undeformed, rotated by theta, centred at (cx, cy).
  void place(SoftBodies &soft, const SoftBodyTemplate &tpl, const std::size_t b, const double theta, const double cx,
             const double cy)
  {
    const double      c = std::cos(theta), s = std::sin(theta);
    const std::size_t o = soft.first_node(b);
    for (std::size_t k = 0; k < tpl.n_nodes(); ++k)
      {
        soft.x[o + k] = cx + R * (c * tpl.reference_x[k] - s * tpl.reference_y[k]);
        soft.y[o + k] = cy + R * (s * tpl.reference_x[k] + c * tpl.reference_y[k]);
      }
  }

  // Contact load on each body: Σ over its nodes of the node forces less the internal ones.
  std::array<std::array<double, 2>, 2> body_loads(Pair &p, const SoftBodyTemplate &tpl)
  {
    std::vector<double> fx, fy;
    std::size_t         body;
    p.soft.internal_forces(fx, fy, body);
    std::array<std::array<double, 2>, 2> load{};
    for (std::size_t b = 0; b < 2; ++b)
      for (std::size_t k = p.soft.first_node(b); k < p.soft.first_node(b) + tpl.n_nodes(); ++k)
        load[b][0] += p.solver.node_forces_x()[k] - fx[k], load[b][1] += p.solver.node_forces_y()[k] - fy[k];
    return load;
  }

  // The pair's contact from the network: force by body 0 on body 1 and Σ f_n over its points.
  struct PairForce
  {
    double fx = 0, fy = 0, fn = 0;
  };
  PairForce pair_force(const Pair &p)
  {
    PairForce f;
    for (const auto &c : p.solver.network().contacts)
      if (c.i == 0 && c.j == 1)
        f = {c.fx, c.fy, c.normal_force};
    return f;
  }

  struct Ripple
  {
    double mean = 0, min = INFINITY, max = -INFINITY, jump = 0;
    double last_x = NAN, last_y = NAN;
    void   add(const double fx, const double fy, const double f_norm)
    {
      if (!std::isnan(last_x))
        jump = std::max(jump, std::hypot(fx - last_x, fy - last_y));
      last_x = fx, last_y = fy, min = std::min(min, f_norm), max = std::max(max, f_norm);
    }
  };
} // namespace

int main()
{
  const NeoHookean       law(E, nu);
  const SoftBodyTemplate tpl(0, 2, 2, 8);
  const auto            &faces = tpl.contact_faces;
  std::printf("template: %zu nodes, %u faces, %u contact points per face\n", tpl.n_nodes(), faces.n_faces,
              faces.n_points);

  // The boundary curve's geometry, sampled finely along every face: its largest radial deviation
  // ε from the unit circle, the largest angle α between its normal and the radius, the kink κ
  // between two faces at a vertex, and the longest face h (reference lengths).
  const FaceCurve curve(faces);
  const unsigned int m = faces.nodes_per_face;
  double eps = 0, alpha = 0, kink = 0, h = 0;
  {
    std::vector<double> N(m), dN(m), d2N(m);
    for (unsigned int f = 0; f < faces.n_faces; ++f)
      {
        double len = 0;
        for (unsigned int q = 0; q < faces.n_points; ++q)
          len += faces.weight[f * faces.n_points + q];
        h = std::max(h, len);
        for (unsigned int k = 0; k <= 1000; ++k)
          {
            curve.shape(k / 1000.0, N.data(), dN.data(), d2N.data());
            double x = 0, y = 0, tx = 0, ty = 0;
            for (unsigned int a = 0; a < m; ++a)
              {
                const unsigned int n = faces.nodes[f * m + a];
                x += N[a] * tpl.reference_x[n], y += N[a] * tpl.reference_y[n];
                tx += dN[a] * tpl.reference_x[n], ty += dN[a] * tpl.reference_y[n];
              }
            const double r = std::hypot(x, y);
            eps   = std::max(eps, std::abs(r - 1));
            alpha = std::max(alpha, std::abs(x * tx + y * ty) / (r * std::hypot(tx, ty))); // sin of the angle
            if (k == 0 || k == 1000) // at a vertex: the tangent against the circle's, twice is the kink
              kink = std::max(kink, 2 * std::asin(std::min(1.0, std::abs(x * tx + y * ty) / (r * std::hypot(tx, ty)))));
          }
      }
  }
  std::printf("curve: largest |r - 1| %.3e, normal off the radius by up to %.3e rad, kink at a vertex %.3e rad, "
              "longest face %.4f\n", eps, std::asin(alpha), kink, h);

  // The exact circles' penalty integral at centre distance 2R − δ, both passes at half the
  // penalty: F = k_line R ∫ (R − |p − c_B|) (c_B − p)_x/|p − c_B| dθ over A's circle (the two
  // passes are mirror images), by a fine midpoint rule (200000 points).
  const double delta = 0.02 * R;
  double       f_ref = 0;
  for (unsigned int k = 0, n = 200000; k < n; ++k)
    {
      const double t = -M_PI + 2 * M_PI * (k + 0.5) / n, px = R * std::cos(t), py = R * std::sin(t);
      const double d = std::hypot(px - (2 * R - delta), py);
      if (d < R)
        f_ref += k_line * (R - d) * R * (2 * M_PI / n) * ((2 * R - delta) - px) / d;
    }

  // The bound on |F − F_ref| (derived in doc/validation.md, "Soft against soft along the faces"):
  // the depth along A is d(s) = δ − s²/R near the axis, d = c u − u²/R with u = s₀ − s at the two
  // edges s₀ = √(Rδ) of the lens, c = 2√(δ/R); on a face cut by an edge the rule's error is that
  // on c u₊ − u₊²/R, at most c K₁ h² + K₂ h³/R (K₁, K₂: the Peano constants of the rule on the
  // unit interval for (s − t)₊ and (s − t)₊²); two edges per pass, two passes at half the penalty.
  // Geometry: each surface within ε R of the circle moves a depth by ≤ 2 ε R over the points in
  // contact (the lens and up to a face beyond each end), and a normal off the radius by ≤ α
  // turns a point's force by α.
  double K1 = 0, K2 = 0;
  {
    const dealii::QGauss<1> rule(faces.n_points);
    for (unsigned int k = 0; k <= 20000; ++k)
      {
        const double t = k / 20000.0;
        double       e1 = std::pow(1 - t, 2) / 2, e2 = std::pow(1 - t, 3) / 3;
        for (unsigned int i = 0; i < rule.size(); ++i)
          if (rule.point(i)[0] > t)
            e1 -= rule.weight(i) * (rule.point(i)[0] - t), e2 -= rule.weight(i) * std::pow(rule.point(i)[0] - t, 2);
        K1 = std::max(K1, std::abs(e1)), K2 = std::max(K2, std::abs(e2));
      }
  }
  const double c_edge = 2 * std::sqrt(delta / R), theta_lens = std::sqrt(delta / R) * 1.01, h_R = h * R;
  const double bound_rule = 2 * k_line * (c_edge * K1 * h_R * h_R + K2 * h_R * h_R * h_R / R);
  const double bound_geom = k_line * 2 * eps * R * 2 * (theta_lens + h) * R + std::asin(alpha) * f_ref;
  const double bound      = bound_rule + bound_geom;
  std::printf("F_ref / (k_line R^2) %.6e; bound: rule %.2e (K1 %.3e, K2 %.3e) + geometry %.2e = %.3f of F_ref\n",
              f_ref / (k_line * R * R), bound_rule / f_ref, K1, K2, bound_geom / f_ref, bound / f_ref);

  // (a) A at the origin, B at (2R − δ, 0), both unrotated, then both rotated by a few angles
  // (each on its own), with the bodies numbered both ways.
  {
    double worst_ref = 0, worst_swap = 0, worst_reaction = 0, nodes_ratio = 0;
    const double angles[4][2] = {{0, 0}, {0.1, 0.3}, {0.7, -0.2}, {0.25, 1.1}};
    for (const auto &ang : angles)
      {
        Pair ab(tpl, law, true), ba(tpl, law, true);
        place(ab.soft, tpl, 0, ang[0], 0, 0), place(ab.soft, tpl, 1, ang[1], 2 * R - delta, 0);
        place(ba.soft, tpl, 1, ang[0], 0, 0), place(ba.soft, tpl, 0, ang[1], 2 * R - delta, 0);
        ab.solver.initialise(), ba.solver.initialise();
        const auto la = body_loads(ab, tpl), lb = body_loads(ba, tpl);
        // The left body's load: body 0 in ab, body 1 in ba.
        const double F = std::hypot(la[0][0], la[0][1]);
        worst_ref  = std::max(worst_ref, std::abs(F - f_ref));
        worst_swap = std::max(worst_swap, std::hypot(la[0][0] - lb[1][0], la[0][1] - lb[1][1]) / F);
        worst_reaction =
          std::max({worst_reaction, std::hypot(la[0][0] + la[1][0], la[0][1] + la[1][1]) / F,
                    std::hypot(lb[0][0] + lb[1][0], lb[0][1] + lb[1][1]) / F});
        std::printf("(a) rotations %.2f %.2f: F/F_ref %.5f, direction off the axis %.5f rad\n", ang[0], ang[1],
                    F / f_ref, std::atan2(la[0][1], -la[0][0]));
        Pair nd(tpl, law, false);
        place(nd.soft, tpl, 0, ang[0], 0, 0), place(nd.soft, tpl, 1, ang[1], 2 * R - delta, 0);
        nd.solver.initialise();
        const auto ln = body_loads(nd, tpl);
        nodes_ratio = std::max(nodes_ratio, std::abs(std::hypot(ln[0][0], ln[0][1]) / f_ref - 1));
      }
    std::printf("(a) nodes: largest |F/F_ref - 1| %.4f\n", nodes_ratio);
    check_below("(a) faces: |F - F_ref| / bound, worst", worst_ref / bound, 1);
    check("(a) faces: bodies numbered the other way: |dF|/F (round-off)", worst_swap, 0, 1e-12);
    check("(a) faces: |F_A + F_B|/F (action = reaction, round-off)", worst_reaction, 0, 1e-12);
  }

  // (b) B orbits A at centre distance 2R − δ over a quarter turn (the template's symmetry) in
  // 1/8° steps, neither rotating. Between two samples B moves by (2R − δ)Δ: a point's overlap
  // changes by at most that times the sine of its normal's angle to the motion's normal, ≤ θ_l + α
  // over the lens, its normal turns by at most 2Δ (the faces' curvature ≤ 1/R to 1 %) or, at a
  // vertex of the other body, by the kink κ: |ΔF| ≤ k_line R [(2R − δ)Δ sin(θ_l + α) W + δ 2.02 Δ W
  // + n_v w δ κ], W = 2θ_l + 2h the points in contact, n_v = 2 passes × (2θ_l/h + 2) vertices, at half
  // the penalty, w the largest point length.
  const unsigned int n_angles = 720;
  const double       step     = 0.5 * M_PI / n_angles;
  double             w_max    = 0;
  for (const double w : faces.weight)
    w_max = std::max(w_max, w);
  const double W   = 2 * theta_lens + 2 * h;
  const double n_v = 2 * (2 * theta_lens / h + 2) * 0.5;
  const double bound_step = k_line *
                            ((2 * R - delta) * step * std::sin(theta_lens + std::asin(alpha)) * W * R +
                             delta * 2.02 * step * W * R + n_v * w_max * R * delta * kink) /
                            f_ref;
  // The sweep at 1/8° and again at 1/32°: a continuous force's largest step shrinks with the
  // sample spacing, a jump does not.
  auto sweep = [&](const unsigned int n, const bool faces_law) {
    Ripple       r;
    Pair         p(tpl, law, faces_law);
    const double d_angle = 0.5 * M_PI / n;
    place(p.soft, tpl, 0, 0, 0, 0);
    for (unsigned int k = 0; k < n; ++k)
      {
        const double a = d_angle * k;
        place(p.soft, tpl, 1, 0, (2 * R - delta) * std::cos(a), (2 * R - delta) * std::sin(a));
        p.solver.initialise();
        const auto f = pair_force(p);
        r.add(f.fx / f_ref, f.fy / f_ref, std::hypot(f.fx, f.fy) / f_ref);
        r.mean += std::hypot(f.fx, f.fy) / f_ref / n;
      }
    return r;
  };
  const Ripple rip[2] = {sweep(n_angles, false), sweep(n_angles, true)};
  const Ripple fine[2] = {sweep(4 * n_angles, false), sweep(4 * n_angles, true)};
  std::printf("F / F_ref over a quarter turn of B around A   mean      min      max   max |dF|/F_ref per 1/8 deg, per 1/32 deg\n");
  for (int law_k = 0; law_k < 2; ++law_k)
    std::printf("  %-6s                                   %8.5f %8.5f %8.5f %9.2e %9.2e\n", law_k ? "faces" : "nodes",
                rip[law_k].mean, rip[law_k].min, rip[law_k].max, rip[law_k].jump, fine[law_k].jump);
  const double kinks = k_line * n_v * w_max * R * delta * kink / f_ref;
  std::printf("(b) bound on |dF|/F_ref per step %.2e (of it the kinks %.2e); at 1/32 deg %.2e\n", bound_step, kinks,
              (bound_step - kinks) / 4 + kinks);
  std::printf("(b) nodes: largest step at 1/32 deg / at 1/8 deg %.3f (a jump)\n", fine[0].jump / rip[0].jump);
  check_below("(b) faces: largest step / bound", rip[1].jump / bound_step, 1);
  check_below("(b) faces: largest step at 1/32 deg / its bound", fine[1].jump / ((bound_step - kinks) / 4 + kinks), 1);
  check_below("(b) faces: largest step at 1/32 deg / at 1/8 deg (continuous: ~1/4)", fine[1].jump / rip[1].jump, 0.5);
  check_below("(b) faces: largest step / the node law's", rip[1].jump / rip[0].jump, 1);
  check_below("(b) faces: ripple / the node law's", (rip[1].max - rip[1].min) / (rip[0].max - rip[0].min), 1);
  check_below("(b) faces: |mean F/F_ref - 1| / bound", std::abs(rip[1].mean - 1) / (bound / f_ref), 1);

  // (c) μ = 0.5: B orbits A by a rigid rotation about A's centre at the angular rate ω, its node
  // velocities set to it before every step and its masses raised 1e12-fold so that the forces do
  // not change them: B slides over A by (2R − δ)ω dt per step. The friction part of the force,
  // F − F₀ (F₀ frictionless at the same positions), is μ Σ f_n,q t_q once every spring saturates:
  // |F − F₀| ≤ μ Σ f_n,q always, and ≥ μ Σ f_n,q cos β once saturated, β the largest angle between
  // two contact normals, ≤ 2 (θ_l + α + κ).
  {
    const double mu = 0.5, omega = 1e4, dt = 1e-8; // B slides 2e-4 R per step
    Pair         p(tpl, law, true, mu);
    place(p.soft, tpl, 0, 0, 0, 0), place(p.soft, tpl, 1, 0, 2 * R - delta, 0);
    for (auto &mass : p.soft.mass)
      mass *= 1e12;
    p.solver.initialise();
    // Saturation needs a slide of about μ δ k_n/k_t ≈ 0.011 R; run to 0.05 R.
    const unsigned int n_steps = std::ceil(0.05 * R / ((2 * R - delta) * omega * dt));
    std::vector<double> ratio;
    double              coulomb = 0;
    for (unsigned int k = 0; k <= n_steps; ++k)
      {
        for (std::size_t j = p.soft.first_node(1); j < p.soft.first_node(1) + tpl.n_nodes(); ++j)
          p.soft.vx[j] = -omega * p.soft.y[j], p.soft.vy[j] = omega * p.soft.x[j];
        for (std::size_t j = 0; j < tpl.n_nodes(); ++j)
          p.soft.vx[j] = p.soft.vy[j] = 0;
        p.solver.step(0, 0);
        if (k % (n_steps / 10) != 0 && k != n_steps)
          continue;
        Pair frictionless(tpl, law, true, 0);
        frictionless.soft.x = p.soft.x, frictionless.soft.y = p.soft.y;
        frictionless.solver.initialise();
        const auto f = pair_force(p), f0 = pair_force(frictionless);
        ratio.push_back(std::hypot(f.fx - f0.fx, f.fy - f0.fy) / (mu * f.fn));
        coulomb = std::max(coulomb, ratio.back());
        std::printf("(c) slide %.4f R: |F - F0| / (mu sum f_n) %.6f, sum f_n / F_ref %.5f\n",
                    (2 * R - delta) * omega * dt * (k + 1) / R, ratio.back(), f.fn / f_ref);
      }
    const double beta = 2 * (theta_lens + std::asin(alpha) + kink);
    check_below("(c) the spring builds: first sample's ratio", ratio[1], 0.9);
    check_below("(c) Coulomb: largest |F - F0| / (mu sum f_n) - 1", coulomb - 1, 1e-12);
    check_below("(c) saturated: 1 - last ratio, over 1 - cos(beta)", (1 - ratio.back()) / (1 - std::cos(beta)), 1);
  }
  return softpack_tests::report();
}
