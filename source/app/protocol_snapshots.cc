// What a loading protocol learns of the state at an instant of its own (app/protocol_snapshots.h):
// n̄ and S for a row of its time series, a snapshot with its cell analysis.
#include <softpack/analysis/cell_network.h>
#include <softpack/analysis/cell_stress.h>
#include <softpack/analysis/quadrons.h>
#include <softpack/app/commands.h>
#include <softpack/app/loading_protocol.h>
#include <softpack/app/protocol_snapshots.h>
#include <softpack/base/parameters.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace softpack
{
  std::pair<double, double> cell_order_and_coaxiality(const ContactNetwork &net, const double relative_threshold)
  {
    try
      {
        CellNetworkOptions options;
        options.relative_force_threshold = relative_threshold;
        options.periodic                 = net.periodic;
        const CellNetwork  cn = build_cell_network(net, options);
        const QuadronSet   qs = compute_quadrons(cn);
        const CellStresses st = compute_cell_stresses(net, cn, qs);
        double             n  = 0;
        for (const auto &c : cn.cells)
          n += c.order;
        if (cn.cells.empty())
          return {NAN, NAN};
        return {n / cn.cells.size(), st.coaxiality};
      }
    catch (const std::exception &)
      {
        return {NAN, NAN};
      }
  }

  void write_analysed_snapshot(const LoadingRun &run, const std::string &name)
  {
    const Parameters  &p    = run.parameters();
    const std::string  path = run.output_directory() + "/" + name;
    run.write_state(path + ".h5");
    if (!p.analysis.enabled)
      return;
    std::vector<std::string> args{path + ".h5", "-o", path, "--no-figures"};
    char                     threshold[32];
    std::snprintf(threshold, sizeof threshold, "%.17g", p.analysis.force_threshold);
    args.insert(args.end(), {"--force-threshold", threshold});
    if (p.output.testing) // the analysis prints through std::cout, the run through stdio
      std::fflush(stdout);
    analyse_command(args);
  }
} // namespace softpack
