// `softpack run` of a packing with soft particles (κ > 0): the same protocol as the hard-disc
// compression (SPEC §2: affine compression, stress servo, jamming criterion), with the soft bodies
// as finite-element discs and node-to-boundary contacts (MixtureSolver), and SPEC §8's outputs.
#include <softpack/analysis/packing_metrics.h>
#include <softpack/app/run_checkpoints.h>
#include <softpack/app/scenes.h>
#include <softpack/base/input_error.h>
#include <softpack/base/parallel.h>
#include <softpack/base/parameters.h>
#include <softpack/base/progress.h>
#include <softpack/dynamics/jamming_criterion.h>
#include <softpack/dynamics/mixture_solver.h>
#include <softpack/dynamics/stress_servo.h>
#include <softpack/dynamics/time_step.h>
#include <softpack/io/csv_writer.h>
#include <softpack/io/json_writer.h>
#include <softpack/io/paraview_writer.h>
#include <softpack/io/snapshot.h>
#include <softpack/scene/packing_generator.h>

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
    SoftNodeState node_state(const SoftBodies &soft, const std::vector<int> &soft_index)
    {
      SoftNodeState s;
      std::vector<std::size_t> body_of(soft.n_bodies());
      for (std::size_t i = 0; i < soft_index.size(); ++i)
        if (soft_index[i] >= 0)
          body_of[soft_index[i]] = i;
      for (std::size_t b = 0; b < soft.n_bodies(); ++b)
        for (std::size_t k = 0; k < soft.shape().n_nodes(); ++k)
          s.body.push_back(body_of[b]);
      s.x = soft.x, s.y = soft.y, s.vx = soft.vx, s.vy = soft.vy;
      for (const auto k : soft.shape().boundary_nodes)
        s.boundary.push_back(k);
      return s;
    }
  } // namespace

  int run_mixture_compression(const Parameters &p, const std::string &prm_text, const std::string &prm_file)
  {
    const bool testing = p.output.testing;
    // A checkpoint to resume from (checked before anything is written).
    RunCheckpoints                  checkpoints(p, prm_text);
    const std::optional<Checkpoint> resumed = checkpoints.find();
    DiscSystem discs;
    Domain     domain;
    generate_random_gas(p.particles, discs, domain);

    // The soft bodies replace the discs flagged soft, at the same place and size.
    const NeoHookean       material(p.soft_material.youngs_modulus, p.soft_material.poissons_ratio);
    const SoftBodyTemplate shape(p.soft_bodies.refinements, p.soft_bodies.degree);
    SoftBodies             soft(shape, material, p.particles.density, p.soft_bodies.selective_integration);
    std::vector<int>       soft_index(discs.size(), -1);
    double                 r_soft_min = INFINITY;
    for (std::size_t i = 0; i < discs.size(); ++i)
      if (discs.soft[i])
        {
          soft_index[i] = soft.add_body(discs.x[i], discs.y[i], discs.radius[i]);
          r_soft_min    = std::min(r_soft_min, discs.radius[i]);
        }

    const std::string dir = p.output_directory;
    std::filesystem::create_directories(dir);

    MixtureSolver::Settings set;
    set.law.normal_stiffness     = p.contact.normal_modulus;
    set.law.tangential_stiffness = p.contact.stiffness_ratio * p.contact.normal_modulus;
    set.law.friction             = p.contact.friction_coefficient;
    set.law.damping_ratio        = ContactLaw::damping_ratio_from_restitution(p.contact.restitution);
    set.line_stiffness           = p.contact.normal_modulus / p.particles.mean_diameter;
    const double nu              = p.soft_material.poissons_ratio;
    set.soft_contact_modulus     = p.soft_material.youngs_modulus / (1 - nu * nu);
    set.mass_damping             = p.damping.mass_proportional;
    set.internal_damping =
      2 * p.soft_bodies.internal_damping_ratio * std::sqrt(material.shear_modulus() / p.particles.density) / r_soft_min;
    set.skin = p.time_integration.neighbour_skin * p.particles.mean_diameter;

    // Time step: the smaller of the hard limit (disc contacts) and the soft limit (the body's
    // highest mode with the stiffest node penalty on its lightest boundary node).
    double m_hard = INFINITY;
    for (std::size_t i = 0; i < discs.size(); ++i)
      if (!discs.soft[i])
        m_hard = std::min(m_hard, discs.mass[i]);
    const auto hard_estimate = estimate_time_step(std::isfinite(m_hard) ? m_hard : discs.mass[0],
                                                  set.law.normal_stiffness, set.law.tangential_stiffness,
                                                  set.law.damping_ratio, p.time_integration.safety_factor);
    SoftBodies probe(shape, material, p.particles.density, p.soft_bodies.selective_integration);
    probe.add_body(0, 0, r_soft_min);
    double omega2_node = 0;
    for (std::size_t kb = 0; kb < shape.boundary_nodes.size(); ++kb)
      omega2_node = std::max(omega2_node, set.line_stiffness * r_soft_min * shape.boundary_tributary_length[kb] /
                                            probe.mass[shape.boundary_nodes[kb]]);
    const double omega_soft      = std::sqrt(std::pow(probe.max_frequency(r_soft_min), 2) + omega2_node);
    const double dt_soft_natural = p.soft_bodies.safety_factor * 2 / omega_soft;

    // Mass scaling: heavier soft nodes, a √s longer soft limit; the internal damping keeps its ratio.
    const double mass_scaling =
      p.soft_bodies.mass_scaling > 0 ? p.soft_bodies.mass_scaling :
                                       std::max(1.0, std::pow(hard_estimate.step / dt_soft_natural, 2));
    for (double &m : soft.mass)
      m *= mass_scaling;
    set.internal_damping /= std::sqrt(mass_scaling);
    const double dt_soft_crit = 2 / omega_soft * std::sqrt(mass_scaling);
    const double dt_soft      = dt_soft_natural * std::sqrt(mass_scaling);
    set.time_step             = std::min(hard_estimate.step, dt_soft);
    const double dt           = set.time_step;

    MixtureSolver solver(discs, soft, soft_index, domain, set);
    RunState      run;
    if (resumed)
      {
        solver.load(*resumed);
        run = RunCheckpoints::run_state(*resumed);
      }
    else
      solver.initialise();

    const bool        stress_control = p.compression.wall_control == CompressionParameters::WallControl::stress;
    const double      sigma0         = p.compression.confining_pressure;
    const StressServo servo{sigma0, p.compression.max_strain_rate, p.compression.servo_gain,
                            0.5 * p.compression.stress_tolerance};
    const JammingCriterion criterion{sigma0, p.compression.stress_tolerance, p.compression.kinetic_energy_factor,
                                     set.law.normal_stiffness, p.compression.exclude_rattlers_from_kinetic_energy};
    const double inertial_factor = p.particles.mean_diameter * std::sqrt(p.particles.density / sigma0);
    const double d_min           = p.particles.mean_diameter * (1 - p.particles.diameter_spread);

    const std::vector<std::string> columns{
      "step", "time", "phi", "wall_stress_xx_over_sigma0", "wall_stress_yy_over_sigma0",
      "stress_xx_over_sigma0", "stress_yy_over_sigma0", "stress_xy_over_sigma0",
      "kinetic_energy_per_particle", "kinetic_energy_threshold", "z", "eta",
      "mean_overlap_over_diameter", "strain_rate_x", "strain_rate_y", "mean_sphericity"};
    CsvWriter series = resumed ? CsvWriter(dir + "/time_series.csv", columns, double(run.step)) :
                                 CsvWriter(dir + "/time_series.csv", columns);
    ParaViewWriter paraview(dir);
    Progress       progress(std::cout, p.output.progress_interval, !testing);
    progress.add_elapsed(run.wall_seconds);
    if (!testing)
      std::cout << "softpack run " << prm_file << ": " << discs.size() << " bodies (" << soft.n_bodies()
                << " soft, " << shape.n_nodes() << " nodes each), mu = " << set.law.friction << ", sigma0 = "
                << sigma0 << " Pa, dt = " << dt << " s (hard limit " << hard_estimate.step << " s, soft limit "
                << dt_soft << " s)\n";

    auto mean_sphericity = [&]() {
      const auto o = solver.sphericities();
      double     m = 0;
      for (const double v : o)
        m += v;
      return o.empty() ? 0.0 : m / o.size();
    };

    auto network = solver.network();
    auto metrics = compute_packing_metrics(network);
    JammingCriterion::State jam{false, 0, 0, false};
    if (resumed)
      {
        paraview.resume(run.paraview_frames);
        std::printf("resuming from %s at step %lu\n", checkpoints.path().c_str(), run.step);
      }
    else
      paraview.write(discs, network, 0);

    double        time = run.time, rate_x = run.rate_x, rate_y = run.rate_y, max_rate = run.max_rate;
    unsigned long step = run.step;
    const unsigned long last_step = p.time_integration.max_steps;
    std::string   stop_reason;
    auto          check_state = [&]() -> std::string {
      if (!(solver.min_jacobian() > 0))
        return "soft body " + std::to_string(solver.body_of_min_jacobian()) + " has an inverted element (J = " +
               std::to_string(solver.min_jacobian()) + "): lower the Compression/Maximum strain rate or the "
               "Soft bodies/Safety factor";
      for (std::size_t i = 0; i < discs.size(); ++i)
        if (!std::isfinite(discs.x[i] + discs.y[i] + discs.vx[i] + discs.vy[i]))
          return "body " + std::to_string(i) + " has a non-finite position or velocity";
      for (const auto &c : network.contacts)
        if (c.overlap > 0.1 * d_min)
          {
            std::ostringstream s;
            s << "the overlap of body " << c.i << " with " << (c.j >= 0 ? "body " : "wall ") << c.j << " is "
              << c.overlap / d_min << " of the smallest diameter (> 0.1)";
            return s.str();
          }
      return "";
    };

    while (step < last_step)
      {
        if (stress_control)
          {
            rate_x   = servo.strain_rate(solver.wall_stress_xx(), solver.affine_stiffness_xx(), dt);
            rate_y   = servo.strain_rate(solver.wall_stress_yy(), solver.affine_stiffness_yy(), dt);
            max_rate = std::max({max_rate, std::abs(rate_x), std::abs(rate_y)});
          }
        solver.step(rate_x, rate_y);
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
        stop_reason = check_state();
        if (!stop_reason.empty())
          break;
        if (record)
          series.row({double(step), time, metrics.phi, solver.wall_stress_xx() / sigma0,
                      solver.wall_stress_yy() / sigma0, metrics.stress[0] / sigma0, metrics.stress[1] / sigma0,
                      metrics.stress[2] / sigma0, jam.kinetic_energy_per_particle, jam.kinetic_energy_threshold,
                      metrics.z, metrics.eta, metrics.mean_overlap / p.particles.mean_diameter, rate_x, rate_y,
                      mean_sphericity()});
        if (p.output.vtu_interval > 0 && step % p.output.vtu_interval == 0)
          paraview.write(discs, network, time);
        if (progress.due())
          {
            char line[256];
            std::snprintf(line, sizeof line, "step %9lu  phi %.4f  sigma/sigma0 %.3f %.3f  KE/KE* %9.3g  z %.3f",
                          step, metrics.phi, solver.wall_stress_xx() / sigma0, solver.wall_stress_yy() / sigma0,
                          jam.kinetic_energy_threshold > 0 ?
                            jam.kinetic_energy_per_particle / jam.kinetic_energy_threshold : INFINITY,
                          metrics.z);
            progress.print(line, -1);
          }
        if (stress_control && jam.jammed)
          break;
        if (checkpoints.due(step, last_step))
          {
            Checkpoint c;
            solver.save(c);
            checkpoints.write(c, {step, time, rate_x, rate_y, max_rate, progress.elapsed(), paraview.frame_times()});
          }
      }
    if (!stop_reason.empty())
      {
        write_snapshot(dir + "/last_state.h5", discs, domain, network, {}, {}, {}, time, step,
                       p.particles.density, prm_text, node_state(soft, soft_index));
        throw RunAborted("step " + std::to_string(step) + ": " + stop_reason + "; the state then is in " + dir +
                         "/last_state.h5");
      }

    network = solver.network();
    metrics = compute_packing_metrics(network);
    jam = criterion.evaluate(metrics, solver.kinetic_energies(), solver.wall_stress_xx(), solver.wall_stress_yy());
    const bool jammed = stress_control && jam.jammed;
    paraview.write(discs, network, time);
    std::vector<std::uint32_t> hf, hs;
    std::vector<double>        hx;
    {
      std::vector<std::pair<std::uint64_t, double>> springs;
      for (const auto &[key, xi] : solver.histories())
        if (!(key >> 63) && xi != 0)
          springs.emplace_back(key, xi);
      std::sort(springs.begin(), springs.end());
      for (const auto &[key, xi] : springs)
        {
          hf.push_back(std::uint32_t(key >> 32));
          hs.push_back(std::uint32_t(key & 0xffffffffu));
          hx.push_back(xi);
        }
    }
    write_snapshot(dir + "/final.h5", discs, domain, network, hf, hs, hx, time, step, p.particles.density,
                   prm_text, node_state(soft, soft_index));

    const auto sph = solver.sphericities();
    double     o_mean = 0, o_var = 0;
    for (const double v : sph)
      o_mean += v / sph.size();
    for (const double v : sph)
      o_var += (v - o_mean) * (v - o_mean) / sph.size();
    const double penetration = solver.max_interpenetration() / p.particles.mean_diameter;
    const double wall        = progress.elapsed();

    JsonObject summary;
    summary.add("phi", metrics.phi);
    summary.add("z", metrics.z);
    summary.add("eta", metrics.eta);
    summary.add("phi_prime", metrics.phi_prime);
    summary.add("n_particles", discs.size());
    summary.add("n_soft", soft.n_bodies());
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
    summary.add("mean_sphericity", o_mean);
    summary.add("std_sphericity", std::sqrt(o_var));
    summary.add("max_interpenetration_over_diameter", penetration);
    summary.add("kinetic_energy_per_particle", jam.kinetic_energy_per_particle);
    summary.add("kinetic_energy_threshold", jam.kinetic_energy_threshold);
    summary.add("friction_coefficient", set.law.friction);
    summary.add("contact_damping_ratio", set.law.damping_ratio);
    summary.add("time_step", dt);
    summary.add("time_step_hard", hard_estimate.step);
    summary.add("time_step_soft", dt_soft);
    summary.add("critical_time_step", std::min(hard_estimate.critical, dt_soft_crit));
    summary.add("soft_nodes_per_body", shape.n_nodes());
    summary.add("soft_mass_scaling", mass_scaling);
    summary.add("internal_damping", set.internal_damping);
    summary.add("n_threads", parallel::n_threads());
    summary.add("neighbour_list_builds", solver.pairs().n_builds());
    summary.add("seconds_contacts", solver.timers[0]);
    summary.add("seconds_soft_forces", solver.timers[1]);
    summary.add("seconds_hard_forces", solver.timers[2]);
    summary.add("seconds_integration", solver.timers[3]);
    char domain_text[200];
    std::snprintf(domain_text, sizeof domain_text, "{\"xmin\": %.12g, \"xmax\": %.12g, \"ymin\": %.12g, \"ymax\": %.12g}",
                  domain.x_min, domain.x_max, domain.y_min, domain.y_max);
    summary.add_raw("domain", domain_text);
    summary.write_atomically(dir + "/summary.json");

    std::printf("jammed: %s\n", jammed ? "true" : "false");
    std::printf("n_particles: %zu\nn_soft: %zu\nn_rattlers: %u\n", discs.size(), soft.n_bodies(), metrics.n_rattlers);
    std::printf("phi: %.6f\nz: %.6f\neta: %.6f\n", metrics.phi, metrics.z, metrics.eta);
    std::printf("mean_sphericity: %.6f\nstd_sphericity*100: %.6f\n", o_mean, 100 * std::sqrt(o_var));
    std::printf("stress_xx/sigma0: %.6f\nstress_yy/sigma0: %.6f\nstress_xy/sigma0: %.6f\n", metrics.stress[0] / sigma0,
                metrics.stress[1] / sigma0, metrics.stress[2] / sigma0);
    std::printf("wall_stress_xx/sigma0: %.6f\nwall_stress_yy/sigma0: %.6f\n", solver.wall_stress_xx() / sigma0,
                solver.wall_stress_yy() / sigma0);
    std::printf("mean_overlap/diameter/1e-4: %.6f\n", 1e4 * metrics.mean_overlap / p.particles.mean_diameter);
    // Penalty contacts overlap by ~1e-3 D̄ (mean ~5e-4 D̄ at 1 MPa); passing through would be O(D̄).
    std::printf("no interpenetration beyond 1e-2 diameter: %s\n", penetration < 1e-2 ? "true" : "false");
    std::printf("max_interpenetration/diameter/1e-3: %.6f\n", 1e3 * penetration);
    if (!testing)
      std::printf("inertial number: %.3g\nsteps: %lu\nsimulated time: %.6g s\n"
                  "wall time: %.1f s (contacts %.1f, soft forces %.1f, hard forces %.1f, integration %.1f)\n"
                  "output: %s/\n",
                  max_rate * inertial_factor, step, time, wall, solver.timers[0], solver.timers[1],
                  solver.timers[2], solver.timers[3], dir.c_str());
    const int code = end_of_run_analysis(p, dir, jammed);
    checkpoints.finished();
    return code;
  }
} // namespace softpack
