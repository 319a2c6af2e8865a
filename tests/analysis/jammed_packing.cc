// Invariants of the cell analysis on a real jammed packing (300 hard discs, μ = 0.1, the
// default protocol), the same results from the snapshot and from its CSV export, and bad input
// handed to `softpack analyse`: a clear message and a non-zero exit.
#include <softpack/analysis/cell_network.h>
#include <softpack/analysis/cell_stress.h>
#include <softpack/analysis/quadrons.h>
#include <softpack/app/commands.h>
#include <softpack/io/network_csv.h>
#include <softpack/io/snapshot.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "../softpack_process.h"

using namespace softpack;
using softpack_tests::run_softpack;

namespace
{
  int n_failed = 0;

  void check(const std::string &what, const double value, const double lo, const double hi)
  {
    const bool ok = value >= lo && value <= hi;
    n_failed += !ok;
    std::printf("%-52s %12.6f  %s\n", what.c_str(), value, ok ? "ok" : "FAILED");
  }

  std::string contents(const std::string &file)
  {
    std::ifstream     in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  double json_value(const std::string &file, const std::string &key)
  {
    std::smatch       m;
    const std::string text = contents(file);
    if (!std::regex_search(text, m, std::regex("\"" + key + "\": ([-+0-9.eE]+|null)")))
      return -999;
    return m[1] == "null" ? NAN : std::stod(m[1]);
  }

  /** A flat JSON object of numbers inside @p file, {"key": value, ...}: key → value (NaN for null). */
  std::map<std::string, double> json_object(const std::string &file, const std::string &key)
  {
    std::map<std::string, double> out;
    std::smatch                   m;
    const std::string             text = contents(file);
    if (!std::regex_search(text, m, std::regex("\"" + key + "\": \\{([^}]*)\\}")))
      return out;
    const std::string body = m[1];
    const std::regex  item("\"([^\"]+)\": ([-+0-9.eE]+|null)");
    for (auto it = std::sregex_iterator(body.begin(), body.end(), item); it != std::sregex_iterator(); ++it)
      out[(*it)[1]] = (*it)[2] == "null" ? NAN : std::stod((*it)[2]);
    return out;
  }

  /** The co-axiality splits of an analysis.json: keys, counts adding up to n_cells, and the
   * count-weighted mean of the groups' S equal to coaxiality_S (S is a plain mean over cells;
   * the JSON's 10 digits make 1e-8 the tolerance). */
  void check_coaxiality_split(const std::string &file, const std::string &split, const std::string &keys)
  {
    const auto   s = json_object(file, "coaxiality_S_" + split), n = json_object(file, "coaxiality_S_" + split + "_counts");
    std::string  got;
    double       cells = 0, weighted = 0;
    for (const auto &[k, count] : n)
      {
        got += (got.empty() ? "" : " ") + k;
        cells += count;
        if (count > 0)
          weighted += count * s.at(k);
      }
    const bool same_keys = got == keys && s.size() == n.size();
    n_failed += !same_keys;
    std::printf("  %s: keys %s  %s\n", split.c_str(), got.c_str(), same_keys ? "ok" : ("FAILED (expected " + keys + ")").c_str());
    check("  " + split + ": sum of counts - n_cells", cells - json_value(file, "n_cells"), 0, 0);
    check("  " + split + ": |count-weighted S - coaxiality_S| < 1e-8",
          std::abs(weighted / cells - json_value(file, "coaxiality_S")) < 1e-8, 1, 1);
  }

  void bad_input(const std::string &what, const std::string &args)
  {
    std::string text;
    const int   code = run_softpack("analyse " + args + " -o bad_output", text);
    const bool  ok   = code != 0 && text.find("softpack: error:") == 0 && !std::filesystem::exists("bad_output");
    n_failed += !ok;
    std::printf("# %s\n%sexit status: %s  %s\n", what.c_str(), text.c_str(), code != 0 ? "non-zero" : "ZERO",
                ok ? "ok" : "FAILED");
  }
} // namespace

int main()
{
  std::ofstream("packing.prm") << "include " << SOURCE_DIR << "/../../prm/hard_discs.prm\n"
                               << "set Output directory = packing\n"
                               << "subsection Particles\n set Number of particles = 300\nend\n"
                               << "subsection Output\n set Testing = true\nend\n";
  std::string log;
  if (run_softpack("run packing.prm", log) != 0)
    {
      std::printf("the compression failed:\n%s", log.c_str());
      return 1;
    }

  const Snapshot s  = read_snapshot("packing/final.h5");
  const auto    &net = s.network;
  const auto     cn  = build_cell_network(net);
  const auto     qs  = compute_quadrons(cn);
  const auto     st  = compute_cell_stresses(net, cn, qs);
  std::printf("# 300 hard discs, mu = 0.1, jammed at 1 MPa\n");

  // Every edge borders two faces, or one face on both sides that is then not a cell.
  unsigned two_cells = 0, cell_and_outside = 0, outside_only = 0, bad = 0;
  for (const auto &sides : cn.edge_faces)
    {
      if (sides[0] < 0 || sides[1] < 0)
        {
          ++bad;
          continue;
        }
      const bool c0 = cn.faces[sides[0]].cell >= 0, c1 = cn.faces[sides[1]].cell >= 0;
      if (sides[0] == sides[1] && c0)
        ++bad;
      two_cells += c0 && c1;
      cell_and_outside += c0 != c1;
      outside_only += !c0 && !c1;
    }
  std::printf("edges: %u between two cells, %u between a cell and the outside, %u outside only\n", two_cells,
              cell_and_outside, outside_only);
  check("edges without two proper sides", bad, 0, 0);
  // Exact identities of a planar embedding and of the tiling (round-off: ~1e-12 on ~900 terms).
  check("V - E + F - 1 - components", cn.euler_characteristic_defect(), 0, 0);
  check("sum A_q / region area - 1 (x 1e9)", 1e9 * (qs.total_area / cn.region_area() - 1), -1, 1);
  check("inverted quadrons", qs.n_inverted, 0, 0);
  // Euler z = 2n/(n − 2) holds in the bulk; the cells lost along the walls shift it by
  // O(N^{-1/2}). Measured |residual| √N: 1.28 here, 1.24 and 0.71 at N = 5000 (μ = 0.01, 10);
  // 3 leaves room for other seeds.
  double order = 0;
  for (const auto &c : cn.cells)
    order += c.order;
  const double n_bar = order / cn.cells.size();
  check("|z - 2n/(n-2)| sqrt(N)", std::abs(cn.metrics.z - 2 * n_bar / (n_bar - 2)) * std::sqrt(300.0), 0, 3);
  // The A_g-weighted mean particle stress against the box's Love–Weber stress. Only particles
  // with every corner in a cell count: one on the boundary has all its contacts but only part
  // of its area (with them the ratio is 1.20). Measured: 1.0002; the band allows for the wall
  // layer the interior leaves out and for other seeds (a few per cent at N = 300).
  std::vector<char> boundary(net.bodies.size(), 0);
  for (const auto &f : cn.faces)
    if (f.cell < 0)
      for (const auto g : f.particles)
        boundary[g] = 1;
  double p_interior = 0, a_interior = 0;
  for (std::size_t g = 0; g < net.bodies.size(); ++g)
    if (!boundary[g] && qs.particle_area[g] > 0)
      {
        p_interior += 0.5 * qs.particle_area[g] * (st.particle_stress[g][0] + st.particle_stress[g][1]);
        a_interior += qs.particle_area[g];
      }
  const double p_box = 0.5 * (cn.metrics.stress[0] + cn.metrics.stress[1]);
  check("interior particle pressure / Love-Weber pressure", p_interior / a_interior / p_box, 0.97, 1.03);

  // A threshold of one mean force keeps the strong network only: fewer cells of higher order,
  // more rattlers, and the same exact identities, except that its large concave cells can fold
  // a quadron (ρ_c not seeing a side): then the signed areas still tile the region exactly,
  // and the |R × r|/2 of SPEC exceed it by twice the folded area.
  {
    CellNetworkOptions strong;
    strong.relative_force_threshold = 1;
    const auto cs = build_cell_network(net, strong);
    const auto qq = compute_quadrons(cs);
    std::printf("# strong network (f_n > mean f_n): %zu cells, %u rattlers\n", cs.cells.size(), cs.metrics.n_rattlers);
    check("  fewer cells than the full network", cs.cells.size() < cn.cells.size(), 1, 1);
    check("  V - E + F - 1 - components", cs.euler_characteristic_defect(), 0, 0);
    unsigned bad_sides = 0;
    for (const auto &sides : cs.edge_faces)
      bad_sides += sides[0] < 0 || sides[1] < 0 || (sides[0] == sides[1] && cs.faces[sides[0]].cell >= 0);
    check("  edges without two proper sides", bad_sides, 0, 0);
    check("  sum signed A_q / region area - 1 (x 1e9)", 1e9 * (qq.total_signed_area / cs.region_area() - 1), -1, 1);
    std::printf("  folded quadrons: %u of %zu\n", qq.n_inverted, qq.quadrons.size());
  }

  // The same analysis from the snapshot and from its CSV export (with the snapshot's box: the
  // CSV alone would take the box from the wall contact points, δ/2 inside the walls).
  write_network_csv(net, "csv");
  char box[200];
  std::snprintf(box, sizeof box, "%.17g,%.17g,%.17g,%.17g", s.domain.x_min, s.domain.x_max, s.domain.y_min,
                s.domain.y_max);
  std::string t1, t2;
  const int   r1 = run_softpack("analyse packing/final.h5 -o from_snapshot", t1);
  const int   r2 = run_softpack(std::string("analyse --particles csv/particles.csv --contacts csv/contacts.csv --box ") + box +
                              " -o from_csv",
                            t2);
  check("exit status of both analyses", r1 + r2, 0, 0);
  for (const char *f : {"analysis.json", "cells.csv", "quadrons.csv"})
    check(std::string("identical ") + f + " from snapshot and CSV",
          contents(std::string("from_snapshot/") + f) == contents(std::string("from_csv/") + f), 1, 1);

  // The co-axiality split in analysis.json (SPEC §8): by order (3, 4, 5, 6+) and composition.
  // Hard discs only: every cell is "hard", S_hard = S. The same network with every third
  // particle marked soft (only the flag: the analysis uses nothing else of it) gives the same
  // cells and S, now split over hard, mixed and soft.
  std::printf("# co-axiality split in analysis.json\n");
  check_coaxiality_split("from_snapshot/analysis.json", "by_order", "3 4 5 6+");
  check_coaxiality_split("from_snapshot/analysis.json", "by_composition", "hard mixed soft");
  {
    const auto n = json_object("from_snapshot/analysis.json", "coaxiality_S_by_composition_counts");
    const auto s = json_object("from_snapshot/analysis.json", "coaxiality_S_by_composition");
    check("  hard discs: hard cells - n_cells", n.at("hard") - json_value("from_snapshot/analysis.json", "n_cells"), 0, 0);
    check("  hard discs: S_hard - S", s.at("hard") - json_value("from_snapshot/analysis.json", "coaxiality_S"), 0, 0);
    check("  hard discs: mixed and soft S are null", std::isnan(s.at("mixed")) && std::isnan(s.at("soft")), 1, 1);
  }
  {
    std::ifstream in("csv/particles.csv");
    std::ofstream out("soft_particles.csv");
    std::string   line;
    std::getline(in, line);
    out << line << '\n';
    const auto soft_column = std::count(line.begin(), line.begin() + line.find("soft"), ',');
    for (int k = 0; std::getline(in, line); ++k)
      {
        std::vector<std::string> cells;
        std::stringstream        ls(line);
        for (std::string c; std::getline(ls, c, ',');)
          cells.push_back(c);
        if (k % 3 == 0)
          cells[soft_column] = "1";
        for (std::size_t c = 0; c < cells.size(); ++c)
          out << (c ? "," : "") << cells[c];
        out << '\n';
      }
  }
  std::string t3;
  check("exit status with every third particle soft",
        run_softpack(std::string("analyse --particles soft_particles.csv --contacts csv/contacts.csv --box ") + box +
                       " --no-figures -o soft_flags",
                     t3),
        0, 0);
  check("  same n_cells", json_value("soft_flags/analysis.json", "n_cells") - json_value("from_csv/analysis.json", "n_cells"), 0, 0);
  check("  same coaxiality_S",
        json_value("soft_flags/analysis.json", "coaxiality_S") - json_value("from_csv/analysis.json", "coaxiality_S"), 0, 0);
  check_coaxiality_split("soft_flags/analysis.json", "by_composition", "hard mixed soft");
  {
    const auto n = json_object("soft_flags/analysis.json", "coaxiality_S_by_composition_counts");
    check("  hard, mixed and soft cells all present", n.at("hard") > 0 && n.at("mixed") > 0 && n.at("soft") > 0, 1, 1);
  }

  // A triangular lattice on a torus, as another code would write it: positions and contact
  // points wrapped into a box with origin (−3, 5). Every face is a cell (2N), z = 6, n = 3,
  // Euler's relation holds exactly and φ = π/(2√3).
  {
    const int    nx = 8, ny = 8;
    const double d = 2, s3 = std::sqrt(3.0), lx = nx * d, ly = ny * d * s3 / 2, x0 = -3, y0 = 5;
    auto wrap = [](const double v, const double l) { return v - l * std::floor(v / l); };
    std::vector<std::array<double, 2>> x;
    std::ofstream p("lattice_particles.csv"), c("lattice_contacts.csv");
    p.precision(17);
    c.precision(17);
    p << "id,x,y,area,soft\n";
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        {
          x.push_back({{wrap(d * (i + 0.5 * (j % 2)), lx) + x0, wrap(d * s3 / 2 * j, ly) + y0}});
          p << 10 + x.size() << ',' << x.back()[0] << ',' << x.back()[1] << ',' << M_PI << ",0\n";
        }
    c << "i,j,x,y,fx,fy\n";
    for (std::size_t a = 0; a < x.size(); ++a)
      for (std::size_t b = a + 1; b < x.size(); ++b)
        {
          double dx = x[b][0] - x[a][0], dy = x[b][1] - x[a][1];
          dx -= lx * std::round(dx / lx);
          dy -= ly * std::round(dy / ly);
          const double r = std::hypot(dx, dy);
          if (r < 1.01 * d)
            c << 11 + a << ',' << 11 + b << ',' << wrap(x[a][0] + dx / 2 - x0, lx) + x0 << ','
              << wrap(x[a][1] + dy / 2 - y0, ly) + y0 << ',' << dx / r << ',' << dy / r << '\n';
        }
  }
  {
    std::string text;
    char        args[300];
    std::snprintf(args, sizeof args,
                  "analyse --particles lattice_particles.csv --contacts lattice_contacts.csv --periodic %.17g,%.17g "
                  "--origin -3,5 -o torus",
                  16.0, 8 * std::sqrt(3.0));
    check("exit status on the torus", run_softpack(args, text), 0, 0);
    std::printf("# triangular lattice, 64 discs on a torus, from CSV\n");
    check("  n_cells / 2N", json_value("torus/analysis.json", "n_cells") / 128, 1, 1);
    check("  mean_cell_order", json_value("torus/analysis.json", "mean_cell_order"), 3, 3);
    check("  z", json_value("torus/analysis.json", "z"), 6, 6);
    check("  euler_residual", json_value("torus/analysis.json", "euler_residual"), 0, 0);
    check("  euler_characteristic_defect", json_value("torus/analysis.json", "euler_characteristic_defect"), 0, 0);
    // JSON holds 10 digits: 1e-9 is its rounding.
    check("  phi - pi/(2 sqrt 3) (x 1e6)",
          1e6 * (json_value("torus/analysis.json", "phi") - M_PI / (2 * std::sqrt(3.0))), -1e-3, 1e-3);
  }

  // Bad input.
  std::ofstream("particles.csv") << "id,x,y,area,soft\n0,0,0,3.14,0\n1,2,0,3.14,0\n2,1,1.7,3.14,0\n";
  std::ofstream("contacts_no_fy.csv") << "i,j,x,y,fx\n0,1,1,0,1\n";
  std::ofstream("contacts_unknown.csv") << "i,j,x,y,fx,fy\n0,1,1,0,1,0\n1,7,1.5,0.8,-1,1\n";
  std::ofstream("contacts.csv") << "i,j,x,y,fx,fy\n0,1,1,0,1,0\n";
  std::ofstream("particles_nan.csv") << "id,x,y,area,soft\n0,0,0,3.14,0\n1,nan,0,3.14,0\n";
  std::ofstream("text.h5") << "not HDF5\n";
  std::filesystem::copy_file(std::string(SOURCE_DIR) + "/data/not_a_snapshot.h5", "not_a_snapshot.h5",
                             std::filesystem::copy_options::overwrite_existing);
  bad_input("contacts.csv without the column fy", "--particles particles.csv --contacts contacts_no_fy.csv");
  bad_input("a NaN coordinate", "--particles particles_nan.csv --contacts contacts.csv");
  bad_input("a contact naming particle 7 of 3", "--particles particles.csv --contacts contacts_unknown.csv");
  bad_input("an HDF5 file that is not a snapshot", "not_a_snapshot.h5");
  bad_input("a text file named .h5", "text.h5");
  bad_input("--origin without --periodic", "--particles particles.csv --contacts contacts.csv --origin 0,0");

  std::printf("%s\n", n_failed ? "SOME CHECKS FAILED" : "all checks passed");
  return n_failed ? 1 : 0;
}
