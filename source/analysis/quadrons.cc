#include <softpack/analysis/quadrons.h>

#include <cmath>

namespace softpack
{
  QuadronSet compute_quadrons(const CellNetwork &cn)
  {
    QuadronSet qs;
    qs.particle_area.assign(cn.contact_mean.size(), 0.0);
    qs.cell_weight.assign(cn.cells.size(), 0.0);
    for (unsigned int c = 0; c < cn.cells.size(); ++c)
      {
        const auto &cell = cn.cells[c];
        const auto &face = cn.faces[cell.face];
        const std::size_t n = face.polygon.size();
        for (std::size_t k = 0; k < n; ++k)
          {
            const unsigned int g = face.particles[k];
            const Vector2 &q0 = face.polygon[k];
            // The face's polygon is unwrapped from q_0; its closing side ends at q_0's image.
            const Vector2 q1 = k + 1 < n ? face.polygon[k + 1] :
                                           q0 + cn.periodic.difference(face.polygon[0], q0);
            // ρ_g in the same image as this corner of the polygon.
            const Vector2 rho_g = q0 + cn.periodic.difference(cn.contact_mean[g], q0);
            Quadron q;
            q.particle    = g;
            q.cell        = c;
            q.R           = cell.centroid - rho_g;
            q.r           = q1 - q0;
            q.signed_area = 0.5 * cross(q.r, q.R);
            q.area        = std::abs(q.signed_area);
            qs.n_inverted += q.signed_area < 0;
            qs.particle_area[g] += q.area;
            qs.cell_weight[c] += q.area;
            qs.total_area += q.area;
            qs.total_signed_area += q.signed_area;
            qs.quadrons.push_back(q);
          }
      }
    return qs;
  }
} // namespace softpack
