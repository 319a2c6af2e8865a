// The loading protocol `simple shear` (issue 15 item 3): the isotropic compression of SPEC §2 to
// a jammed state in a periodic cell, then a simple shear of the cell (its b vector tilts at γ̇,
// Lees–Edwards by the deforming cell) under a constant normal stress σ_yy, held by the same
// servo on the cell height. It is a protocol, not a Scene: the run loop, the outputs and the
// checkpoints of LoadingRun are those of the compression, and the isotropic stage is that
// protocol itself, run first.
#include <softpack/app/compression_run.h>
#include <softpack/app/loading_protocol.h>
#include <softpack/app/protocol_series.h>
#include <softpack/app/protocol_snapshots.h>
#include <softpack/app/simple_shear.h>
#include <softpack/base/batch_means.h>
#include <softpack/base/input_error.h>
#include <softpack/base/parameters.h>
#include <softpack/base/state_archive.h>
#include <softpack/dynamics/packing_solver.h>
#include <softpack/io/json_writer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace softpack
{
  namespace
  {
    // The columns of shear.csv; the rows are also kept (and checkpointed) for the steady means.
    const std::vector<std::string> &shear_columns()
    {
      static const std::vector<std::string> c{"step",      "time",         "shear_strain", "shear_stress_over_sigma0",
                                              "normal_stress_over_sigma0", "mu_eff",       "cell_area",
                                              "phi",       "z",            "n_rattlers",   "mean_cell_order",
                                              "coaxiality_S", "kinetic_energy_per_particle", "strain_rate_y",
                                              "cell_tilt"};
      return c;
    }

    // The columns of the network whose steady-state means summary.json reports (from the rows);
    // the stresses' means are over every step (SimpleShear::blocks).
    const std::vector<std::string> &steady_columns()
    {
      static const std::vector<std::string> c{"phi", "z", "mean_cell_order", "coaxiality_S"};
      return c;
    }

    // The steady half of the strain is cut into this many blocks of steps for the stresses' errors.
    constexpr unsigned int n_blocks = 10;

    class SimpleShear : public LoadingProtocol
    {
    public:
      explicit SimpleShear(const Parameters &p)
        : isotropic(make_isotropic_compression(p))
      {}

      void run(LoadingRun &r) override;

      void save(StateArchive &c) const override
      {
        isotropic->save(c);
        c.put_integer("shear/stage", shearing ? 1 : 0);
        c.put_integer("shear/first_step", first_step);
        c.put("shear/block_tau", block_tau);
        c.put("shear/block_sigma_n", block_sigma_n);
        c.put("shear/block_steps", block_steps);
        rows.save(c);
      }

      void load(const StateArchive &c) override
      {
        isotropic->load(c);
        shearing   = c.has("shear/stage") && c.get_integer("shear/stage") == 1;
        first_step = c.has("shear/first_step") ? c.get_integer("shear/first_step") : 0;
        if (c.has("shear/block_tau"))
          {
            block_tau     = c.get_reals("shear/block_tau");
            block_sigma_n = c.get_reals("shear/block_sigma_n");
            block_steps   = c.get_reals("shear/block_steps");
          }
        rows.load(c);
      }

      std::string describe(const LoadingRun &r) const override
      {
        return shearing ? "shear stage" : isotropic->describe(r);
      }

      void add_summary(JsonObject &summary, const LoadingRun &r) const override;

    private:
      const std::vector<double> &column(const std::string &name) const { return rows.column(name); }

      /** σ_n, γ̇ of the shear stage from the parameters. */
      static double normal_stress(const Parameters &p)
      {
        return p.shear.normal_stress > 0 ? p.shear.normal_stress : p.compression.confining_pressure;
      }
      static double shear_rate(const Parameters &p)
      {
        return p.shear.inertial_number / (p.particles.mean_diameter * std::sqrt(p.particles.density / normal_stress(p)));
      }

      std::unique_ptr<LoadingProtocol> isotropic;
      bool                             shearing   = false;
      unsigned long                    first_step = 0; // the step the shear began at
      ProtocolSeries                   rows{shear_columns(), "shear/rows/"}; // shear.csv
      // Σ τ, Σ σ_n and the steps of each block of the steady half (γ ≥ γ_total / 2), every step.
      std::vector<double> block_tau = std::vector<double>(n_blocks, 0.0), block_sigma_n = block_tau,
                          block_steps = block_tau;
    };

    void SimpleShear::run(LoadingRun &r)
    {
      const Parameters &p      = r.parameters();
      PackingSolver    &solver = r.solver();
      RunState         &s      = r.state();
      if (!shearing)
        {
          isotropic->run(r);
          if (!r.jamming().jammed)
            {
              std::printf("simple shear: the isotropic stage did not jam within Time integration/Maximum number of "
                          "steps (step %lu): no shear\n", s.step);
              return;
            }
          shearing   = true;
          first_step = s.step;
        }

      const double sigma0 = r.confining_pressure(), sigma_n = normal_stress(p), gamma_dot = shear_rate(p);
      if (!solver.set_shear_rate(gamma_dot))
        throw InputError("the entry 'Compression/Loading protocol' = simple shear needs a periodic cell "
                         "(Domain/Boundary = periodic)");
      const double        dt         = r.time_step();
      const double        d_gamma    = gamma_dot * dt; // strain per step
      const unsigned long n_steps    = std::max(1L, std::lround(p.shear.shear_strain / d_gamma));
      const unsigned long row_steps  = std::max(1L, std::lround(p.shear.strain_interval / d_gamma));
      std::vector<unsigned long> snapshot_steps;
      for (const double g : p.shear.snapshot_strains)
        snapshot_steps.push_back(std::max(1L, std::lround(g / d_gamma)));
      // The normal stress on the cell height only, capped at the shear rate: the width stays.
      const StressServo      servo     = r.servo(sigma_n, gamma_dot);
      const JammingCriterion criterion = r.criterion(sigma_n);
      const std::string      dir       = r.output_directory();
      rows.open(dir + "/shear.csv",
                r.resumed_from() && r.resumed_from()->has("shear/stage") && r.resumed_from()->get_integer("shear/stage") == 1,
                double(s.step));
      if (!p.output.testing && s.step == first_step)
        std::printf("shear stage: gamma_dot %.6g 1/s (I = %g), sigma_n %.6g Pa, %lu steps to gamma = %g\n", gamma_dot,
                    p.shear.inertial_number, sigma_n, n_steps, p.shear.shear_strain);

      auto add_row = [&]() {
        const PeriodicCell  &cell = *solver.periodic_cell();
        const double         tau  = -solver.wall_stress_xy(), sn = solver.wall_stress_yy();
        const auto           ke   = r.jamming().kinetic_energy_per_particle;
        const auto [n_bar, S]     = cell_order_and_coaxiality(r.network(), p.analysis.force_threshold);
        const std::vector<double> row{double(s.step), s.time, (s.step - first_step) * d_gamma, tau / sigma0,
                                      sn / sigma0,    tau / sn, cell.area(), r.metrics().phi, r.metrics().z,
                                      double(r.metrics().n_rattlers), n_bar, S, ke, s.rate_y,
                                      cell.b_x() / cell.b_y()};
        rows.row(row);
      };
      if (s.step == first_step) // the jammed state the shear starts from
        add_row();

      while (s.step - first_step < n_steps && s.step < r.last_step())
        {
          const double rate_y =
            servo.strain_rate(solver.wall_stress_yy(), solver.affine_stiffness_yy(), dt);
          r.step(0, rate_y);
          const unsigned long k        = s.step - first_step;
          if (2 * k >= n_steps) // the steady half: the stresses of every step, by block
            {
              const unsigned long k_half = (n_steps + 1) / 2;
              const std::size_t   b      = (k - k_half) * n_blocks / (n_steps - k_half + 1);
              block_tau[b] -= solver.wall_stress_xy();
              block_sigma_n[b] += solver.wall_stress_yy();
              block_steps[b] += 1;
            }
          const bool          row_due  = k % row_steps == 0 || k == n_steps;
          const bool          snap_due = std::find(snapshot_steps.begin(), snapshot_steps.end(), k) != snapshot_steps.end();
          if (!r.at_check() && !row_due && !snap_due)
            continue;
          r.measure(criterion);
          r.record();
          if (row_due)
            add_row();
          if (snap_due)
            {
              char name[64];
              std::snprintf(name, sizeof name, "shear_gamma_%.4g", k * d_gamma);
              write_analysed_snapshot(r, name);
            }
          if (r.progress_due())
            {
              char stage[96];
              const auto &mu = column("mu_eff");
              std::snprintf(stage, sizeof stage, "shear gamma %.3f mu_eff %.3f", k * d_gamma,
                            mu.empty() ? NAN : mu.back());
              r.print_progress(stage, (n_steps - k) / std::max(1e-9, r.steps_per_second()));
            }
          if (r.at_check())
            r.write_checkpoint_if_due(*this);
        }
      if (s.step - first_step < n_steps)
        std::printf("simple shear: stopped at gamma = %.4g of %g by Time integration/Maximum number of steps\n",
                    (s.step - first_step) * d_gamma, p.shear.shear_strain);
    }

    void SimpleShear::add_summary(JsonObject &summary, const LoadingRun &r) const
    {
      isotropic->add_summary(summary, r);
      const Parameters &p = r.parameters();
      summary.add("shear_inertial_number", p.shear.inertial_number);
      summary.add("shear_rate", shear_rate(p));
      summary.add("shear_normal_stress", normal_stress(p));
      const auto &gamma = column("shear_strain");
      summary.add("shear_strain_reached", gamma.empty() ? 0.0 : gamma.back());
      summary.add("shear_steps", shearing ? r.state().step - first_step : 0UL);
      // Steady state: the second half of the prescribed strain. The stresses are averaged over
      // every step, μ_eff as the ratio of the mean stresses ⟨τ⟩/⟨σ_n⟩, its error from the spread
      // of the blocks' ratios; φ, z̄, n̄, S over the rows.
      const double sigma0 = r.confining_pressure();
      double       tau = 0, sn = 0, steps = 0;
      std::vector<double> mu_b, tau_b, sn_b;
      for (unsigned int b = 0; b < n_blocks; ++b)
        if (block_steps[b] > 0)
          {
            tau += block_tau[b], sn += block_sigma_n[b], steps += block_steps[b];
            mu_b.push_back(block_tau[b] / block_sigma_n[b]);
            tau_b.push_back(block_tau[b] / block_steps[b] / sigma0);
            sn_b.push_back(block_sigma_n[b] / block_steps[b] / sigma0);
          }
      auto add = [&](const std::string &key, const double m, const std::vector<double> &blocks) {
        const double e = batch_mean_and_error(blocks).second;
        summary.add("shear_steady_" + key, steps > 0 && std::isfinite(m) ? std::optional<double>(m) : std::nullopt);
        summary.add("shear_steady_" + key + "_se", std::isfinite(e) ? std::optional<double>(e) : std::nullopt);
      };
      summary.add("shear_steady_steps", steps);
      add("mu_eff", tau / sn, mu_b);
      add("shear_stress_over_sigma0", tau / steps / sigma0, tau_b);
      add("normal_stress_over_sigma0", sn / steps / sigma0, sn_b);
      std::vector<std::size_t> steady;
      for (std::size_t k = 0; k < gamma.size(); ++k)
        if (gamma[k] >= 0.5 * p.shear.shear_strain)
          steady.push_back(k);
      summary.add("shear_steady_rows", steady.size());
      for (const auto &key : steady_columns())
        {
          const std::string &name = key;
          std::vector<double> v;
          for (const auto k : steady)
            v.push_back(column(name)[k]);
          const auto [m, e] = batch_mean_and_error(v);
          summary.add("shear_steady_" + key, std::isfinite(m) ? std::optional<double>(m) : std::nullopt);
          summary.add("shear_steady_" + key + "_se", std::isfinite(e) ? std::optional<double>(e) : std::nullopt);
        }
    }
  } // namespace

  std::unique_ptr<LoadingProtocol> make_simple_shear(const Parameters &p)
  {
    return std::make_unique<SimpleShear>(p);
  }
} // namespace softpack
