#include <softpack/analysis/cell_network.h>
#include <softpack/analysis/cell_stress.h>
#include <softpack/analysis/quadrons.h>
#include <softpack/app/commands.h>
#include <softpack/base/input_error.h>
#include <softpack/base/install_paths.h>
#include <softpack/base/output_directory.h>
#include <softpack/io/json_writer.h>
#include <softpack/io/network_csv_reader.h>
#include <softpack/io/snapshot.h>
#include <softpack/statistics/cell_order_distribution.h>
#include <softpack/statistics/gamma_fit.h>
#include <softpack/statistics/weibull_fit.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace softpack
{
  namespace
  {
    const char *analyse_usage =
      "usage: softpack analyse SNAPSHOT.h5 [options]\n"
      "       softpack analyse --particles P.csv --contacts C.csv [--periodic LX,LY [--origin X0,Y0] | --periodic BOX.csv]\n"
      "                        [--box XMIN,XMAX,YMIN,YMAX] [options]\n"
      "options: -o DIR (default: beside the input), --force-threshold T (× mean normal force, default 0), --no-figures";

    std::vector<double> numbers(const std::string &option, const std::string &text, const std::size_t n)
    {
      std::vector<double> v;
      std::stringstream   s(text);
      std::string         f;
      while (std::getline(s, f, ','))
        {
          char        *end = nullptr;
          const double x   = std::strtod(f.c_str(), &end);
          if (f.empty() || *end != '\0' || !std::isfinite(x))
            throw InputError(option + " expects " + std::to_string(n) + " comma-separated numbers, not '" + text + "'");
          v.push_back(x);
        }
      if (v.size() != n)
        throw InputError(option + " expects " + std::to_string(n) + " comma-separated numbers, not '" + text + "'");
      return v;
    }

    std::string json_interval(const double lo, const double hi)
    {
      auto num = [](const double x) {
        if (!std::isfinite(x))
          return std::string("null");
        char b[32];
        std::snprintf(b, sizeof b, "%.10g", x);
        return std::string(b);
      };
      return "[" + num(lo) + ", " + num(hi) + "]";
    }

    std::string json_distribution(const std::map<unsigned int, double> &p)
    {
      std::string s = "{";
      for (const auto &e : p)
        {
          char b[64];
          std::snprintf(b, sizeof b, "%s\"%u\": %.10g", s.size() > 1 ? ", " : "", e.first, e.second);
          s += b;
        }
      return s + "}";
    }

    std::string json_number(const double x)
    {
      if (!std::isfinite(x))
        return "null";
      char b[32];
      std::snprintf(b, sizeof b, "%.10g", x);
      return b;
    }

    // {"key": S, ...} and {"key": n_cells, ...} of a split of the co-axiality (SPEC §8, §9);
    // an empty group has S null and count 0.
    std::pair<std::string, std::string>
    json_coaxiality_split(const std::vector<std::pair<std::string, CoaxialityGroup>> &groups)
    {
      std::string s = "{", n = "{";
      for (const auto &[key, g] : groups)
        {
          const std::string sep = s.size() > 1 ? ", " : "";
          s += sep + "\"" + key + "\": " + json_number(g.S());
          n += sep + "\"" + key + "\": " + std::to_string(g.n_cells);
        }
      return {s + "}", n + "}"};
    }
  } // namespace

  int analyse_command(const std::vector<std::string> &args)
  {
    std::string snapshot, particles, contacts, out_dir;
    CellNetworkOptions    options;
    std::optional<Domain> box;
    bool                  origin_given = false, box_file = false;
    bool                  figures      = true;
    std::vector<double>   origin{0, 0};
    for (std::size_t a = 0; a < args.size(); ++a)
      {
        const std::string &arg = args[a];
        auto value = [&]() -> std::string {
          if (a + 1 >= args.size())
            throw InputError("option " + arg + " needs a value\n" + analyse_usage);
          return args[++a];
        };
        if (arg == "-o")
          out_dir = value();
        else if (arg == "--particles")
          particles = value();
        else if (arg == "--contacts")
          contacts = value();
        else if (arg == "--periodic")
          {
            const std::string given = value();
            if (given.find(',') == std::string::npos && given.size() > 4 &&
                given.compare(given.size() - 4, 4, ".csv") == 0)
              {
                // The box.csv of `softpack export`: LX, LY and the origin.
                options.periodic = read_periodic_box_csv(given);
                origin           = {options.periodic.x0, options.periodic.y0};
                box_file         = true;
                continue;
              }
            const auto v = numbers(arg, given, 2);
            if (!(v[0] > 0 && v[1] > 0))
              throw InputError("--periodic: LX and LY must be positive");
            options.periodic.enabled = true;
            options.periodic.lx      = v[0];
            options.periodic.ly      = v[1];
          }
        else if (arg == "--origin")
          {
            origin       = numbers(arg, value(), 2);
            origin_given = true;
          }
        else if (arg == "--box")
          {
            const auto v = numbers(arg, value(), 4);
            if (!(v[1] > v[0] && v[3] > v[2]))
              throw InputError("--box: XMIN,XMAX,YMIN,YMAX must have XMAX > XMIN and YMAX > YMIN");
            box = Domain{v[0], v[1], v[2], v[3]};
          }
        else if (arg == "--no-figures")
          figures = false;
        else if (arg == "--force-threshold")
          {
            options.relative_force_threshold = numbers(arg, value(), 1)[0];
            if (options.relative_force_threshold < 0)
              throw InputError("--force-threshold must not be negative");
          }
        else if (!arg.empty() && arg[0] == '-')
          throw InputError("unknown option '" + arg + "'\n" + analyse_usage);
        else if (snapshot.empty())
          snapshot = arg;
        else
          throw InputError("more than one snapshot given ('" + snapshot + "', '" + arg + "')\n" + analyse_usage);
      }
    if (origin_given && !options.periodic.enabled)
      throw InputError("--origin needs --periodic");
    if (origin_given && box_file)
      throw InputError("--origin with --periodic BOX.csv: the box file holds the origin");
    options.periodic.x0 = origin[0];
    options.periodic.y0 = origin[1];
    const bool csv = !particles.empty() || !contacts.empty();
    if (csv && (particles.empty() || contacts.empty()))
      throw InputError("a CSV network needs both --particles and --contacts\n" + std::string(analyse_usage));
    if (csv == !snapshot.empty())
      throw InputError("give either a snapshot or --particles and --contacts\n" + std::string(analyse_usage));
    if (!csv && (options.periodic.enabled || box))
      throw InputError("--periodic and --box are for CSV input; a snapshot has its own walls or periodic cell");

    const ContactNetwork net =
      csv ? read_network_csv(particles, contacts, options.periodic, box) : read_snapshot(snapshot).network;
    if (!csv) // a periodic snapshot carries its box
      options.periodic = net.periodic;
    if (out_dir.empty())
      {
        out_dir = std::filesystem::path(csv ? particles : snapshot).parent_path().string();
        if (out_dir.empty())
          out_dir = ".";
      }
    create_output_directory(out_dir);

    const CellNetwork  cn = build_cell_network(net, options);
    const QuadronSet   qs = compute_quadrons(cn);
    const CellStresses st = compute_cell_stresses(net, cn, qs);
    const auto        &pm = cn.metrics;

    std::vector<unsigned int> orders;
    double                    order_sum = 0, cell_area = 0;
    for (const auto &c : cn.cells)
      {
        orders.push_back(c.order);
        order_sum += c.order;
        cell_area += c.area;
      }
    const std::size_t n_cells = cn.cells.size();
    const double      n_bar   = n_cells ? order_sum / n_cells : NAN;
    double            solid   = 0;
    for (const auto &b : net.bodies)
      solid += b.area;
    const double area_ratio = n_cells ? (cell_area / n_cells) / (solid / net.bodies.size()) : NAN;
    const auto   cod        = cell_order_distribution(orders);
    MaxEntropyDistribution me;
    if (n_cells)
      me = max_entropy_distribution(n_bar, cod.rbegin()->first);

    double mean_aq = qs.quadrons.empty() ? NAN : qs.total_area / qs.quadrons.size();
    std::vector<double> u, h_hat;
    for (const auto &q : qs.quadrons)
      u.push_back(q.area / mean_aq);
    for (const auto &c : st.cells)
      h_hat.push_back(c.h_hat);
    const GammaFit   gamma   = fit_gamma_unit_mean(u);
    const WeibullFit weibull = fit_weibull(h_hat);
    const double     euler   = pm.z - 2 * n_bar / (n_bar - 2);

    JsonObject json;
    json.add("n_cells", n_cells);
    json.add("mean_cell_order", n_bar);
    json.add("z", pm.z);
    json.add("euler_residual", euler);
    json.add("eta", pm.eta);
    json.add("phi", pm.phi);
    json.add("phi_prime", pm.phi_prime);
    json.add("mean_cell_area_over_mean_particle_area", area_ratio);
    json.add("gamma_alpha", gamma.alpha);
    json.add_raw("gamma_alpha_ci", json_interval(gamma.alpha_low, gamma.alpha_high));
    json.add("weibull_m", weibull.m);
    json.add_raw("weibull_m_ci", json_interval(weibull.m_low, weibull.m_high));
    json.add("weibull_v", weibull.v);
    json.add_raw("weibull_v_ci", json_interval(weibull.v_low, weibull.v_high));
    json.add("coaxiality_S", st.coaxiality);
    {
      // By order, orders >= 6 pooled as "6+" (keys 3, 4, 5, 6+ always present), and by the
      // corner particles' kind; S of a split is the mean over its cells only (SPEC §9), so
      // Σ counts = n_cells and Σ counts·S / n_cells = coaxiality_S.
      const unsigned int tail = 6;
      std::vector<std::pair<std::string, CoaxialityGroup>> by_order, by_composition;
      for (const auto &[n, g] : pool_orders(st.coaxiality_by_order, tail))
        by_order.emplace_back(std::to_string(n) + (n == tail ? "+" : ""), g);
      for (const auto c : {CellComposition::hard, CellComposition::mixed, CellComposition::soft})
        by_composition.emplace_back(composition_name(c), st.coaxiality_by_composition[unsigned(c)]);
      const auto o = json_coaxiality_split(by_order), k = json_coaxiality_split(by_composition);
      json.add_raw("coaxiality_S_by_order", o.first);
      json.add_raw("coaxiality_S_by_order_counts", o.second);
      json.add_raw("coaxiality_S_by_composition", k.first);
      json.add_raw("coaxiality_S_by_composition_counts", k.second);
    }
    json.add_raw("cell_order_distribution", json_distribution(cod));
    json.add_raw("max_entropy_distribution", json_distribution(me.p));
    json.add("max_entropy_lambda2", me.lambda2);
    json.add("n_particles", net.bodies.size());
    json.add("n_rattlers", pm.n_rattlers);
    json.add("n_pruned", cn.n_pruned);
    json.add("n_faces", cn.faces.size());
    json.add("n_quadrons", qs.quadrons.size());
    json.add("n_inverted_quadrons", qs.n_inverted);
    json.add("euler_characteristic_defect", cn.euler_characteristic_defect());
    unsigned int n_bridges = 0; // edges with one face on both sides (not dangling: those are pruned)
    for (const auto &sides : cn.edge_faces)
      n_bridges += sides[0] == sides[1];
    json.add("n_bridges", n_bridges);
    json.add("mean_h", st.mean_h);
    json.add("relative_force_threshold", options.relative_force_threshold);
    json.add("periodic", options.periodic.enabled);
    json.write_atomically(out_dir + "/analysis.json");

    {
      std::ofstream f(out_dir + "/cells.csv");
      f << std::setprecision(10)
        << "cell,order,area,x,y,sigma_xx,sigma_yy,sigma_xy,h,h_hat,theta_c,theta_sigma,n_soft_corners\n";
      for (std::size_t c = 0; c < n_cells; ++c)
        {
          const auto &g = cn.cells[c];
          const auto &s = st.cells[c];
          f << c << ',' << g.order << ',' << g.area << ',' << g.centroid[0] << ',' << g.centroid[1] << ','
            << s.stress[0] << ',' << s.stress[1] << ',' << s.stress[2] << ',' << s.h << ',' << s.h_hat << ','
            << s.theta_c << ',' << s.theta_sigma << ',' << s.n_soft_corners << '\n';
        }
      std::ofstream q(out_dir + "/quadrons.csv");
      q << std::setprecision(10) << "particle,cell,area,u,Rx,Ry,rx,ry\n";
      for (std::size_t k = 0; k < qs.quadrons.size(); ++k)
        {
          const auto &x = qs.quadrons[k];
          q << x.particle << ',' << x.cell << ',' << x.area << ',' << u[k] << ',' << x.R[0] << ',' << x.R[1]
            << ',' << x.r[0] << ',' << x.r[1] << '\n';
        }
      const unsigned int n_bins = 12;
      const auto         joint  = orientation_joint_pdf(st, n_bins);
      std::ofstream      o(out_dir + "/orientation_joint_pdf.csv");
      o << std::setprecision(10) << "theta_c,theta_sigma,normalised_pdf\n";
      for (unsigned a = 0; a < n_bins; ++a)
        for (unsigned b = 0; b < n_bins; ++b)
          o << (a + 0.5) * M_PI / n_bins << ',' << (b + 0.5) * M_PI / n_bins << ',' << joint[a * n_bins + b] << '\n';
      if (!f || !q || !o)
        throw InputError("cannot write into '" + out_dir + "'");
    }

    std::printf("cell analysis of %s (%zu particles, %zu contacts%s)\n",
                csv ? (particles + " + " + contacts).c_str() : snapshot.c_str(), net.bodies.size(),
                net.contacts.size(), options.periodic.enabled ? ", periodic" : "");
    std::printf("  %-34s %zu (of %zu faces; %u rattlers, %u pruned)\n", "cells", n_cells, cn.faces.size(),
                pm.n_rattlers, cn.n_pruned);
    std::printf("  %-34s %.4f\n", "mean cell order n", n_bar);
    std::printf("  %-34s %.4f\n", "z (rattler-free)", pm.z);
    std::printf("  %-34s %.4f\n", "Euler residual z - 2n/(n-2)", euler);
    std::printf("  %-34s %.4f\n", "eta", pm.eta);
    std::printf("  %-34s %.4f  (phi %.4f)\n", "phi'", pm.phi_prime, pm.phi);
    std::printf("  %-34s %.4f\n", "mean cell / mean particle area", area_ratio);
    std::printf("  %-34s %.4f  [%.4f, %.4f]\n", "Gamma alpha (quadrons)", gamma.alpha, gamma.alpha_low,
                gamma.alpha_high);
    std::printf("  %-34s %.4f  [%.4f, %.4f]\n", "Weibull m (h-hat)", weibull.m, weibull.m_low, weibull.m_high);
    std::printf("  %-34s %.4f  [%.4f, %.4f]\n", "Weibull v (h-hat)", weibull.v, weibull.v_low, weibull.v_high);
    std::printf("  %-34s %.4f\n", "co-axiality S", st.coaxiality);
    std::printf("wrote %s/analysis.json, cells.csv, quadrons.csv, orientation_joint_pdf.csv\n", out_dir.c_str());
    std::fflush(stdout);
    if (figures)
      {
        // The figures come from the project's matplotlib script (Debian's python3 and matplotlib,
        // installed by scripts/setup.sh); without them the analysis stands and says so.
        const std::string script = scripts_directory() + "/plot_analysis.py";
        const std::string command = "/usr/bin/python3 '" + script + "' '" + out_dir + "' > /dev/null 2>&1";
        if (std::filesystem::exists(script) && std::system(command.c_str()) == 0)
          std::printf("figures: %s/cell_order_distribution.png, quadron_pdf.png, h_hat_pdf.png, "
                      "orientation_joint_pdf.png\n", out_dir.c_str());
        else
          std::printf("figures: not drawn (needs /usr/bin/python3 with matplotlib and %s)\n", script.c_str());
      }
    return 0;
  }
} // namespace softpack
