#pragma once

#include <softpack/analysis/cell_network.h>

#include <vector>

namespace softpack
{
  /**
   * @brief The quadrons of SPEC §4: one per (particle g, cell c) corner, with diagonals
   * R^{cg} = ρ_c − ρ_g and r^{cg} (between the two contacts g and c share, anticlockwise
   * around the cell), and area A_q = |R × r| / 2. They tile the region the cells cover.
   */
  struct Quadron
  {
    unsigned int particle, cell;
    Vector2      R, r;
    double       area;        // |R × r| / 2
    double       signed_area; // (r × R) / 2: negative for an inverted (folded) quadron
  };

  struct QuadronSet
  {
    std::vector<Quadron> quadrons;
    std::vector<double>  particle_area; // A_g per body: the sum of its quadrons (0 if none)
    std::vector<double>  cell_weight;   // per cell: Σ of its quadrons' areas
    double       total_area  = 0;        // Σ A_q
    double       total_signed_area = 0; // Σ (r × R)/2: the region's area exactly, folded quadrons or not
    unsigned int n_inverted  = 0;
  };

  QuadronSet compute_quadrons(const CellNetwork &cells);
} // namespace softpack
