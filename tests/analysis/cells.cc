// Cells, quadrons, stresses and fits on networks whose answers are known exactly: the three
// regular lattices on a torus and as open patches, a small irregular network worked by hand,
// wall and dangling-chain cases, and fits to samples drawn from known laws.
#include <softpack/analysis/cell_network.h>
#include <softpack/analysis/cell_stress.h>
#include <softpack/analysis/quadrons.h>
#include <softpack/statistics/cell_order_distribution.h>
#include <softpack/statistics/gamma_fit.h>
#include <softpack/statistics/weibull_fit.h>

#include <boost/math/distributions/gamma.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <cstdio>
#include <random>
#include <string>

using namespace softpack;

namespace
{
  int n_failed = 0;

  // Exact geometry: a tolerance of 1e-9 covers round-off in sums of O(100) terms.
  void check(const std::string &what, const double value, const double expected, const double tol = 1e-9)
  {
    const bool ok = std::abs(value - expected) <= tol;
    n_failed += !ok;
    std::printf("%-48s %12.6f  %s\n", what.c_str(), value, ok ? "ok" : "FAILED");
  }

  void add_contact(ContactNetwork &net, const PeriodicBox &box, int i, int j, const Vector2 &point, double force = 1)
  {
    // A force of `force` pushing j away from i along the line of centres (compression).
    Vector2 n = j >= 0 ? box.difference({{net.bodies[j].x, net.bodies[j].y}}, {{net.bodies[i].x, net.bodies[i].y}}) :
                         box.difference(point, {{net.bodies[i].x, net.bodies[i].y}});
    const double len = std::hypot(n[0], n[1]);
    net.contacts.push_back({i, j, point[0], point[1], force * n[0] / len, force * n[1] / len, force, 0});
  }

  /** Discs of radius 1 touching at distance 2: triangular, square or honeycomb, on a torus or open. */
  ContactNetwork lattice(const std::string &kind, int nx, int ny, PeriodicBox &box, bool periodic)
  {
    ContactNetwork net;
    const double   d = 2, s3 = std::sqrt(3.0);
    double         lx = 0, ly = 0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        {
          if (kind == "triangular")
            net.bodies.push_back({d * (i + 0.5 * (j % 2)), d * s3 / 2 * j, M_PI, 1, false});
          else if (kind == "square")
            net.bodies.push_back({d * i, d * j, M_PI, 1, false});
          else // honeycomb: a two-disc basis on a triangular lattice of spacing √3 d
            for (const double b : {0.0, d})
              net.bodies.push_back({s3 * d * (i + 0.5 * (j % 2)), 1.5 * d * j + b, M_PI, 1, false});
        }
    if (kind == "triangular")
      lx = d * nx, ly = d * s3 / 2 * ny;
    else if (kind == "square")
      lx = d * nx, ly = d * ny;
    else
      lx = s3 * d * nx, ly = 1.5 * d * ny;
    box = {periodic, lx, ly, 0, 0};
    net.domain = {-1, lx + 1, -1, ly + 1};
    for (int i = 0; i < int(net.bodies.size()); ++i)
      for (int j = i + 1; j < int(net.bodies.size()); ++j)
        {
          const Vector2 xi{{net.bodies[i].x, net.bodies[i].y}};
          const Vector2 dx = box.difference({{net.bodies[j].x, net.bodies[j].y}}, xi);
          if (std::hypot(dx[0], dx[1]) < 1.01 * d)
            add_contact(net, box, i, j, xi + 0.5 * dx);
        }
    return net;
  }

  void lattice_case(const std::string &kind, int nx, int ny, unsigned order, double quadron_area,
                    double cell_area, double stress)
  {
    PeriodicBox box;
    const auto  net = lattice(kind, nx, ny, box, true);
    CellNetworkOptions options;
    options.periodic = box;
    const auto cn = build_cell_network(net, options);
    const auto qs = compute_quadrons(cn);
    const auto st = compute_cell_stresses(net, cn, qs);
    std::printf("# %s lattice on a %d x %d torus, %zu discs\n", kind.c_str(), nx, ny, net.bodies.size());
    unsigned wrong_order = 0;
    double   max_area_error = 0, max_quadron_error = 0;
    for (const auto &c : cn.cells)
      {
        wrong_order += c.order != order;
        max_area_error = std::max(max_area_error, std::abs(c.area - cell_area));
      }
    for (const auto &q : qs.quadrons)
      max_quadron_error = std::max(max_quadron_error, std::abs(q.area - quadron_area));
    // On the torus every face is a cell, E = nF/2 and V − E + F = 0, so F = 2N/(n − 2).
    check("  cells / (2 N / (n - 2))", cn.cells.size() / (2.0 * net.bodies.size() / (order - 2)), 1);
    check("  cells of another order", wrong_order, 0);
    check("  Euler characteristic V - E + F (torus: 0)", cn.euler_characteristic_defect(), 0);
    check("  max |cell area - exact|", max_area_error, 0);
    check("  max |A_q - exact|", max_quadron_error, 0);
    check("  sum A_q / box area", qs.total_area / box.area(), 1);
    check("  region area from faces / box area", cn.region_area() / box.area(), 1);
    check("  cell sigma_xx / exact", st.cells[0].stress[0] / stress, 1);
    check("  cell sigma_yy / exact", st.cells[0].stress[1] / stress, 1);
    check("  cell sigma_xy", st.cells[0].stress[2], 0);
    check("  mean h", st.mean_h, 0);
  }

  Vector2 p(double x, double y) { return {{x, y}}; }
} // namespace

int main()
{
  // Discs of radius 1, contact force F = 1 along each bond. σ_g = r F Σ n⊗n / A_g:
  // triangular Σ n⊗n = 3I, A_g = 2√3 (area per site); square 2I, A_g = 4; honeycomb (3/2)I,
  // A_g = 3√3. Cells are the polygons of bond midpoints: triangles of side 1 (√3/4), squares
  // of diagonal 2 (2), hexagons of side √3 (9√3/2). Quadrons: ½ |R||r| with R ⊥ r:
  // ½ (2/√3)(1), ½ √2 √2, ½ (2)(√3).
  const double s3 = std::sqrt(3.0);
  lattice_case("triangular", 6, 6, 3, 1 / s3, s3 / 4, 3 / (2 * s3));
  lattice_case("square", 5, 6, 4, 1, 2, 0.5);
  lattice_case("honeycomb", 4, 4, 6, s3, 4.5 * s3, 1.5 / (3 * s3));

  // Open 5 x 5 square patch: 16 cells, the outer face is none; the quadrons tile the region
  // whose boundary runs q → ρ_g → q' along the outer face.
  {
    PeriodicBox box;
    const auto  net = lattice("square", 5, 5, box, false);
    const auto  cn  = build_cell_network(net);
    const auto  qs  = compute_quadrons(cn);
    std::printf("# open square patch 5 x 5\n");
    check("  cells", cn.cells.size(), 16);
    check("  faces (cells + outer)", cn.faces.size(), 17);
    check("  Euler V - E + F - 1 - components", cn.euler_characteristic_defect(), 0);
    check("  sum A_q / region area", qs.total_area / cn.region_area(), 1);
    check("  sum signed A_q / region area", qs.total_signed_area / cn.region_area(), 1);
    check("  inverted quadrons", qs.n_inverted, 0);
  }
  // Open triangular patch 6 x 5 with the left column on a wall: 2 (nx−1)(ny−1) cells; the
  // wall faces the outer face only, so no cell is lost.
  {
    PeriodicBox box;
    auto        net = lattice("triangular", 6, 5, box, false);
    for (int j = 0; j < 5; ++j)
      add_contact(net, box, 6 * j, wall_left, p(net.bodies[6 * j].x - 1, net.bodies[6 * j].y));
    const auto cn = build_cell_network(net);
    std::printf("# open triangular patch 6 x 5, left column on a wall\n");
    check("  cells", cn.cells.size(), 40);
    check("  wall contacts", cn.n_wall_contacts, 5);
    check("  sum A_q / region area", compute_quadrons(cn).total_area / cn.region_area(), 1);
  }
  // A ring of four with a disc inside joined to A: with a second contact (to C) it splits the
  // ring into two cells; with a wall contact instead it is a dangling chain to a wall, pruned,
  // and the face it hung in touches that wall, so it is no cell.
  for (const bool wall : {false, true})
    {
      ContactNetwork net;
      PeriodicBox    box;
      for (const auto &x : {p(0, 0), p(2, 0), p(2, 2), p(0, 2), p(0.8, 0.8)})
        net.bodies.push_back({x[0], x[1], M_PI, 1, false});
      net.domain = {-5, 5, -5, 5};
      add_contact(net, box, 0, 1, p(1, 0));
      add_contact(net, box, 1, 2, p(2, 1));
      add_contact(net, box, 2, 3, p(1, 2));
      add_contact(net, box, 3, 0, p(0, 1));
      add_contact(net, box, 0, 4, p(0.4, 0.4));
      add_contact(net, box, 4, wall_right, p(1.2, 1.2));
      if (!wall) // rattler rule: the dangling disc needs a second contact to stay; give it one to a ring disc
        net.contacts.back() = {4, 2, 1.4, 1.4, 0.7, 0.7, 1, 0};
      const auto cn = build_cell_network(net);
      std::printf("# ring of four with a dangling disc%s\n", wall ? " on a wall" : "");
      check("  cells", cn.cells.size(), wall ? 0 : 2);
      check("  pruned", cn.n_pruned, wall ? 1 : 0);
    }

  // Hand-worked: a quadrilateral ring A B C D with a centre disc E joined to all four. Contact
  // points AB (1,0), BC (2.2,1.1), CD (1.1,2), DA (−0.1,0.9); EA (0.5,0.5), EB (1.5,0.5),
  // EC (1.7,1.6), ED (0.4,1.4). Four triangular cells; cell ABE has vertices (1,0), (1.5,0.5),
  // (0.5,0.5): area ½·1·0.5 = 0.25, ρ_c = (1, 1/3). ρ_A = mean of (1,0),(−0.1,0.9),(0.5,0.5)
  // = (7/15, 7/15); A's quadron in ABE: R = (8/15, −2/15), r = (1,0)−(0.5,0.5) = (0.5,−0.5):
  // |R × r|/2 = |−4/15 + 1/15|/2 = 0.1. Sums by hand: cells 0.25 + 0.325 + 0.32 + 0.25,
  // A_E = 1.526667, Σ A_q = 2.29. σ_E = (1/A_E) Σ ℓ ⊗ n with unit forces along the spokes:
  // {1.140724, 0.865655, 0.086379} (sums of four products, carried out to 6 digits).
  {
    ContactNetwork net;
    PeriodicBox    box;
    for (const auto &x : {p(0, 0), p(2, 0), p(2.4, 2.2), p(-0.2, 1.8), p(1.05, 1.0)})
      net.bodies.push_back({x[0], x[1], M_PI, 1, false});
    net.domain = {-5, 5, -5, 5};
    add_contact(net, box, 0, 1, p(1, 0));
    add_contact(net, box, 1, 2, p(2.2, 1.1));
    add_contact(net, box, 2, 3, p(1.1, 2.0));
    add_contact(net, box, 3, 0, p(-0.1, 0.9));
    add_contact(net, box, 4, 0, p(0.5, 0.5));
    add_contact(net, box, 4, 1, p(1.5, 0.5));
    add_contact(net, box, 4, 2, p(1.7, 1.6));
    add_contact(net, box, 4, 3, p(0.4, 1.4));
    const auto cn = build_cell_network(net);
    const auto qs = compute_quadrons(cn);
    const auto st = compute_cell_stresses(net, cn, qs);
    std::printf("# hand-worked irregular network\n");
    check("  cells", cn.cells.size(), 4);
    double total = 0, order = 0;
    for (const auto &c : cn.cells)
      total += c.area, order += c.order;
    check("  sum of cell areas", total, 1.145);
    check("  mean order", order / cn.cells.size(), 3);
    for (const auto &c : cn.cells)
      if (std::abs(c.centroid[0] - 1) < 1e-12)
        check("  cell ABE centroid y", c.centroid[1], 1.0 / 3);
    for (const auto &q : qs.quadrons)
      if (q.particle == 0 && std::abs(cn.cells[q.cell].centroid[1] - 1.0 / 3) < 1e-12)
        check("  quadron of A in cell ABE", q.area, 0.1);
    check("  A_E", qs.particle_area[4], 1.526667, 1e-6); // hand sums carried to 6 digits
    check("  sum A_q", qs.total_area, 2.29);
    check("  sum A_q / region area", qs.total_area / cn.region_area(), 1);
    check("  sigma_E xx", st.particle_stress[4][0], 1.140724, 1e-6);
    check("  sigma_E yy", st.particle_stress[4][1], 0.865655, 1e-6);
    check("  sigma_E xy", st.particle_stress[4][2], 0.086379, 1e-6);
  }

  // Co-axiality split by order and composition (SPEC §8, §9) on six separate rings and patches
  // whose every cell has cos 2(θ^c − θ^σ) = ±1 by construction: all bonds carry their force along
  // the line of centres, and each component is mirror-symmetric about a vertical line through its
  // middle (the rectangles about both axes), so every σ_c is diagonal (the σ_xy of mirror-image
  // particles cancel, with equal quadron weights) and so is every polygon's second moment: θ^σ and
  // θ^c are 0 or π/2, read off by comparing the diagonal entries, and every particle of a component
  // has σ_xx > σ_yy (the products ℓ_x n_x F against ℓ_y n_y F, worked below), so θ^σ = 0
  // whatever the quadron weights. θ^c = 0 where the polygon of contact points is wider than tall.
  //   T1, T2  triangles of bodies (0,0), (4,0), (2,1), unit forces: base particle xx 2 + 2/√5,
  //           yy 0.5/√5; apex xx 4/√5, yy 1/√5; polygon (2,0), (3,.5), (1,.5) flat: +1 each.
  //   R1      3 × 3 bodies at (2i, 3j), x-bonds 4, y-bonds 1: xx = 4 m_x ≥ 4 > yy = 1.5 m_y ≤ 3
  //           (m_x, m_y the bonds per direction, 1 or 2); rhombus cells 2 wide, 3 tall, so θ^c = π/2:
  //           −1 each, 4 cells.
  //   R2      2 × 2 bodies at (3i, 2j), x-bonds 4, y-bonds 1: xx 6 > yy 1; rhombus 3 wide, 2 tall: +1.
  //   P       pentagon (0,0), (4,0), (4,2), (2,3), (0,2); bond forces 3 (bottom), 0.5 (sides),
  //           1 (roof): xx/yy = 6/0.5 at the bottom, 0.894/0.724 at (0,2), 1.789/0.447 at the apex;
  //           polygon (2,0), (4,1), (3,2.5), (1,2.5), (0,1): J_xx 5.08 > J_yy 2.31: +1.
  //   H       hexagon (±3,0), (±1,±1.5), unit forces: xx/yy = 1.8/0.45 and 1.6/0.9; polygon
  //           ±2 wide, ±1.5 tall, J_xx 10 > J_yy 4.22: +1.
  // Soft bodies: all of T2 and R2, R1's centre, P's apex. So by order: n = 3: 2 cells, S = 1;
  // n = 4: 5 cells, (−4 + 1)/5 = −0.6; n = 5: 1, S = 1; n ≥ 6: 1, S = 1. By composition: hard
  // (T1, H) 2 cells, S = 1; mixed (R1's 4, P) 5 cells, (−4 + 1)/5 = −0.6; soft (T2, R2) 2 cells,
  // S = 1. In all 9 cells, S = (2 − 4 + 1 + 1 + 1)/9 = 1/9. S is a plain mean over cells, so a
  // split that partitions the cells must give S = Σ n_k S_k / Σ n_k exactly (round-off only).
  {
    ContactNetwork net;
    PeriodicBox    box;
    net.domain = {-10, 130, -10, 10};
    auto body = [&](double x, double y, bool soft) {
      net.bodies.push_back({x, y, M_PI, 1, soft});
      return int(net.bodies.size()) - 1;
    };
    auto bond = [&](int i, int j, double force) {
      const Vector2 a{{net.bodies[i].x, net.bodies[i].y}}, b{{net.bodies[j].x, net.bodies[j].y}};
      add_contact(net, box, i, j, 0.5 * (a + b), force);
    };
    auto ring = [&](const std::vector<Vector2> &x, double dx, const std::vector<bool> &soft,
                    const std::vector<double> &force) {
      std::vector<int> id;
      for (std::size_t k = 0; k < x.size(); ++k)
        id.push_back(body(x[k][0] + dx, x[k][1], soft[k]));
      for (std::size_t k = 0; k < x.size(); ++k)
        bond(id[k], id[(k + 1) % x.size()], force[k]);
    };
    auto patch = [&](int nx, int ny, double ax, double ay, double dx, const std::vector<int> &soft) {
      const int first = net.bodies.size();
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
          body(dx + ax * i, ay * j, std::find(soft.begin(), soft.end(), j * nx + i) != soft.end());
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
          {
            if (i + 1 < nx)
              bond(first + j * nx + i, first + j * nx + i + 1, 4);
            if (j + 1 < ny)
              bond(first + j * nx + i, first + (j + 1) * nx + i, 1);
          }
    };
    const std::vector<Vector2> triangle{p(0, 0), p(4, 0), p(2, 1)};
    ring(triangle, 0, {false, false, false}, {1, 1, 1});
    ring(triangle, 10, {true, true, true}, {1, 1, 1});
    patch(3, 3, 2, 3, 20, {4});
    patch(2, 2, 3, 2, 40, {0, 1, 2, 3});
    ring({p(0, 0), p(4, 0), p(4, 2), p(2, 3), p(0, 2)}, 60, {false, false, false, true, false}, {3, 0.5, 1, 1, 0.5});
    ring({p(-3, 0), p(-1, -1.5), p(1, -1.5), p(3, 0), p(1, 1.5), p(-1, 1.5)}, 80, std::vector<bool>(6, false),
         std::vector<double>(6, 1));
    const auto cn = build_cell_network(net);
    const auto qs = compute_quadrons(cn);
    const auto st = compute_cell_stresses(net, cn, qs);
    std::printf("# co-axiality by order and composition (six components, cos 2(theta_c - theta_sigma) = +-1)\n");
    check("  cells", cn.cells.size(), 9);
    double worst = 0;
    for (const auto &c : st.cells)
      worst = std::max(worst, 1 - std::abs(c.cos_2delta));
    check("  max (1 - |cos 2 delta|) over cells", worst, 0);
    check("  S", st.coaxiality, 1.0 / 9);
    const std::map<unsigned, std::pair<std::size_t, double>> by_order{{3, {2, 1}}, {4, {5, -0.6}}, {5, {1, 1}},
                                                                      {6, {1, 1}}};
    std::size_t n_sum = 0;
    double      weighted = 0;
    for (const auto &[n, g] : st.coaxiality_by_order)
      {
        const auto e = by_order.count(n) ? by_order.at(n) : std::pair<std::size_t, double>{0, NAN};
        check("  n = " + std::to_string(n) + ": cells", g.n_cells, e.first);
        check("  n = " + std::to_string(n) + ": S", g.S(), e.second);
        n_sum += g.n_cells;
        weighted += g.n_cells * g.S();
      }
    check("  orders present", st.coaxiality_by_order.size(), 4);
    check("  by order: sum of counts - cells", double(n_sum) - cn.cells.size(), 0);
    check("  by order: sum n_k S_k / sum n_k - S", weighted / n_sum - st.coaxiality, 0, 1e-12);
    const std::array<std::pair<std::size_t, double>, 3> by_comp{{{2, 1}, {5, -0.6}, {2, 1}}};
    n_sum = 0, weighted = 0;
    for (const auto c : {CellComposition::hard, CellComposition::mixed, CellComposition::soft})
      {
        const auto &g = st.coaxiality_by_composition[unsigned(c)];
        check(std::string("  ") + composition_name(c) + ": cells", g.n_cells, by_comp[unsigned(c)].first);
        check(std::string("  ") + composition_name(c) + ": S", g.S(), by_comp[unsigned(c)].second);
        n_sum += g.n_cells;
        weighted += g.n_cells * g.S();
      }
    check("  by composition: sum of counts - cells", double(n_sum) - cn.cells.size(), 0);
    check("  by composition: sum n_k S_k / sum n_k - S", weighted / n_sum - st.coaxiality, 0, 1e-12);
    unsigned soft_corners = 0;
    for (const auto &c : st.cells)
      soft_corners += c.n_soft_corners;
    check("  soft corners (T2 3, R1 4 x 1, R2 4, P 1)", soft_corners, 12);
    // The tail pooled from n = 4 (analysis.json pools from 6): n = 3 alone, n >= 4: 7 cells,
    // (−4 + 1 + 1 + 1)/7; from 8: keys 3 ... 8, the empty ones with no cell and S NaN.
    const auto tail4 = pool_orders(st.coaxiality_by_order, 4);
    check("  pooled from 4: groups", tail4.size(), 2);
    check("  pooled from 4: n >= 4 cells", tail4.at(4).n_cells, 7);
    check("  pooled from 4: n >= 4 S", tail4.at(4).S(), -1.0 / 7);
    const auto tail8 = pool_orders(st.coaxiality_by_order, 8);
    check("  pooled from 8: groups (3 ... 8)", tail8.size(), 6);
    check("  pooled from 8: n = 7 cells", tail8.at(7).n_cells, 0);
    check("  pooled from 8: n = 7 S is NaN", std::isnan(tail8.at(7).S()), 1);
  }

  // Max entropy: the solved λ₂ must reproduce n̄ and normalise; n̄ = (3 + C)/2 is uniform (λ₂ = 0).
  // The root is solved to 50 bits, so the mean is exact to round-off (1e-9 is generous).
  {
    std::printf("# max-entropy cell-order distribution\n");
    for (const double nbar : {3.6, 4.5, 5.5, 7.9})
      {
        const auto d = max_entropy_distribution(nbar, 8);
        double     sum = 0, mean = 0;
        for (const auto &e : d.p)
          sum += e.second, mean += e.first * e.second;
        check("  n = " + std::to_string(nbar).substr(0, 3) + ": sum P", sum, 1, 1e-12);
        check("  n = " + std::to_string(nbar).substr(0, 3) + ": mean", mean, nbar, 1e-9);
      }
    check("  n = 5.5, C = 8: lambda2", max_entropy_distribution(5.5, 8).lambda2, 0, 1e-9);
    check("  n = 3, C = 8: P(3)", max_entropy_distribution(3, 8).p.at(3), 1, 0);
  }

  // Fits: 200 samples of 400 from Γ(α = 2.5, mean 1) and Weibull(m = 1.8, v = 1.1), drawn by
  // inverse CDF from mt19937 (fully specified, so the same on any platform). A 95 % interval
  // covers the truth in 190 ± 3.1 (binomial s.d.) of 200 fits: 180–199 is a 3-s.d. window.
  {
    std::mt19937 rng(12345);
    auto         uniform = [&]() { return (rng() + 0.5) / 4294967296.0; };
    const boost::math::gamma_distribution<double> gamma(2.5, 1 / 2.5);
    unsigned cover_a = 0, cover_m = 0, cover_v = 0;
    double   mean_a = 0, mean_m = 0, mean_v = 0;
    for (int rep = 0; rep < 200; ++rep)
      {
        std::vector<double> g, w;
        for (int k = 0; k < 400; ++k)
          {
            g.push_back(boost::math::quantile(gamma, uniform()));
            w.push_back(1.1 * std::pow(-std::log(1 - uniform()), 1 / 1.8));
          }
        const auto fg = fit_gamma_unit_mean(g);
        const auto fw = fit_weibull(w);
        cover_a += fg.alpha_low <= 2.5 && 2.5 <= fg.alpha_high;
        cover_m += fw.m_low <= 1.8 && 1.8 <= fw.m_high;
        cover_v += fw.v_low <= 1.1 && 1.1 <= fw.v_high;
        mean_a += fg.alpha / 200, mean_m += fw.m / 200, mean_v += fw.v / 200;
      }
    std::printf("# fits to 200 samples of 400\n");
    // The mean of 200 estimates: s.e. of one α̂ ≈ 0.17, of the mean 0.012 (plus an O(1/n) bias
    // of the MLE ≈ 3α/n = 0.02): 0.06 is 3 s.e. + bias. m̂: s.e. 0.07, mean 0.005, bias ~0.006.
    check("  mean alpha (truth 2.5)", mean_a, 2.5, 0.06);
    check("  mean m (truth 1.8)", mean_m, 1.8, 0.03);
    check("  mean v (truth 1.1)", mean_v, 1.1, 0.01);
    check("  alpha intervals covering the truth / 200", cover_a, 190, 10);
    check("  m intervals covering the truth / 200", cover_m, 190, 10);
    check("  v intervals covering the truth / 200", cover_v, 190, 10);
  }

  std::printf("%s\n", n_failed ? "SOME CHECKS FAILED" : "all checks passed");
  return n_failed ? 1 : 0;
}
