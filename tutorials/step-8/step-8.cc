/* ---------------------------------------------------------------------
 *
 * softpack step-8: a loading protocol of one's own, cyclic isotropic
 * loading, assembled from the pieces of softpack's run loop and chosen by
 * name like the built-in isotropic compression.
 *
 * A program of its own, built against an installed softpack
 * (find_package(softpack), softpack_setup_target): see README.md beside it.
 *
 * Usage: step-8 PRM_FILE [OUTPUT.csv [CYCLES [RATE]]]
 *   PRM_FILE  a packing parameter file (Scene = isotropic compression), e.g.
 *             the installed share/softpack/prm/mixture_small.prm
 *   OUTPUT    pressure and packing fraction along the cycles (default step-8.csv)
 *   CYCLES    unloading-reloading cycles after the first compression (default 3)
 *   RATE      strain rate of the unloading and reloading [1/s] (default: a fifth
 *             of Compression/Maximum strain rate)
 *
 * --------------------------------------------------------------------- */

// @sect3{Include files}

// The extension point: app/loading_protocol.h declares the interface a protocol implements
// (LoadingProtocol), the run it drives (LoadingRun: the scene and the pieces of the run loop)
// and the registry of protocols by name. None of it needs deal.II. The prm file is read by
// softpack's parser (base/parameters.h); base/state_archive.h is what a checkpoint holds, so
// that the protocol can put its own state there; io/json_writer.h is summary.json.
#include <softpack/app/loading_protocol.h>
#include <softpack/base/input_error.h>
#include <softpack/base/parallel.h>
#include <softpack/base/parameters.h>
#include <softpack/base/state_archive.h>
#include <softpack/dynamics/packing_solver.h>
#include <softpack/io/json_writer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

namespace step8
{
  // @sect3{The cycles}
  //
  // After the first compression of the gas to a jammed state at sigma0 (the built-in protocol's
  // goal), the walls are driven back and forth: unloading at a constant strain rate until the
  // mean wall pressure has fallen to sigma_low = sigma0/4, reloading at the same rate until it is
  // back at sigma0, CYCLES times; at the end the servo holds sigma0 until the packing is jammed
  // again, so that the run ends in the state SPEC §2 defines and summary.json's `jammed` means
  // what it always means.
  //
  // The branches are strain-controlled, as in a triaxial cell: the rate is a fixed fraction of
  // Compression/Maximum strain rate by default (the command line may give another), so the
  // inertial number stays below that of the first compression.
  struct CycleSettings
  {
    unsigned int n_cycles        = 3;
    double       low_over_sigma0 = 0.25; // sigma_low / sigma0
    double       rate            = 0;    // |strain rate| of the branches [1/s]; 0: Maximum strain rate / 5
  };

  enum Branch
  {
    compression = 0, // from the gas to jammed at sigma0
    unloading   = 1,
    reloading   = 2,
    hold        = 3 // the last reloading's end: the servo at sigma0 until jammed
  };

  const char *branch_name(const int b)
  {
    static const char *names[] = {"compression", "unloading", "reloading", "hold"};
    return names[b];
  }

  // @sect3{What the protocol records}
  //
  // A row at every check of the run (Compression/Check interval) and at every turn: the cycle,
  // the branch, the mean wall pressure, the packing fraction and the domain's area. The rows are
  // kept in memory, in a record shared with main() (the registry makes and destroys the protocol
  // inside the run, so main() cannot ask the object afterwards), and are part of the protocol's
  // checkpoint state: a run killed and resumed has every row of the uninterrupted one.
  struct Curve
  {
    std::vector<double> step, cycle, branch, pressure, phi, area;

    void add(const double s, const unsigned c, const int b, const double p, const double f, const double a)
    {
      step.push_back(s), cycle.push_back(c), branch.push_back(b), pressure.push_back(p), phi.push_back(f),
        area.push_back(a);
    }
  };

  // @sect3{The protocol}
  //
  // A LoadingProtocol has one thing to do, run(), which steps the LoadingRun it is given from
  // where the run starts (step 0, or a resumed checkpoint's step) to its end. The run provides
  // the pieces: servo() and servo_rates() (the built-in stress servo, with the Compression
  // entries' gain and dead band), step(), at_check() and measure() (the network, the packing
  // metrics, the jamming criterion's verdict and the stability check that ends an unstable run
  // with its last good state saved), record() (time_series.csv and ParaView frames, as for any
  // run), progress lines and write_checkpoint_if_due(). After run() returns, the run writes
  // final.h5, summary.json and the cell analysis, as for the built-in protocol.
  //
  // save() and load() carry the protocol's own state through a checkpoint: here the branch, the
  // cycle and the rows so far. describe() says where a resumed run stands; add_summary() adds
  // the protocol's entries to summary.json.
  class CyclicIsotropicLoading : public softpack::LoadingProtocol
  {
  public:
    CyclicIsotropicLoading(const CycleSettings &settings, std::shared_ptr<Curve> curve)
      : settings(settings)
      , curve(std::move(curve))
    {}

    void run(softpack::LoadingRun &run) override;

    void save(softpack::StateArchive &c) const override
    {
      c.put_integer("step-8/branch", branch);
      c.put_integer("step-8/cycle", cycle);
      c.put("step-8/step", curve->step), c.put("step-8/cycle_of_row", curve->cycle);
      c.put("step-8/branch_of_row", curve->branch), c.put("step-8/pressure", curve->pressure);
      c.put("step-8/phi", curve->phi), c.put("step-8/area", curve->area);
    }

    void load(const softpack::StateArchive &c) override
    {
      branch = int(c.get_integer("step-8/branch")), cycle = unsigned(c.get_integer("step-8/cycle"));
      *curve = Curve{c.get_reals("step-8/step"),     c.get_reals("step-8/cycle_of_row"),
                     c.get_reals("step-8/branch_of_row"), c.get_reals("step-8/pressure"),
                     c.get_reals("step-8/phi"),      c.get_reals("step-8/area")};
    }

    std::string describe(const softpack::LoadingRun &) const override
    {
      return "cycle " + std::to_string(cycle) + ", " + branch_name(branch);
    }

    void add_summary(softpack::JsonObject &summary, const softpack::LoadingRun &r) const override
    {
      summary.add("loading_protocol", "cyclic isotropic loading");
      summary.add("n_cycles", settings.n_cycles);
      summary.add("unloading_pressure_over_sigma0", settings.low_over_sigma0);
      summary.add("cycle_strain_rate", settings.rate > 0 ? settings.rate : 0.2 * r.parameters().compression.max_strain_rate);
    }

  private:
    // One row of the curve, from the last measure().
    void add_row(softpack::LoadingRun &run) const
    {
      curve->add(run.state().step, cycle, branch, run.wall_pressure() / run.confining_pressure(), run.metrics().phi,
                 run.solver().walls().area());
    }

    const CycleSettings    settings;
    std::shared_ptr<Curve> curve;
    int                    branch = compression;
    unsigned int           cycle  = 0;
  };

  // @sect4{CyclicIsotropicLoading::run}
  //
  // The loop has the shape of the built-in one (source/app/compression_run.cc in softpack):
  // choose the strain rates, step, and at a check measure, record, decide, checkpoint.
  void CyclicIsotropicLoading::run(softpack::LoadingRun &run)
  {
    const softpack::Parameters &p      = run.parameters();
    softpack::RunState         &state  = run.state();
    const double                sigma0 = run.confining_pressure();
    const double                low    = settings.low_over_sigma0 * sigma0;
    const double                rate   = settings.rate > 0 ? settings.rate : 0.2 * p.compression.max_strain_rate;
    if (!run.stress_control())
      throw softpack::InputError("cyclic isotropic loading needs Compression/Wall control = stress");

    // The servo that compresses the gas and holds sigma0 at the end, and the criterion of a
    // jammed state at sigma0 (both from the Compression entries, as the built-in protocol's).
    const softpack::StressServo      servo     = run.servo(sigma0, p.compression.max_strain_rate);
    const softpack::JammingCriterion criterion = run.criterion(sigma0);

    // A gas at rest is compressed to its first contacts in one go, as by the built-in protocol
    // (Compression/Skip contact-free stage; never on a resume).
    if (branch == compression)
      run.skip_contact_free_stage(servo, true);

    while (state.step < run.last_step())
      {
        // The strain rates: the servo while compressing the gas and in the final hold, a fixed
        // rate on the branches (negative: the walls move out).
        double rate_x = rate, rate_y = rate;
        if (branch == compression || branch == hold)
          std::tie(rate_x, rate_y) = run.servo_rates(servo);
        else if (branch == unloading)
          rate_x = rate_y = -rate;
        // The inertial number of summary.json: the largest rate of the run.
        state.max_rate = std::max({state.max_rate, std::abs(rate_x), std::abs(rate_y)});
        run.step(rate_x, rate_y);

        // A turn: the wall pressure is known after every step, so a branch ends at the step its
        // bound is crossed, not at the next check.
        const double pressure = run.wall_pressure();
        const bool   turn     = (branch == unloading && pressure <= low) || (branch == reloading && pressure >= sigma0);
        if (!turn && !run.at_check())
          continue;

        const softpack::JammingCriterion::State jam = run.measure(criterion);
        run.record();
        add_row(run);
        if (run.progress_due())
          run.print_progress(describe(run), -1);

        if (turn && branch == unloading)
          branch = reloading;
        else if (turn && branch == reloading)
          {
            if (cycle < settings.n_cycles)
              branch = unloading, ++cycle;
            else
              branch = hold;
          }
        else if (jam.jammed && branch == compression)
          {
            if (settings.n_cycles == 0)
              break;
            branch = unloading, cycle = 1;
          }
        else if (jam.jammed && branch == hold)
          break;
        if (branch != curve->branch.back())
          add_row(run); // the new branch starts with the same state: the plot's lines join
        run.write_checkpoint_if_due(*this);
      }
  }

  // @sect3{Registering the protocol}
  //
  // The registry makes a protocol from the run's parameters. The cycle settings are not prm
  // entries (a protocol cannot declare entries of its own), so the factory keeps them, and the
  // record the rows go to. Registered before a prm file is read, the name is as good as the
  // built-in one: `set Loading protocol = cyclic isotropic loading` in a file read by this
  // program passes the check of the entry, and --print-parameters would list it.
  const std::string protocol_name = "cyclic isotropic loading";

  std::shared_ptr<Curve> register_cyclic_loading(const CycleSettings &settings)
  {
    auto curve = std::make_shared<Curve>();
    softpack::loading_protocols().add(protocol_name, [settings, curve](const softpack::Parameters &) {
      return std::make_unique<CyclicIsotropicLoading>(settings, curve);
    });
    return curve;
  }

  // @sect3{What the cycles did}
  //
  // The work done on the packing per unit area over a cycle, w = -oint P d(ln A) (A the domain's
  // area), is what one unloading-reloading loop dissipates in friction, contact damping and the
  // soft bodies' internal damping, plus the change of stored elastic energy between its two ends
  // at sigma0 (small: both ends are at the same pressure). It is the area of the loop in the
  // plane (volumetric strain, P). The integral is taken with the trapezoidal rule over the rows.
  bool on_branches(const Curve &c, const size_t k, const unsigned int cycle)
  {
    return c.cycle[k] == cycle && (c.branch[k] == unloading || c.branch[k] == reloading);
  }

  double work_over_cycle(const Curve &c, const unsigned int cycle)
  {
    double w = 0;
    for (size_t k = 1; k < c.step.size(); ++k)
      if (on_branches(c, k, cycle) && on_branches(c, k - 1, cycle))
        w -= 0.5 * (c.pressure[k] + c.pressure[k - 1]) * std::log(c.area[k] / c.area[k - 1]);
    return w; // in units of sigma0
  }

  // The packing fraction where a cycle ends at sigma0: the jammed state of the compression for
  // cycle 0, the turn at the end of the reloading for the others.
  double phi_at_end(const Curve &c, const unsigned int cycle)
  {
    double phi = 0;
    for (size_t k = 0; k < c.step.size(); ++k)
      if (c.cycle[k] == cycle && c.branch[k] == (cycle == 0 ? compression : reloading))
        phi = c.phi[k];
    return phi;
  }
} // namespace step8

// @sect3{The main function}
int main(int argc, char **argv)
{
  using namespace step8;
  if (argc < 2)
    {
      std::fprintf(stderr, "usage: step-8 PRM_FILE [OUTPUT.csv [CYCLES [RATE]]]\n");
      return 2;
    }
  const std::string prm_file = argv[1], output = argc > 2 ? argv[2] : "step-8.csv";
  CycleSettings     settings;
  if (argc > 3)
    settings.n_cycles = std::stoul(argv[3]);
  if (argc > 4)
    settings.rate = std::stod(argv[4]);

  try
    {
      // The protocol is registered first, before the prm file is read, as for any program that
      // adds to an extension point.
      const std::shared_ptr<Curve> curve = register_cyclic_loading(settings);
      std::cout << "loading protocols: " << softpack::loading_protocols().list() << "\n";

      std::string          prm_text;
      softpack::Parameters p = softpack::Parameters::read(prm_file, &prm_text);
      if (p.scene != "isotropic compression")
        throw softpack::InputError(prm_file + ": step-8 needs Scene = isotropic compression");
      // A file that names the built-in protocol (the installed prm files do, by default) is run
      // under the cyclic one: the name is all the run needs to find it.
      if (p.compression.loading_protocol != protocol_name)
        {
          std::cout << "the file's loading protocol '" << p.compression.loading_protocol << "' replaced by '"
                    << protocol_name << "'\n";
          p.compression.loading_protocol = protocol_name;
        }
      softpack::parallel::set_thread_limit(p.n_threads);
      std::printf("%u bodies, soft fraction %g, sigma0 = %g Pa, E = %g Pa: %u cycles to sigma0 x %g at %g 1/s\n",
                  p.particles.n_particles, p.particles.soft_fraction, p.compression.confining_pressure,
                  p.soft_material.youngs_modulus, settings.n_cycles, settings.low_over_sigma0,
                  settings.rate > 0 ? settings.rate : 0.2 * p.compression.max_strain_rate);

      // softpack::run_loading is what `softpack run` does for a packing: the scene, the
      // protocol made by the registry from the name in the parameters, LoadingRun::start(), the
      // protocol's run(), LoadingRun::finish() (final.h5, summary.json, the figures on screen).
      const int code = softpack::run_loading(p, prm_text, prm_file);
      if (code != 0)
        return code;

      // The branches: where each started and ended.
      const Curve &c = *curve;
      std::printf("%-6s %-12s %8s %10s %10s %10s %10s\n", "cycle", "branch", "rows", "P/sigma0", "(end)", "phi",
                  "(end)");
      for (size_t k = 0; k < c.step.size();)
        {
          size_t e = k;
          while (e + 1 < c.step.size() && c.cycle[e + 1] == c.cycle[k] && c.branch[e + 1] == c.branch[k])
            ++e;
          std::printf("%-6.0f %-12s %8zu %10.4f %10.4f %10.5f %10.5f\n", c.cycle[k], branch_name(int(c.branch[k])),
                      e - k + 1, c.pressure[k], c.pressure[e], c.phi[k], c.phi[e]);
          k = e + 1;
        }
      // Per cycle: the loop's work, and how much the packing compacted (phi at sigma0 after the
      // cycle minus before it).
      for (unsigned int cycle = 1; cycle <= settings.n_cycles; ++cycle)
        std::printf("cycle %u: work per unit area / sigma0 * 1e3 = %.6f, phi at sigma0 %+.6f\n", cycle,
                    1e3 * work_over_cycle(c, cycle), phi_at_end(c, cycle) - phi_at_end(c, cycle - 1));

      // Every row, for plot.py.
      std::ofstream csv(output);
      csv << "step,cycle,branch,pressure_over_sigma0,phi,volumetric_strain\n";
      csv.precision(10);
      for (size_t k = 0; k < c.step.size(); ++k)
        csv << std::size_t(c.step[k]) << "," << c.cycle[k] << "," << branch_name(int(c.branch[k])) << ","
            << c.pressure[k] << "," << c.phi[k] << "," << std::log(c.area[0] / c.area[k]) << "\n";
      std::printf("wrote %s\n", output.c_str());
      return 0;
    }
  catch (const std::exception &e)
    {
      // softpack::InputError (a bad prm file) and softpack::RunAborted (an unstable step, an
      // inverted element; the last good state is in last_good.h5) say what happened in one line.
      std::cout << std::flush;
      std::fprintf(stderr, "step-8: %s\n", e.what());
      return 1;
    }
}
