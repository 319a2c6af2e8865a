// The pieces of a packing run that every loading protocol shares (app/loading_protocol.h): the
// scene and its solver, stepping, servo and jamming criterion from the Compression entries, the
// measurements and the stability check, the time series, ParaView frames, progress, checkpoints
// and the final outputs (SPEC §8). The protocols (the built-in isotropic compression of
// app/compression_run.cc, a user's) only decide what the walls do.
#include <softpack/analysis/packing_metrics.h>
#include <softpack/app/biaxial_compression.h>
#include <softpack/app/compression_run.h>
#include <softpack/app/loading_protocol.h>
#include <softpack/app/run_checkpoints.h>
#include <softpack/app/scenes.h>
#include <softpack/app/simple_shear.h>
#include <softpack/base/input_error.h>
#include <softpack/base/mpi.h>
#include <softpack/base/parallel.h>
#include <softpack/base/parameters.h>
#include <softpack/base/progress.h>
#include <softpack/base/state_archive.h>
#include <softpack/contact/contact_law.h>
#include <softpack/dynamics/gas_compression.h>
#include <softpack/dynamics/packing_solver.h>
#include <softpack/io/csv_writer.h>
#include <softpack/io/json_writer.h>
#include <softpack/io/paraview_writer.h>
#include <softpack/io/snapshot.h>
#include <softpack/parallel/distributed_run.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

namespace softpack
{
  NamedRegistry<LoadingProtocol, Parameters> &loading_protocols()
  {
    static NamedRegistry<LoadingProtocol, Parameters> registry = [] {
      NamedRegistry<LoadingProtocol, Parameters> r("loading protocol");
      r.add("isotropic compression", [](const Parameters &p) { return make_isotropic_compression(p); });
      r.add("simple shear", [](const Parameters &p) { return make_simple_shear(p); });
      r.add("biaxial compression", [](const Parameters &p) { return make_biaxial_compression(p); });
      return r;
    }();
    return registry;
  }

  namespace
  {
    std::string domain_json(const Domain &d)
    {
      char b[200];
      std::snprintf(b, sizeof b, "{\"xmin\": %.12g, \"xmax\": %.12g, \"ymin\": %.12g, \"ymax\": %.12g}",
                    d.x_min, d.x_max, d.y_min, d.y_max);
      return b;
    }

    // The cell's edge vectors and origin (summary.json of a periodic run).
    std::string cell_json(const PeriodicCell &c)
    {
      char b[256];
      std::snprintf(b, sizeof b, "{\"a\": [%.12g, %.12g], \"b\": [%.12g, %.12g], \"origin\": [%.12g, %.12g]}",
                    c.a_x(), c.a_y(), c.b_x(), c.b_y(), c.origin_x(), c.origin_y());
      return b;
    }

    // Nothing non-finite, no overlap beyond a tenth of the smallest diameter, and what the
    // solver itself checks (inverted elements).
    std::string instability(const PackingSolver &solver, const ContactNetwork &net, const double d_min)
    {
      if (auto reason = solver.instability(); !reason.empty())
        return reason;
      const DiscSystem &d = solver.bodies();
      for (std::size_t i = 0; i < d.size(); ++i)
        if (!std::isfinite(d.x[i] + d.y[i] + d.vx[i] + d.vy[i] + d.omega[i]))
          return "body " + std::to_string(i) + " has a non-finite position or velocity";
      for (const auto &c : net.contacts)
        if (c.overlap > 0.1 * d_min)
          {
            std::ostringstream s;
            s << "the overlap of body " << c.i << " with " << (c.j >= 0 ? "body " : "wall ") << c.j << " is "
              << c.overlap / d_min
              << " of the smallest diameter (> 0.1): the time step is too large for the contact "
                 "stiffness, or Normal contact modulus too small for the Confining pressure";
            return s.str();
          }
      return "";
    }

    // Steps before the first contact at which a skipped contact-free stage lands: a margin for
    // the round-off between sⁿ and n products, far below the neighbour skin.
    constexpr unsigned long gas_margin = 10;

    double mean(const std::vector<double> &v)
    {
      double m = 0;
      for (const double x : v)
        m += x;
      return v.empty() ? 0.0 : m / v.size();
    }

    std::vector<std::string> series_columns(const bool soft)
    {
      std::vector<std::string> columns{
        "step", "time", "phi", "wall_stress_xx_over_sigma0", "wall_stress_yy_over_sigma0",
        "stress_xx_over_sigma0", "stress_yy_over_sigma0", "stress_xy_over_sigma0",
        "kinetic_energy_per_particle", "kinetic_energy_threshold", "z", "eta",
        "mean_overlap_over_diameter", "strain_rate_x", "strain_rate_y"};
      if (soft)
        columns.push_back("mean_sphericity");
      return columns;
    }
  } // namespace

  struct LoadingRun::Impl
  {
    Impl(const Parameters &p, const std::string &prm_text, const std::string &prm_file)
      : p(p)
      , prm_text(prm_text)
      , prm_file(prm_file)
      , checkpoints(p, prm_text)
      , resumed(checkpoints.find())
      , scene(p.particles.soft_fraction > 0 && std::lround(p.particles.soft_fraction * p.particles.n_particles) > 0 ?
                make_mixture_scene(p) :
              mpi::n_ranks() > 1 ? make_distributed_hard_disc_scene(p) : // run_command refused the rest
                                   make_hard_disc_scene(p))
      , dir(p.output_directory)
      , paraview(dir)
    {}

    const Parameters                   p;
    const std::string                  prm_text, prm_file;
    RunCheckpoints                     checkpoints;
    const std::optional<StateArchive>  resumed;
    std::unique_ptr<CompressionScene>  scene;
    const std::string                  dir;
    RunState                           run;
    double                             dt = 0, d_min = 0;
    bool                               soft = false;
    double                             step_check_seconds = 0; // in check_soft_step(), by this process
    std::optional<CsvWriter>           series;
    ParaViewWriter                     paraview;
    std::optional<Progress>            progress; // from start() on
    ContactNetwork                     network;
    PackingMetrics                     metrics;
    JammingCriterion::State            jam{false, 0, 0, false};
    // The state of the last check that passed, to fall back on if the run goes unstable.
    StateArchive  good;
    unsigned long good_step = 0;
    double        good_time = 0;
    // Where the stepping starts, for the rate of steps of the ETA.
    unsigned long stepping_from = 0;
    double        stepping_wall = 0;

    void keep_good_state()
    {
      good = StateArchive();
      scene->solver().save(good);
      good_step = run.step, good_time = run.time;
    }
  };

  LoadingRun::LoadingRun(const Parameters &p, const std::string &prm_text, const std::string &prm_file)
  {
    // A checkpoint to resume from, and the scene: both checked before anything is written
    // (the order of Impl's members). Only then, with the input known good, the output directory.
    auto i = std::make_unique<Impl>(p, prm_text, prm_file);
    std::filesystem::create_directories(i->dir);
    impl = std::move(i);
  }

  LoadingRun::~LoadingRun() = default;

  void LoadingRun::start(LoadingProtocol &protocol)
  {
    Impl          &m      = *impl;
    PackingSolver &solver = m.scene->solver();
    m.run.step = m.scene->first_step, m.run.time = m.scene->first_time;
    if (m.resumed)
      {
        solver.load(*m.resumed);
        m.run = RunCheckpoints::run_state(*m.resumed);
        protocol.load(*m.resumed);
      }
    else
      m.scene->start();

    m.dt    = solver.time_step();
    m.d_min = m.p.particles.mean_diameter * (1 - m.p.particles.diameter_spread);
    m.soft  = solver.soft_measures().has_value();
    const auto columns = series_columns(m.soft);
    m.series.emplace(m.resumed ? CsvWriter(m.dir + "/time_series.csv", columns, double(m.run.step)) :
                                 CsvWriter(m.dir + "/time_series.csv", columns));
    m.progress.emplace(std::cout, m.p.output.progress_interval, !m.p.output.testing);
    m.progress->add_elapsed(m.run.wall_seconds);
    if (!m.p.output.testing)
      std::cout << m.scene->banner(m.prm_file) << ", " << parallel::n_threads() << " thread(s)\n";

    m.network = solver.network();
    m.metrics = compute_packing_metrics(m.network);
    if (m.resumed)
      {
        m.paraview.resume(m.run.paraview_frames);
        const std::string where = protocol.describe(*this);
        std::printf("resuming from %s at step %lu%s\n", m.checkpoints.path().c_str(), m.run.step,
                    where.empty() ? "" : (" (" + where + ")").c_str());
      }
    else
      m.paraview.write(solver.bodies(), m.network, m.run.time);
    m.keep_good_state();
    m.stepping_from = m.run.step;
    m.stepping_wall = m.progress->elapsed();
  }

  const Parameters &LoadingRun::parameters() const { return impl->p; }
  PackingSolver &LoadingRun::solver() { return impl->scene->solver(); }
  const PackingSolver &LoadingRun::solver() const { return impl->scene->solver(); }
  const std::string &LoadingRun::output_directory() const { return impl->dir; }
  const StateArchive *LoadingRun::resumed_from() const { return impl->resumed ? &*impl->resumed : nullptr; }
  RunState &LoadingRun::state() { return impl->run; }
  const RunState &LoadingRun::state() const { return impl->run; }
  double LoadingRun::time_step() const { return impl->dt; }
  unsigned long LoadingRun::first_step() const { return impl->scene->first_step; }
  unsigned long LoadingRun::last_step() const { return impl->scene->first_step + impl->p.time_integration.max_steps; }
  double LoadingRun::confining_pressure() const { return impl->p.compression.confining_pressure; }
  double LoadingRun::wall_pressure() const { return 0.5 * (solver().wall_stress_xx() + solver().wall_stress_yy()); }
  bool LoadingRun::stress_control() const
  {
    return impl->p.compression.wall_control == CompressionParameters::WallControl::stress;
  }

  StressServo LoadingRun::servo(const double target_stress, const double max_strain_rate) const
  {
    const auto &c = impl->p.compression;
    return StressServo{target_stress, max_strain_rate, c.servo_gain, 0.5 * c.stress_tolerance};
  }

  std::pair<double, double> LoadingRun::servo_rates(const StressServo &servo) const
  {
    const PackingSolver &s = solver();
    return {servo.strain_rate(s.wall_stress_xx(), s.affine_stiffness_xx(), impl->dt),
            servo.strain_rate(s.wall_stress_yy(), s.affine_stiffness_yy(), impl->dt)};
  }

  void LoadingRun::step(const double strain_rate_x, const double strain_rate_y)
  {
    RunState &r = impl->run;
    r.rate_x = strain_rate_x, r.rate_y = strain_rate_y;
    solver().step(strain_rate_x, strain_rate_y);
    r.time += impl->dt;
    ++r.step;
  }

  void LoadingRun::check_soft_step()
  {
    const unsigned long every = impl->p.soft_bodies.step_check_interval;
    if (every == 0 || !impl->soft || impl->run.step % every != 0)
      return;
    const auto t0 = std::chrono::steady_clock::now();
    // The start's step bounds the undeformed bodies; a body squeezed at its contacts stiffens
    // (doc/theory.md, "The soft step in the deformed state"). Lowered, never raised: the
    // run's steps stay a function of its state alone, so a resumed run takes the same ones.
    const SoftStepLimit limit = solver().soft_step_limit();
    impl->step_check_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!(limit.step < impl->dt))
      return;
    if (!impl->p.output.testing)
      std::cout << "step " << impl->run.step << ": soft step lowered from " << impl->dt << " s to " << limit.step
                << " s (body " << limit.body << " deformed: omega_max " << limit.omega << " 1/s)\n";
    solver().lower_time_step(limit.step);
    impl->dt = limit.step;
    ++impl->run.step_lowerings;
  }

  unsigned long LoadingRun::skip_contact_free_stage(const StressServo &servo, const bool loaded)
  {
    // Not on a resume: the uninterrupted run skipped at its start only, and a resumed run must
    // take the same steps.
    Impl          &m      = *impl;
    PackingSolver &solver = m.scene->solver();
    if (!m.p.compression.skip_contact_free_stage || m.resumed || !gas_compression::at_rest_without_contact(solver))
      return 0;
    const auto [rx, ry] = servo_rates(servo);
    if (!(rx == ry && rx > 0 && rx * m.dt < 1))
      return 0;
    const double        s         = 1 - rx * m.dt;
    const unsigned long n_contact =
      solver.periodic_cell() ? gas_compression::steps_to_first_contact(solver.bodies(), *solver.periodic_cell(), s) :
                               gas_compression::steps_to_first_contact(solver.bodies(), solver.walls(), s);
    const unsigned long skipped   = std::min(n_contact > gas_margin ? n_contact - gas_margin : 0, last_step() - m.run.step);
    if (skipped == 0)
      return 0;
    const double phi0 = m.metrics.phi;
    solver.scale_gas(std::pow(s, double(skipped)));
    m.run.step += skipped;
    m.run.time += skipped * m.dt;
    m.run.rate_x = rx, m.run.rate_y = ry;
    if (loaded)
      m.run.max_rate = std::max(m.run.max_rate, rx);
    m.run.skipped_steps = skipped;
    m.network           = solver.network();
    m.metrics           = compute_packing_metrics(m.network);
    if (!m.p.output.testing)
      std::printf("contact-free stage: %lu steps in one go (phi %.4f -> %.4f), first contact in %lu steps\n", skipped,
                  phi0, m.metrics.phi, n_contact - skipped);
    m.keep_good_state();
    m.stepping_from = m.run.step;
    m.stepping_wall = m.progress->elapsed();
    return skipped;
  }

  JammingCriterion LoadingRun::criterion(const double target_stress) const
  {
    const auto &c = impl->p.compression;
    return JammingCriterion{target_stress, c.stress_tolerance, c.kinetic_energy_factor, impl->p.contact.normal_modulus,
                            c.exclude_rattlers_from_kinetic_energy};
  }

  bool LoadingRun::at_check() const
  {
    const unsigned long step = impl->run.step;
    return step % impl->p.compression.check_interval == 0 || step % impl->p.output.time_series_interval == 0 ||
           step == last_step();
  }

  const JammingCriterion::State &LoadingRun::measure(const JammingCriterion &criterion)
  {
    Impl          &m      = *impl;
    PackingSolver &solver = m.scene->solver();
    m.network = solver.network();
    m.metrics = compute_packing_metrics(m.network);
    m.jam     = criterion.evaluate(m.metrics, solver.kinetic_energies(), solver.wall_stress_xx(), solver.wall_stress_yy());
    if (const std::string reason = instability(solver, m.network, m.d_min); !reason.empty())
      {
        // Keep the last good state, then stop with the reason.
        solver.load(m.good);
        write_snapshot(m.dir + "/last_good.h5", solver.state(), solver.network(), m.good_time, m.good_step,
                       m.p.particles.density, m.prm_text);
        throw RunAborted("step " + std::to_string(m.run.step) + ": " + reason + "; the last good state (step " +
                         std::to_string(m.good_step) + ") is in " + m.dir + "/last_good.h5");
      }
    m.keep_good_state();
    return m.jam;
  }

  const ContactNetwork &LoadingRun::network() const { return impl->network; }
  const PackingMetrics &LoadingRun::metrics() const { return impl->metrics; }
  const JammingCriterion::State &LoadingRun::jamming() const { return impl->jam; }

  void LoadingRun::record()
  {
    Impl                &m      = *impl;
    const PackingSolver &solver = m.scene->solver();
    const unsigned long  step   = m.run.step;
    const double         sigma0 = m.p.compression.confining_pressure;
    if (step % m.p.output.time_series_interval == 0)
      {
        std::vector<double> row{double(step), m.run.time, m.metrics.phi, solver.wall_stress_xx() / sigma0,
                                solver.wall_stress_yy() / sigma0, m.metrics.stress[0] / sigma0,
                                m.metrics.stress[1] / sigma0, m.metrics.stress[2] / sigma0,
                                m.jam.kinetic_energy_per_particle, m.jam.kinetic_energy_threshold, m.metrics.z,
                                m.metrics.eta, m.metrics.mean_overlap / m.p.particles.mean_diameter, m.run.rate_x,
                                m.run.rate_y};
        if (m.soft)
          row.push_back(mean(solver.soft_measures()->sphericities));
        m.series->row(row);
      }
    if (m.p.output.vtu_interval > 0 && step % m.p.output.vtu_interval == 0)
      m.paraview.write(solver.bodies(), m.network, m.run.time);
  }

  bool LoadingRun::progress_due() const { return impl->progress->due(); }

  void LoadingRun::print_progress(const std::string &stage, const double eta_seconds)
  {
    const Impl          &m      = *impl;
    const PackingSolver &solver = m.scene->solver();
    const double         sigma0 = m.p.compression.confining_pressure;
    char                 line[256];
    std::snprintf(line, sizeof line, "step %9lu  phi %.4f  sigma/sigma0 %.3f %.3f  KE/KE* %9.3g  z %.3f  %s", m.run.step,
                  m.metrics.phi, solver.wall_stress_xx() / sigma0, solver.wall_stress_yy() / sigma0,
                  m.jam.kinetic_energy_threshold > 0 ? m.jam.kinetic_energy_per_particle / m.jam.kinetic_energy_threshold :
                                                       INFINITY,
                  m.metrics.z, stage.c_str());
    impl->progress->print(line, eta_seconds);
  }

  double LoadingRun::steps_per_second() const
  {
    return (impl->run.step - impl->stepping_from) / std::max(1e-9, impl->progress->elapsed() - impl->stepping_wall);
  }

  double LoadingRun::elapsed_seconds() const { return impl->progress->elapsed(); }

  void LoadingRun::write_checkpoint_if_due(const LoadingProtocol &protocol)
  {
    Impl &m = *impl;
    if (!m.checkpoints.due(m.run.step, last_step()))
      return;
    StateArchive c;
    m.scene->solver().save(c);
    protocol.save(c);
    RunState s        = m.run;
    s.wall_seconds    = m.progress->elapsed();
    s.paraview_frames = m.paraview.frame_times();
    m.checkpoints.write(c, s);
  }

  void LoadingRun::write_state(const std::string &path) const
  {
    const Impl          &m      = *impl;
    const PackingSolver &solver = m.scene->solver();
    write_snapshot(path, solver.state(), solver.network(), m.run.time, m.run.step, m.p.particles.density,
                             m.prm_text);
  }

  int LoadingRun::finish(const LoadingProtocol &protocol)
  {
    Impl                &m       = *impl;
    const Parameters    &p       = m.p;
    const PackingSolver &solver  = m.scene->solver();
    const std::string   &dir     = m.dir;
    const double         sigma0  = p.compression.confining_pressure;
    const unsigned long  step    = m.run.step;
    const double         time    = m.run.time;
    const double inertial_factor = p.particles.mean_diameter * std::sqrt(p.particles.density / sigma0);

    // The final state and its measurements.
    const ContactNetwork network = solver.network();
    const PackingMetrics metrics = compute_packing_metrics(network);
    const auto jam = criterion(sigma0).evaluate(metrics, solver.kinetic_energies(), solver.wall_stress_xx(),
                                                solver.wall_stress_yy());
    const bool jammed = stress_control() && jam.jammed;
    m.paraview.write(solver.bodies(), network, time);
    write_snapshot(dir + "/final.h5", solver.state(), network, time, step, p.particles.density, m.prm_text);

    const auto measures = solver.soft_measures();
    const auto n_bodies = solver.bodies().size();
    double     o_mean = 0, o_var = 0;
    if (measures)
      {
        o_mean = mean(measures->sphericities);
        for (const double v : measures->sphericities)
          o_var += (v - o_mean) * (v - o_mean) / measures->sphericities.size();
      }
    const double penetration = measures ? solver.max_interpenetration() / p.particles.mean_diameter : 0;
    const double wall        = m.progress->elapsed();
    const double max_rate    = m.run.max_rate;

    JsonObject summary;
    summary.add("phi", metrics.phi);
    summary.add("z", metrics.z);
    summary.add("eta", metrics.eta);
    summary.add("phi_prime", metrics.phi_prime);
    summary.add("n_particles", n_bodies);
    summary.add("n_soft", measures ? measures->n_bodies : std::size_t(0));
    summary.add("n_rattlers", metrics.n_rattlers);
    summary.add("stress_xx", metrics.stress[0]);
    summary.add("stress_yy", metrics.stress[1]);
    summary.add("stress_xy", metrics.stress[2]);
    summary.add("wall_stress_xx", solver.wall_stress_xx());
    summary.add("wall_stress_yy", solver.wall_stress_yy());
    summary.add("jammed", jammed);
    summary.add("steps", step);
    summary.add("simulated_time", time);
    summary.add("wall_seconds", wall);
    summary.add("mean_overlap_over_diameter", metrics.mean_overlap / p.particles.mean_diameter);
    summary.add("inertial_number", max_rate * inertial_factor);
    summary.add("mean_sphericity", measures ? std::optional<double>(o_mean) : std::nullopt);
    summary.add("std_sphericity", measures ? std::optional<double>(std::sqrt(o_var)) : std::nullopt);
    if (measures)
      summary.add("max_interpenetration_over_diameter", penetration);
    summary.add("kinetic_energy_per_particle", jam.kinetic_energy_per_particle);
    summary.add("kinetic_energy_threshold", jam.kinetic_energy_threshold);
    summary.add("friction_coefficient", p.contact.friction_coefficient);
    summary.add("contact_damping_ratio", ContactLaw::damping_ratio_from_restitution(p.contact.restitution));
    summary.add("contact_free_steps_skipped", m.run.skipped_steps);
    protocol.add_summary(summary, *this);
    summary.add("time_step", m.dt);
    if (m.soft) // the check's wall time: by this process (a resumed run's earlier checks are not in it)
      {
        summary.add("time_step_lowerings", m.run.step_lowerings);
        summary.add("seconds_soft_step_check", m.step_check_seconds);
      }
    summary.add("critical_time_step", m.scene->critical_time_step);
    m.scene->add_details(summary);
    summary.add("n_threads", parallel::n_threads());
    summary.add("n_ranks", mpi::n_ranks());
    summary.add("neighbour_list_builds", solver.n_list_builds());
    for (const auto &[part, seconds] : solver.timings())
      {
        std::string key = "seconds_" + part;
        std::replace(key.begin(), key.end(), ' ', '_');
        summary.add(key, seconds);
      }
    summary.add_raw("domain", domain_json(solver.walls()));
    if (const PeriodicCell *cell = solver.periodic_cell()) // no walls: the stress above is the contacts'
      {
        summary.add("boundary", "periodic");
        summary.add_raw("periodic_cell", cell_json(*cell));
      }
    summary.write_atomically(dir + "/summary.json");

    // Screen: O(1) figures only, so that a reference output can be compared.
    std::printf("jammed: %s\n", jammed ? "true" : "false");
    std::printf("n_particles: %zu\n", n_bodies);
    if (measures)
      std::printf("n_soft: %zu\n", measures->n_bodies);
    std::printf("n_rattlers: %u\n", metrics.n_rattlers);
    std::printf("phi: %.6f\nz: %.6f\neta: %.6f\n", metrics.phi, metrics.z, metrics.eta);
    if (measures)
      std::printf("mean_sphericity: %.6f\nstd_sphericity*100: %.6f\n", o_mean, 100 * std::sqrt(o_var));
    std::printf("stress_xx/sigma0: %.6f\nstress_yy/sigma0: %.6f\nstress_xy/sigma0: %.6f\n", metrics.stress[0] / sigma0,
                metrics.stress[1] / sigma0, metrics.stress[2] / sigma0);
    std::printf("wall_stress_xx/sigma0: %.6f\nwall_stress_yy/sigma0: %.6f\n", solver.wall_stress_xx() / sigma0,
                solver.wall_stress_yy() / sigma0);
    std::printf("mean_overlap/diameter/1e-4: %.6f\n", 1e4 * metrics.mean_overlap / p.particles.mean_diameter);
    if (measures)
      {
        // Penalty contacts overlap by ~1e-3 D̄ (mean ~5e-4 D̄ at 1 MPa); passing through would be O(D̄).
        std::printf("no interpenetration beyond 1e-2 diameter: %s\n", penetration < 1e-2 ? "true" : "false");
        std::printf("max_interpenetration/diameter/1e-3: %.6f\n", 1e3 * penetration);
      }
    if (!p.output.testing)
      {
        std::string parts;
        for (const auto &[part, seconds] : solver.timings())
          {
            char b[64];
            std::snprintf(b, sizeof b, "%s%s %.1f", parts.empty() ? " (" : ", ", part.c_str(), seconds);
            parts += b;
          }
        if (!parts.empty())
          parts += ")";
        std::printf("inertial number: %.3g\nsteps: %lu\nsimulated time: %.6g s\nwall time: %.1f s%s\noutput: %s/\n",
                    max_rate * inertial_factor, step, time, wall, parts.c_str(), dir.c_str());
      }
    const int code = end_of_run_analysis(p, dir, jammed);
    m.checkpoints.finished();
    return code;
  }

  int run_loading(const Parameters &p, const std::string &prm_text, const std::string &prm_file)
  {
    // The protocol first (an unknown name is refused before anything is read or written), then
    // the run (a checkpoint, the scene, the output directory), its start, the protocol's
    // stepping and the end.
    const std::unique_ptr<LoadingProtocol> protocol = loading_protocols().create(p.compression.loading_protocol, p);
    LoadingRun                             run(p, prm_text, prm_file);
    run.start(*protocol);
    protocol->run(run);
    return run.finish(*protocol);
  }
} // namespace softpack
