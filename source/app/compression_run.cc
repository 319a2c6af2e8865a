// The compression protocol of SPEC §2, written once for every scene: affine compression under
// the stress servo to a jammed state at σ₀, with its checks, records, checkpoints and outputs
// (SPEC §8). The scene (hard discs or a mixture) only hands it a PackingSolver.
#include <softpack/analysis/packing_metrics.h>
#include <softpack/app/compression_run.h>
#include <softpack/app/run_checkpoints.h>
#include <softpack/app/scenes.h>
#include <softpack/base/input_error.h>
#include <softpack/base/parallel.h>
#include <softpack/base/parameters.h>
#include <softpack/base/progress.h>
#include <softpack/base/state_archive.h>
#include <softpack/contact/contact_law.h>
#include <softpack/dynamics/fire_relaxation.h>
#include <softpack/dynamics/gas_compression.h>
#include <softpack/dynamics/jamming_criterion.h>
#include <softpack/dynamics/packing_solver.h>
#include <softpack/dynamics/stress_servo.h>
#include <softpack/io/csv_writer.h>
#include <softpack/io/json_writer.h>
#include <softpack/io/paraview_writer.h>
#include <softpack/io/snapshot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace softpack
{
  namespace
  {
    std::string domain_json(const Domain &d)
    {
      char b[200];
      std::snprintf(b, sizeof b, "{\"xmin\": %.12g, \"xmax\": %.12g, \"ymin\": %.12g, \"ymax\": %.12g}",
                    d.x_min, d.x_max, d.y_min, d.y_max);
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

    // The estimated wall seconds left. While compressing: the strain still to go, at the loose
    // rate to where the loose stage ends and at the largest rate from there to the expected
    // jamming fraction; once σ/σ₀ is near 1: the decay of the kinetic energy towards its threshold
    // at the rate seen since the last line.
    class EtaEstimate
    {
    public:
      // φ at σ₀ = 1 MPa of this repository's runs, nearly linear in κ, ±0.02 with μ (hard discs
      // 0.814 at μ = 0.1 and 0.783 at μ = 10, κ = 0.2 0.867 at μ = 0.1, κ = 0.4 0.865 at μ = 10;
      // doc/validation.md); the loose stage ends about 0.06 below it.
      explicit EtaEstimate(const double soft_fraction)
        : phi_jammed(std::min(0.95, 0.80 + 0.2 * soft_fraction))
        , phi_loose_end(phi_jammed - 0.06)
      {}

      double seconds(const bool stress_control, const bool loose, const double pressure_over_sigma0,
                     const double phi, const double loose_rate, const double max_rate, const double dt,
                     const double steps_per_second, const unsigned long steps_left, const double elapsed,
                     const JammingCriterion::State &jam)
      {
        double eta = -1;
        const auto strain = [](const double from, const double to) { return std::max(0.0, 0.5 * std::log(to / from)); };
        if (!stress_control)
          eta = steps_left / steps_per_second;
        else if (loose)
          eta = (strain(phi, phi_loose_end) / loose_rate + strain(std::max(phi, phi_loose_end), phi_jammed) / max_rate) /
                dt / steps_per_second;
        else if (pressure_over_sigma0 < 0.5 && phi < phi_jammed)
          {
            // The servo runs below ε̇₀ once contacts carry load: the rate φ grew at since the last
            // line, where it is known, else ε̇₀.
            eta = strain(phi, phi_jammed) / max_rate / dt / steps_per_second;
            if (phi_last > 0 && phi > phi_last && elapsed > wall_last)
              eta = std::max(eta, std::log(phi_jammed / phi) / (std::log(phi / phi_last) / (elapsed - wall_last)));
          }
        else if (ke_last > jam.kinetic_energy_per_particle && jam.kinetic_energy_threshold > 0)
          {
            const double rate = std::log(ke_last / jam.kinetic_energy_per_particle) / (elapsed - wall_last);
            eta = std::max(0.0, std::log(jam.kinetic_energy_per_particle / jam.kinetic_energy_threshold) / rate);
          }
        ke_last   = jam.kinetic_energy_per_particle;
        phi_last  = phi;
        wall_last = elapsed;
        return eta;
      }

    private:
      const double phi_jammed, phi_loose_end;
      double       ke_last = -1, phi_last = -1, wall_last = 0;
    };
  } // namespace

  int run_compression(const Parameters &p, const std::string &prm_text, const std::string &prm_file)
  {
    const bool testing = p.output.testing;
    // A checkpoint to resume from, and the scene: both checked before anything is written.
    RunCheckpoints                    checkpoints(p, prm_text);
    const std::optional<StateArchive> resumed = checkpoints.find();
    const bool has_soft = p.particles.soft_fraction > 0 && std::lround(p.particles.soft_fraction * p.particles.n_particles) > 0;
    const std::unique_ptr<CompressionScene> scene = has_soft ? make_mixture_scene(p) : make_hard_disc_scene(p);
    PackingSolver &solver = scene->solver();

    // Only now, with the input known good, touch the output directory.
    const std::string dir = p.output_directory;
    std::filesystem::create_directories(dir);

    RunState run;
    run.step = scene->first_step, run.time = scene->first_time;
    FireRelaxation fire;
    if (resumed)
      {
        solver.load(*resumed);
        run = RunCheckpoints::run_state(*resumed);
        fire.load(*resumed);
      }
    else
      {
        scene->start();
        run.loose = p.compression.wall_control == CompressionParameters::WallControl::stress &&
                    p.compression.loose_strain_rate > 0;
      }

    const double      dt             = solver.time_step();
    const bool        stress_control = p.compression.wall_control == CompressionParameters::WallControl::stress;
    const double      sigma0         = p.compression.confining_pressure;
    const StressServo servo{sigma0, p.compression.max_strain_rate, p.compression.servo_gain,
                            0.5 * p.compression.stress_tolerance};
    // While the packing is loose (few bodies bear load), the same servo at the loose strain rate;
    // the stage ends once, for good, at a check.
    const double      loose_rate = p.compression.loose_strain_rate;
    const StressServo loose_servo{sigma0, loose_rate > 0 ? loose_rate : p.compression.max_strain_rate,
                                  p.compression.servo_gain, 0.5 * p.compression.stress_tolerance};
    const bool        use_fire = p.compression.relaxation == CompressionParameters::Relaxation::fire;
    const JammingCriterion criterion{sigma0, p.compression.stress_tolerance, p.compression.kinetic_energy_factor,
                                     p.contact.normal_modulus, p.compression.exclude_rattlers_from_kinetic_energy};
    const double inertial_factor = p.particles.mean_diameter * std::sqrt(p.particles.density / sigma0);
    const double d_min           = p.particles.mean_diameter * (1 - p.particles.diameter_spread);
    const bool   soft            = solver.soft_measures().has_value();
    const std::size_t n_bodies_all = solver.bodies().size();

    std::vector<std::string> columns{
      "step", "time", "phi", "wall_stress_xx_over_sigma0", "wall_stress_yy_over_sigma0",
      "stress_xx_over_sigma0", "stress_yy_over_sigma0", "stress_xy_over_sigma0",
      "kinetic_energy_per_particle", "kinetic_energy_threshold", "z", "eta",
      "mean_overlap_over_diameter", "strain_rate_x", "strain_rate_y"};
    if (soft)
      columns.push_back("mean_sphericity");
    CsvWriter series = resumed ? CsvWriter(dir + "/time_series.csv", columns, double(run.step)) :
                                 CsvWriter(dir + "/time_series.csv", columns);
    ParaViewWriter paraview(dir);
    Progress       progress(std::cout, p.output.progress_interval, !testing);
    progress.add_elapsed(run.wall_seconds);
    if (!testing)
      std::cout << scene->banner(prm_file) << ", " << parallel::n_threads() << " thread(s)\n";

    auto network = solver.network();
    auto metrics = compute_packing_metrics(network);
    JammingCriterion::State jam{false, 0, 0, false};
    if (resumed)
      {
        paraview.resume(run.paraview_frames);
        std::printf("resuming from %s at step %lu (%s)\n", checkpoints.path().c_str(), run.step,
                    run.loose ? "loose stage" : run.relaxing ? "FIRE relaxation" : "loaded stage");
      }
    else
      paraview.write(solver.bodies(), network, run.time);

    double        time = run.time, rate_x = run.rate_x, rate_y = run.rate_y, max_rate = run.max_rate;
    unsigned long step = run.step;
    bool          loose = run.loose, relaxing = run.relaxing;
    unsigned long loose_steps = run.loose_steps;
    const unsigned long first_step = scene->first_step;
    const unsigned long last_step  = first_step + p.time_integration.max_steps;

    // A gas at rest at the start: its contact-free compression in one go, to a few steps before
    // the first contact (gas_compression.h). Not on a resume: the uninterrupted run skipped at
    // its start only, and a resumed run must take the same steps.
    unsigned long skipped = run.skipped_steps;
    if (p.compression.skip_contact_free_stage && stress_control && !resumed &&
        gas_compression::at_rest_without_contact(solver))
      {
        const StressServo &gas_servo = loose ? loose_servo : servo;
        const double rx = gas_servo.strain_rate(solver.wall_stress_xx(), solver.affine_stiffness_xx(), dt);
        const double ry = gas_servo.strain_rate(solver.wall_stress_yy(), solver.affine_stiffness_yy(), dt);
        if (rx == ry && rx > 0 && rx * dt < 1)
          {
            const double        s         = 1 - rx * dt;
            const unsigned long n_contact = gas_compression::steps_to_first_contact(solver.bodies(), solver.walls(), s);
            skipped = std::min(n_contact > gas_margin ? n_contact - gas_margin : 0, last_step - step);
            if (skipped > 0)
              {
                const double phi0 = metrics.phi;
                solver.scale_gas(std::pow(s, double(skipped)));
                step += skipped;
                time += skipped * dt;
                rate_x = rx, rate_y = ry;
                if (!loose)
                  max_rate = std::max(max_rate, rx);
                network  = solver.network();
                metrics  = compute_packing_metrics(network);
                if (!testing)
                  std::printf("contact-free stage: %lu steps in one go (phi %.4f -> %.4f), first contact in %lu steps\n",
                              skipped, phi0, metrics.phi, n_contact - skipped);
              }
          }
      }

    // The state of the last check that passed, to fall back on if the run goes unstable.
    StateArchive  good;
    solver.save(good);
    unsigned long good_step = step;
    double        good_time = time;
    // Where the stepping starts, for the rate of steps of the ETA.
    const unsigned long stepping_from = step;
    const double        stepping_wall = progress.elapsed();
    EtaEstimate   eta(p.particles.soft_fraction);
    std::string   stop_reason;
    while (step < last_step)
      {
        if (stress_control)
          {
            const StressServo &sv = loose ? loose_servo : servo;
            rate_x = sv.strain_rate(solver.wall_stress_xx(), solver.affine_stiffness_xx(), dt);
            rate_y = sv.strain_rate(solver.wall_stress_yy(), solver.affine_stiffness_yy(), dt);
            if (!loose) // the inertial number reported is that of the loaded packing
              max_rate = std::max({max_rate, std::abs(rate_x), std::abs(rate_y)});
          }
        solver.step(rate_x, rate_y);
        if (relaxing)
          fire.steer(solver);
        time += dt;
        ++step;

        const bool check  = step % p.compression.check_interval == 0;
        const bool record = step % p.output.time_series_interval == 0;
        if (!(check || record || step == last_step))
          continue;

        network = solver.network();
        metrics = compute_packing_metrics(network);
        jam     = criterion.evaluate(metrics, solver.kinetic_energies(), solver.wall_stress_xx(),
                                     solver.wall_stress_yy());
        stop_reason = instability(solver, network, d_min);
        if (!stop_reason.empty())
          break;
        good = StateArchive();
        solver.save(good);
        good_step = step, good_time = time;

        if (record)
          {
            std::vector<double> row{double(step), time, metrics.phi, solver.wall_stress_xx() / sigma0,
                                    solver.wall_stress_yy() / sigma0, metrics.stress[0] / sigma0,
                                    metrics.stress[1] / sigma0, metrics.stress[2] / sigma0,
                                    jam.kinetic_energy_per_particle, jam.kinetic_energy_threshold, metrics.z,
                                    metrics.eta, metrics.mean_overlap / p.particles.mean_diameter, rate_x, rate_y};
            if (soft)
              row.push_back(mean(solver.soft_measures()->sphericities));
            series.row(row);
          }
        if (p.output.vtu_interval > 0 && step % p.output.vtu_interval == 0)
          paraview.write(solver.bodies(), network, time);

        if (progress.due())
          {
            const double steps_per_second =
              (step - stepping_from) / std::max(1e-9, progress.elapsed() - stepping_wall);
            const double pressure = 0.5 * (solver.wall_stress_xx() + solver.wall_stress_yy()) / sigma0;
            char         line[256];
            const char *stage = !stress_control ? "fixed walls" : loose ? "loose" : relaxing ? "FIRE" : "loaded";
            std::snprintf(line, sizeof line, "step %9lu  phi %.4f  sigma/sigma0 %.3f %.3f  KE/KE* %9.3g  z %.3f  %s",
                          step, metrics.phi, solver.wall_stress_xx() / sigma0, solver.wall_stress_yy() / sigma0,
                          jam.kinetic_energy_threshold > 0 ?
                            jam.kinetic_energy_per_particle / jam.kinetic_energy_threshold : INFINITY,
                          metrics.z, stage);
            progress.print(line, eta.seconds(stress_control, loose, pressure, metrics.phi, loose_servo.max_strain_rate,
                                             servo.max_strain_rate, dt, steps_per_second, last_step - step,
                                             progress.elapsed(), jam));
          }
        if (loose && double(n_bodies_all - metrics.n_rattlers) >= p.compression.loose_load_bearing * n_bodies_all)
          {
            // A gas of stiff bodies with a velocity-independent restitution compressed at the rate
            // ε̇ is the gas compressed at ε̇₀ seen in a time ε̇/ε̇₀ faster: the same configurations,
            // velocities ε̇/ε̇₀ larger. Scaling the velocities by ε̇₀/ε̇ is meant to hand the loaded
            // stage the state the slow compression would have reached; measured, it does not
            // quite (z̄ 0.02 lower; doc/theory.md, doc/validation.md), so the stage is off by default.
            solver.steer_velocities(servo.max_strain_rate / loose_servo.max_strain_rate, 0);
            loose       = false;
            loose_steps = step - first_step;
          }
        if (stress_control && use_fire && !relaxing && jam.stress_reached)
          relaxing = true; // σ₀ is held: FIRE from here on
        if (stress_control && jam.jammed)
          {
            // Under FIRE, a zeroed velocity field says nothing of rest: the criterion must hold
            // again after a check interval of unsteered dynamics.
            if (!relaxing || fire.paused)
              break;
            fire.paused = true;
          }
        else if (relaxing)
          fire.paused = false;
        if (checkpoints.due(step, last_step))
          {
            StateArchive c;
            solver.save(c);
            fire.save(c);
            checkpoints.write(c, {step, time, rate_x, rate_y, max_rate, progress.elapsed(), paraview.frame_times(),
                                  skipped, loose, loose_steps, relaxing});
          }
      }

    if (!stop_reason.empty())
      {
        // Keep the last good state, then stop with the reason.
        solver.load(good);
        write_snapshot(dir + "/last_good.h5", solver.state(), solver.network(), good_time, good_step,
                       p.particles.density, prm_text);
        throw RunAborted("step " + std::to_string(step) + ": " + stop_reason + "; the last good state (step " +
                         std::to_string(good_step) + ") is in " + dir + "/last_good.h5");
      }

    // The final state and its measurements.
    network = solver.network();
    metrics = compute_packing_metrics(network);
    jam = criterion.evaluate(metrics, solver.kinetic_energies(), solver.wall_stress_xx(), solver.wall_stress_yy());
    const bool jammed = stress_control && jam.jammed;
    paraview.write(solver.bodies(), network, time);
    write_snapshot(dir + "/final.h5", solver.state(), network, time, step, p.particles.density, prm_text);

    const auto   measures = solver.soft_measures();
    const auto   n_bodies = solver.bodies().size();
    double       o_mean = 0, o_var = 0;
    if (measures)
      {
        o_mean = mean(measures->sphericities);
        for (const double v : measures->sphericities)
          o_var += (v - o_mean) * (v - o_mean) / measures->sphericities.size();
      }
    const double penetration = measures ? solver.max_interpenetration() / p.particles.mean_diameter : 0;
    const double wall        = progress.elapsed();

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
    summary.add("contact_free_steps_skipped", skipped);
    summary.add("loose_strain_rate", loose_rate);
    summary.add("loose_stage_steps", loose ? step - first_step : loose_steps);
    summary.add("relaxation", use_fire ? "FIRE" : "dynamics");
    summary.add("fire_velocity_stops", fire.n_stops());
    summary.add("time_step", dt);
    summary.add("critical_time_step", scene->critical_time_step);
    scene->add_details(summary);
    summary.add("n_threads", parallel::n_threads());
    summary.add("neighbour_list_builds", solver.n_list_builds());
    for (const auto &[part, seconds] : solver.timings())
      {
        std::string key = "seconds_" + part;
        std::replace(key.begin(), key.end(), ' ', '_');
        summary.add(key, seconds);
      }
    summary.add_raw("domain", domain_json(solver.walls()));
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
    if (!testing)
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
    checkpoints.finished();
    return code;
  }
} // namespace softpack
