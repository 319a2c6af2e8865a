#include <softpack/contact/face_curve.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace softpack
{
  namespace
  {
    // The n Gauss–Legendre points on [0, 1], ascending (QGauss<1>'s order): Newton on P_n.
    std::vector<double> gauss_points(const unsigned int n)
    {
      std::vector<double> t(n);
      for (unsigned int i = 0; i < n; ++i)
        {
          double z = std::cos(M_PI * (i + 0.75) / (n + 0.5));
          for (int it = 0; it < 100; ++it)
            {
              double p0 = 1, p1 = z;
              for (unsigned int k = 2; k <= n; ++k)
                {
                  const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
                  p0 = p1, p1 = p2;
                }
              const double pn = n == 0 ? 1 : p1, pm = n == 1 ? 1 : p0;
              const double dp = n * (z * pn - pm) / (z * z - 1);
              const double dz = pn / dp;
              z -= dz;
              if (std::abs(dz) < 1e-16)
                break;
            }
          t[n - 1 - i] = 0.5 * (1 + z);
        }
      return t;
    }
  } // namespace

  FaceCurve::FaceCurve(const SoftBodyTemplate::BoundaryFaces &faces)
    : m(faces.nodes_per_face)
  {
    // FE_Q(p)'s support points on a line: the Gauss–Lobatto points, vertices first.
    switch (m)
      {
        case 2:
          support = {0, 1};
          break;
        case 3:
          support = {0, 1, 0.5};
          break;
        case 4:
          support = {0, 1, 0.5 * (1 - 1 / std::sqrt(5.0)), 0.5 * (1 + 1 / std::sqrt(5.0))};
          break;
        case 5:
          support = {0, 1, 0.5 * (1 - std::sqrt(3.0 / 7)), 0.5, 0.5 * (1 + std::sqrt(3.0 / 7))};
          break;
        default:
          throw std::logic_error("FaceCurve: faces of " + std::to_string(m) + " nodes (degree 1 to 4 only)");
      }
    inverse_gap.assign(m * m, 0);
    for (unsigned int a = 0; a < m; ++a)
      for (unsigned int b = 0; b < m; ++b)
        if (b != a)
          inverse_gap[a * m + b] = 1 / (support[a] - support[b]);
    const std::vector<double> xi = gauss_points(faces.n_points);
    std::vector<double>       N(m), dN(m), d2N(m);
    direction.assign(faces.n_faces, 0);
    for (unsigned int f = 0; f < faces.n_faces; ++f)
      for (unsigned int q = 0; q < faces.n_points; ++q)
        {
          shape(xi[q], N.data(), dN.data(), d2N.data());
          const std::size_t fq = std::size_t(f) * faces.n_points + q;
          double            along = 0; // Σ_a (dN_a/ds)(dN_a/dξ): its sign is that of dξ/ds
          for (unsigned int a = 0; a < m; ++a)
            {
              if (std::abs(N[a] - faces.value[fq * m + a]) > 1e-10)
                throw std::logic_error("FaceCurve: the face basis does not reproduce the template's shape values");
              along += faces.derivative[fq * m + a] * dN[a];
            }
          direction[f] += along;
        }
    for (auto &d : direction)
      d = d > 0 ? 1 : -1;
    // Faces meet at their vertex nodes (a = 0: ξ = 0, a = 1: ξ = 1), two at each.
    next.assign(2 * faces.n_faces, {faces.n_faces, 0});
    for (unsigned int f = 0; f < faces.n_faces; ++f)
      for (unsigned int e = 0; e < 2; ++e)
        for (unsigned int g = 0; g < faces.n_faces; ++g)
          for (unsigned int e2 = 0; e2 < 2; ++e2)
            if (g != f && faces.nodes[g * m + e2] == faces.nodes[f * m + e])
              next[2 * f + e] = {g, e2};
    for (const auto &n : next)
      if (n.first == faces.n_faces)
        throw std::logic_error("FaceCurve: a boundary vertex with one face");
    d_end.assign(2 * m, 0);
    for (unsigned int e = 0; e < 2; ++e)
      shape(e, N.data(), &d_end[e * m], d2N.data());
  }

  std::array<double, 2> FaceCurve::end_tangent(const double *x, const double *y, const unsigned int *nodes,
                                               const unsigned int end) const
  {
    double tx = 0, ty = 0;
    for (unsigned int a = 0; a < m; ++a)
      tx += d_end[end * m + a] * x[nodes[a]], ty += d_end[end * m + a] * y[nodes[a]];
    return {{tx, ty}};
  }

  void FaceCurve::shape(const double xi, double *value, double *d1, double *d2) const
  {
    if (m == 3) // Q2, support points 0, 1, 1/2: the packing template's faces, in closed form
      {
        value[0] = 2 * (xi - 1) * (xi - 0.5), value[1] = 2 * xi * (xi - 0.5), value[2] = 4 * xi * (1 - xi);
        d1[0] = 4 * xi - 3, d1[1] = 4 * xi - 1, d1[2] = 4 - 8 * xi;
        d2[0] = 4, d2[1] = 4, d2[2] = -8;
        return;
      }
    // Lagrange basis: L_a = Π_{b≠a} (ξ − ξ_b)/(ξ_a − ξ_b), its derivatives by the product rule.
    for (unsigned int a = 0; a < m; ++a)
      {
        double v = 1, g = 0, h = 0; // the product over the factors so far and its two derivatives
        for (unsigned int b = 0; b < m; ++b)
          if (b != a)
            {
              const double c = inverse_gap[a * m + b], u = (xi - support[b]) * c;
              h = h * u + 2 * g * c;
              g = g * u + v * c;
              v = v * u;
            }
        value[a] = v, d1[a] = g, d2[a] = h;
      }
  }

  double FaceCurve::bulge(const double *x, const double *y, const unsigned int *nodes) const
  {
    const double x0 = x[nodes[0]], y0 = y[nodes[0]], ex = x[nodes[1]] - x0, ey = y[nodes[1]] - y0;
    double       d2 = 0;
    for (unsigned int a = 2; a < m; ++a)
      {
        const double dx = x[nodes[a]] - (x0 + support[a] * ex), dy = y[nodes[a]] - (y0 + support[a] * ey);
        d2 = std::max(d2, dx * dx + dy * dy);
      }
    return (m == 3 ? 1 : 2) * std::sqrt(d2);
  }

  FaceCurve::Closest FaceCurve::closest(const double *x, const double *y, const unsigned int *nodes, const double px,
                                        const double py) const
  {
    if (m == 3)
      return closest_q2(x, y, nodes, px, py);
    double N[5], dN[5], d2N[5];
    // Start at the foot on the chord between the two vertices.
    const double ex = x[nodes[1]] - x[nodes[0]], ey = y[nodes[1]] - y[nodes[0]];
    const double e2 = ex * ex + ey * ey;
    double       xi = e2 > 0 ? std::clamp(((px - x[nodes[0]]) * ex + (py - y[nodes[0]]) * ey) / e2, 0.0, 1.0) : 0.5;
    Closest      c{};
    // A face is a mildly curved arc (its sagitta a few % of its chord): from the chord's foot
    // (off by ~1e-3 in ξ) Newton is at round-off in three steps; three, always, so that the work
    // (and the bits) never depend on a tolerance. (The distance is stationary in ξ: its error is
    // the square of ξ's.)
    constexpr int steps = 3;
    for (int it = 0; it <= steps; ++it)
      {
        shape(xi, N, dN, d2N);
        double qx = 0, qy = 0, tx = 0, ty = 0, sx = 0, sy = 0;
        for (unsigned int a = 0; a < m; ++a)
          {
            qx += N[a] * x[nodes[a]], qy += N[a] * y[nodes[a]];
            tx += dN[a] * x[nodes[a]], ty += dN[a] * y[nodes[a]];
            sx += d2N[a] * x[nodes[a]], sy += d2N[a] * y[nodes[a]];
          }
        c = {xi, qx, qy, tx, ty, (qx - px) * (qx - px) + (qy - py) * (qy - py)};
        if (it == steps)
          break;
        const double g = (qx - px) * tx + (qy - py) * ty, t2 = tx * tx + ty * ty;
        double       h = t2 + (qx - px) * sx + (qy - py) * sy;
        if (!(h > 0.1 * t2)) // far from the curve on its concave side: a gradient step
          h = t2;
        if (!(h > 0))
          break;
        xi = std::clamp(xi - g / h, 0.0, 1.0);
      }
    return c;
  }
} // namespace softpack

namespace softpack
{
  FaceCurve::Closest FaceCurve::closest_q2(const double *x, const double *y, const unsigned int *nodes, const double px,
                                           const double py) const
  {
    // The Q2 face as a polynomial, x(ξ) = a + b ξ + c ξ² (nodes at ξ = 0, 1, 1/2), relative to p:
    // the same Newton steps as the general case, without the basis.
    const double ax = x[nodes[0]] - px, ay = y[nodes[0]] - py;
    const double x1 = x[nodes[1]] - px, y1 = y[nodes[1]] - py, x2 = x[nodes[2]] - px, y2 = y[nodes[2]] - py;
    const double bx = -3 * ax - x1 + 4 * x2, by = -3 * ay - y1 + 4 * y2;
    const double cx = 2 * ax + 2 * x1 - 4 * x2, cy = 2 * ay + 2 * y1 - 4 * y2;
    const double ex = x1 - ax, ey = y1 - ay, e2 = ex * ex + ey * ey;
    double       xi = e2 > 0 ? std::clamp(-(ax * ex + ay * ey) / e2, 0.0, 1.0) : 0.5;
    constexpr int steps = 3; // as in closest()
    for (int it = 0; it < steps; ++it)
      {
        const double qx = ax + xi * (bx + xi * cx), qy = ay + xi * (by + xi * cy);
        const double tx = bx + 2 * xi * cx, ty = by + 2 * xi * cy;
        const double g = qx * tx + qy * ty, t2 = tx * tx + ty * ty;
        double       h = t2 + 2 * (qx * cx + qy * cy);
        if (!(h > 0.1 * t2))
          h = t2;
        if (!(h > 0))
          break;
        xi = std::clamp(xi - g / h, 0.0, 1.0);
      }
    const double qx = ax + xi * (bx + xi * cx), qy = ay + xi * (by + xi * cy);
    return {xi, qx + px, qy + py, bx + 2 * xi * cx, by + 2 * xi * cy, qx * qx + qy * qy};
  }
} // namespace softpack
