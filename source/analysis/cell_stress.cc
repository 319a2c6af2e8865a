#include <softpack/analysis/cell_stress.h>
#include <softpack/analysis/packing_metrics.h>

#include <algorithm>
#include <cmath>

namespace softpack
{
  const char *composition_name(const CellComposition c)
  {
    switch (c)
      {
        case CellComposition::hard:
          return "hard";
        case CellComposition::mixed:
          return "mixed";
        case CellComposition::soft:
          return "soft";
      }
    return "?";
  }

  std::map<unsigned int, CoaxialityGroup> pool_orders(const std::map<unsigned int, CoaxialityGroup> &by_order,
                                                      const unsigned int                             tail)
  {
    std::map<unsigned int, CoaxialityGroup> pooled;
    for (unsigned int n = 3; n <= tail; ++n)
      pooled[n] = {};
    for (const auto &[n, g] : by_order)
      pooled[std::max(3u, std::min(n, tail))].add(g);
    return pooled;
  }

  double major_direction(const std::array<double, 3> &t)
  {
    double theta = 0.5 * std::atan2(2 * t[2], t[0] - t[1]);
    if (theta < 0)
      theta += M_PI;
    return theta >= M_PI ? theta - M_PI : theta;
  }

  std::array<double, 3> polygon_second_moment(const std::vector<Vector2> &p)
  {
    // Green's theorem about the first vertex (small numbers), then shifted to the centroid.
    double a = 0, cx = 0, cy = 0, jxx = 0, jyy = 0, jxy = 0;
    const std::size_t n = p.size();
    for (std::size_t k = 0; k < n; ++k)
      {
        const Vector2 u = p[k] - p[0], w = p[(k + 1) % n] - p[0];
        const double  c = cross(u, w);
        a += c / 2;
        cx += c * (u[0] + w[0]) / 6;
        cy += c * (u[1] + w[1]) / 6;
        jxx += c * (u[0] * u[0] + u[0] * w[0] + w[0] * w[0]) / 12;
        jyy += c * (u[1] * u[1] + u[1] * w[1] + w[1] * w[1]) / 12;
        jxy += c * (u[0] * w[1] + 2 * u[0] * u[1] + 2 * w[0] * w[1] + w[0] * u[1]) / 24;
      }
    if (a == 0)
      return {{0, 0, 0}};
    cx /= a;
    cy /= a;
    return {{jxx - a * cx * cx, jyy - a * cy * cy, jxy - a * cx * cy}};
  }

  CellStresses compute_cell_stresses(const ContactNetwork &net, const CellNetwork &cn, const QuadronSet &qs)
  {
    CellStresses s;
    const std::size_t n_bodies = net.bodies.size();
    s.particle_stress.assign(n_bodies, {{0, 0, 0}});

    // σ_g = −(1/A_g) Σ ℓ ⊗ f, f the force on g, ℓ from g's centroid to the contact point: the
    // minus sign makes compression positive, as in Love–Weber's σ of the whole packing.
    double weight = 0;
    for (std::size_t g = 0; g < n_bodies; ++g)
      {
        if (qs.particle_area[g] <= 0)
          continue;
        double xx = 0, yy = 0, xy = 0, yx = 0;
        const Vector2 x{{net.bodies[g].x, net.bodies[g].y}};
        for (const auto k : cn.bearing_contacts[g])
          {
            const auto   &c    = net.contacts[k];
            const double  sign = c.i == int(g) ? -1.0 : 1.0; // (fx, fy) acts on j
            const Vector2 l    = cn.periodic.difference({{c.x, c.y}}, x);
            xx += l[0] * sign * c.fx;
            yy += l[1] * sign * c.fy;
            xy += l[0] * sign * c.fy;
            yx += l[1] * sign * c.fx;
          }
        const double a = qs.particle_area[g];
        s.particle_stress[g] = {{-xx / a, -yy / a, -0.5 * (xy + yx) / a}};
        for (int i = 0; i < 3; ++i)
          s.region_stress[i] += a * s.particle_stress[g][i];
        weight += a;
      }
    if (weight > 0)
      for (auto &v : s.region_stress)
        v /= weight;

    // σ_c: the quadron-area weighted mean of its particles' stresses.
    s.cells.resize(cn.cells.size());
    for (const auto &q : qs.quadrons)
      for (int i = 0; i < 3; ++i)
        s.cells[q.cell].stress[i] += q.area * s.particle_stress[q.particle][i];
    double h_sum = 0, coaxial_sum = 0;
    for (std::size_t c = 0; c < cn.cells.size(); ++c)
      {
        auto &cell = s.cells[c];
        for (auto &v : cell.stress)
          v = qs.cell_weight[c] > 0 ? v / qs.cell_weight[c] : 0;
        const auto p = principal_values(cell.stress);
        cell.major       = p[0];
        cell.minor       = p[1];
        cell.h           = p[0] + p[1] > 0 ? (p[0] - p[1]) / (p[0] + p[1]) : 0;
        cell.theta_sigma = major_direction(cell.stress);
        const auto j     = polygon_second_moment(cn.faces[cn.cells[c].face].polygon);
        const auto pj    = principal_values(j);
        cell.theta_c     = major_direction(j);
        cell.shape_anisotropy = pj[0] + pj[1] > 0 ? (pj[0] - pj[1]) / (pj[0] + pj[1]) : 0;
        cell.cos_2delta       = std::cos(2 * (cell.theta_c - cell.theta_sigma));
        const auto &corners   = cn.faces[cn.cells[c].face].particles;
        for (const auto g : corners)
          cell.n_soft_corners += net.bodies[g].soft;
        cell.composition = cell.n_soft_corners == 0              ? CellComposition::hard :
                           cell.n_soft_corners == corners.size() ? CellComposition::soft :
                                                                   CellComposition::mixed;
        h_sum += cell.h;
        coaxial_sum += cell.cos_2delta;
        s.coaxiality_by_order[cn.cells[c].order].add(cell.cos_2delta);
        s.coaxiality_by_composition[unsigned(cell.composition)].add(cell.cos_2delta);
      }
    const std::size_t n_cells = s.cells.size();
    s.mean_h     = n_cells ? h_sum / n_cells : 0;
    s.coaxiality = n_cells ? coaxial_sum / n_cells : 0;
    // h̄ at round-off level (a lattice under isotropic load) makes ĥ = h/h̄ noise: leave it 0.
    for (auto &cell : s.cells)
      cell.h_hat = s.mean_h > 1e-12 ? cell.h / s.mean_h : 0;
    return s;
  }

  std::vector<double> orientation_joint_pdf(const CellStresses &s, const unsigned int n_bins)
  {
    std::vector<double> joint(n_bins * n_bins, 0), pc(n_bins, 0), ps(n_bins, 0);
    auto bin = [&](const double theta) {
      const int b = int(theta / M_PI * n_bins);
      return unsigned(std::min<int>(std::max(b, 0), n_bins - 1));
    };
    for (const auto &c : s.cells)
      {
        const unsigned a = bin(c.theta_c), b = bin(c.theta_sigma);
        joint[a * n_bins + b] += 1;
        pc[a] += 1;
        ps[b] += 1;
      }
    // With counts: P(a,b)/(P(a)P(b)) = N n_ab / (n_a n_b), the bin widths cancel.
    const double n = s.cells.size();
    for (unsigned a = 0; a < n_bins; ++a)
      for (unsigned b = 0; b < n_bins; ++b)
        joint[a * n_bins + b] = pc[a] > 0 && ps[b] > 0 ? n * joint[a * n_bins + b] / (pc[a] * ps[b]) : 0;
    return joint;
  }
} // namespace softpack
