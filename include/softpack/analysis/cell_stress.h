#pragma once

#include <softpack/analysis/cell_network.h>
#include <softpack/analysis/quadrons.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <vector>

namespace softpack
{
  /** Which corner particles a cell has (SPEC §8): all hard, both kinds, all soft. */
  enum class CellComposition : unsigned int
  {
    hard  = 0,
    mixed = 1,
    soft  = 2
  };

  /** "hard", "mixed" or "soft": the keys of `coaxiality_S_by_composition` in analysis.json. */
  const char *composition_name(CellComposition c);

  /**
   * @brief The co-axiality of a set of cells (SPEC §9, "co-axiality split"): S restricted to
   * them is ⟨cos 2(θ^c − θ^σ)⟩ over those cells only. S is a plain mean over cells, so groups
   * that partition the cells combine exactly: S = Σ_k n_k S_k / Σ_k n_k.
   */
  struct CoaxialityGroup
  {
    std::size_t n_cells = 0;
    double      sum_cos = 0; // Σ cos 2(θ^c − θ^σ) over the group's cells

    /** ⟨cos 2(θ^c − θ^σ)⟩ over the group; NaN for an empty group. */
    double S() const { return n_cells ? sum_cos / n_cells : NAN; }
    void   add(const double cos_2delta) { ++n_cells, sum_cos += cos_2delta; }
    void   add(const CoaxialityGroup &g) { n_cells += g.n_cells, sum_cos += g.sum_cos; }
  };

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
      double cos_2delta = 0;       // cos 2(θ^c − θ^σ): this cell's term of S
      unsigned int    n_soft_corners = 0; // corners (of `order`, a particle met twice counts twice) on soft bodies
      CellComposition composition    = CellComposition::hard;
    };

    std::vector<std::array<double, 3>> particle_stress; // per body; zero where A_g = 0
    std::vector<Cell>                  cells;
    double mean_h = 0;
    double coaxiality = 0;                  // S = ⟨cos 2(θ^c − θ^σ)⟩ over cells
    /** S split by exact cell order n (no pooling: see pool_orders) and by composition (indexed by
     * CellComposition); each split partitions the cells, so its counts add up to cells.size(). */
    std::map<unsigned int, CoaxialityGroup> coaxiality_by_order;
    std::array<CoaxialityGroup, 3>          coaxiality_by_composition{};
    std::array<double, 3> region_stress{};  // Σ A_g σ_g / Σ A_g
  };

  CellStresses compute_cell_stresses(const ContactNetwork &network,
                                     const CellNetwork &   cells,
                                     const QuadronSet &    quadrons);

  /**
   * The split by order with the tail pooled: orders 3 … tail − 1 each on their own (present or
   * not, so the keys do not depend on the packing), and every order ≥ tail in the group keyed
   * `tail` (analysis.json writes it "6+" for tail = 6).
   */
  std::map<unsigned int, CoaxialityGroup>
  pool_orders(const std::map<unsigned int, CoaxialityGroup> &by_order, unsigned int tail);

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
