#pragma once

#include <softpack/analysis/cell_network.h>
#include <softpack/analysis/quadrons.h>

#include <array>
#include <vector>

namespace softpack
{
  /**
   * @brief Particle and cell stresses, stress ratios and orientations of SPEC §4.
   *
   * Tensors are {xx, yy, xy}, compression positive. Angles are in [0, π).
   */
  struct CellStresses
  {
    struct Cell
    {
      std::array<double, 3> stress{};
      double major = 0, minor = 0; // principal values σ_c1 ≥ σ_c2
      double h = 0, h_hat = 0;     // (σ_c1 − σ_c2)/(σ_c1 + σ_c2), h / h̄
      double theta_sigma = 0;      // major principal stress direction
      double theta_c     = 0;      // major axis of the polygon's ellipse of inertia
      double shape_anisotropy = 0; // (J_1 − J_2)/(J_1 + J_2) of that ellipse: 0 for a regular polygon
    };

    std::vector<std::array<double, 3>> particle_stress; // per body; zero where A_g = 0
    std::vector<Cell>                  cells;
    double mean_h = 0;
    double coaxiality = 0;                  // S = ⟨cos 2(θ^c − θ^σ)⟩ over cells
    std::array<double, 3> region_stress{};  // Σ A_g σ_g / Σ A_g
  };

  CellStresses compute_cell_stresses(const ContactNetwork &network,
                                     const CellNetwork &   cells,
                                     const QuadronSet &    quadrons);

  /** Major direction in [0, π) of a symmetric tensor {xx, yy, xy}. */
  double major_direction(const std::array<double, 3> &t);

  /** {∫x'², ∫y'², ∫x'y'} dA of a simple polygon about its own area centroid. */
  std::array<double, 3> polygon_second_moment(const std::vector<Vector2> &polygon);

  /**
   * The normalised joint PDF P(θ^c, θ^σ) / (P(θ^c) P(θ^σ)) on n_bins × n_bins bins of [0, π)²,
   * row-major by θ^c; a bin whose marginal is empty holds 0.
   */
  std::vector<double> orientation_joint_pdf(const CellStresses &stresses, unsigned int n_bins);
} // namespace softpack
