// The loading protocol `biaxial compression` (issue 15 item 3): the geotechnical biaxial test
// between four walls. Stage 1 is the isotropic compression of SPEC §2 to a jammed state at σ₀,
// that protocol itself, run first (the same bits as `isotropic compression`); stage 2 moves the
// top and bottom walls inward at a constant axial strain rate ε̇_yy while the stress servo holds
// σ_xx = σ₀ on the side walls, to an axial strain ε_yy = 1 − H/H₀. The run loop, outputs and
// checkpoints are LoadingRun's; the protocol only decides the two strain rates and what it records.
#include <softpack/app/biaxial_compression.h>
#include <softpack/app/compression_run.h>
#include <softpack/app/loading_protocol.h>
#include <softpack/app/protocol_series.h>
#include <softpack/app/protocol_snapshots.h>
#include <softpack/base/batch_means.h>
#include <softpack/base/parameters.h>
#include <softpack/base/state_archive.h>
#include <softpack/dynamics/integrating_servo.h>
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
    // The columns of biaxial.csv (strains compression positive, stresses the walls' means over
    // the steps since the row before); the rows are also kept (and checkpointed) for the summary.
    std::vector<std::string> biaxial_columns(const bool soft)
    {
      std::vector<std::string> c{"step",           "time",           "axial_strain",      "lateral_strain",
                                 "volumetric_strain", "stress_xx_over_sigma0", "stress_yy_over_sigma0",
                                 "p_over_sigma0",  "q_over_sigma0",  "q_over_p",          "phi",
                                 "z",              "n_rattlers",     "mean_cell_order",   "coaxiality_S",
                                 "kinetic_energy_per_particle", "strain_rate_x"};
      if (soft)
        c.push_back("mean_sphericity");
      return c;
    }

    // The columns whose steady-state means (ε_yy ≥ Axial strain / 2) summary.json reports.
    const std::vector<std::string> &steady_columns()
    {
      static const std::vector<std::string> c{"q_over_p", "stress_xx_over_sigma0", "stress_yy_over_sigma0", "phi", "z",
                                              "mean_cell_order", "coaxiality_S"};
      return c;
    }

    // The side walls' servo (with its integral term, integrating_servo.h) may move them at most
    // this many times the axial rate: a dilating
    // packing widens at |ε̇_xx| = ε̇_yy (1 + sin ψ)/(1 − sin ψ), 3 at a dilatancy angle ψ = 30°,
    // beyond any measured for discs; the cap only keeps a loose packing (K ≈ 0) from racing.
    constexpr double lateral_rate_factor = 3;

    /** The least-squares slope of y against x (NaN with fewer than two distinct x). */
    double slope(const std::vector<double> &x, const std::vector<double> &y)
    {
      double mx = 0, my = 0, sxy = 0, sxx = 0;
      for (std::size_t k = 0; k < x.size(); ++k)
        mx += x[k] / x.size(), my += y[k] / x.size();
      for (std::size_t k = 0; k < x.size(); ++k)
        sxy += (x[k] - mx) * (y[k] - my), sxx += (x[k] - mx) * (x[k] - mx);
      return x.size() >= 2 && sxx > 0 ? sxy / sxx : NAN;
    }

    std::optional<double> finite(const double v) { return std::isfinite(v) ? std::optional<double>(v) : std::nullopt; }

    class BiaxialCompression : public LoadingProtocol
    {
    public:
      explicit BiaxialCompression(const Parameters &p)
        : isotropic(make_isotropic_compression(p))
        , rows(biaxial_columns(p.particles.soft_fraction > 0 &&
                               std::lround(p.particles.soft_fraction * p.particles.n_particles) > 0),
               "biaxial/rows/")
        , snapshot_strains(p.biaxial.snapshot_strains)
      {
        std::sort(snapshot_strains.begin(), snapshot_strains.end());
      }

      void run(LoadingRun &r) override;

      void save(StateArchive &c) const override
      {
        isotropic->save(c);
        c.put_integer("biaxial/stage", loading ? 1 : 0);
        c.put_integer("biaxial/first_step", first_step);
        c.put("biaxial/reference_walls", std::vector<double>{width0, height0});
        c.put("biaxial/row_stress_sums", std::vector<double>{sum_xx, sum_yy, sum_steps});
        c.put("biaxial/learned_lateral_rate", lateral_rate);
        c.put_integer("biaxial/snapshots_written", snapshots_written);
        rows.save(c);
      }

      void load(const StateArchive &c) override
      {
        isotropic->load(c);
        loading = c.has("biaxial/stage") && c.get_integer("biaxial/stage") == 1;
        if (!loading)
          return;
        first_step = c.get_integer("biaxial/first_step");
        const auto &walls = c.get_reals("biaxial/reference_walls");
        width0 = walls.at(0), height0 = walls.at(1);
        const auto &sums = c.get_reals("biaxial/row_stress_sums");
        sum_xx = sums.at(0), sum_yy = sums.at(1), sum_steps = sums.at(2);
        lateral_rate = c.get_real("biaxial/learned_lateral_rate");
        snapshots_written = c.get_integer("biaxial/snapshots_written");
        rows.load(c);
      }

      std::string describe(const LoadingRun &r) const override
      {
        if (!loading)
          return isotropic->describe(r);
        char b[64];
        std::snprintf(b, sizeof b, "biaxial stage, axial strain %.4f", axial_strain(r));
        return b;
      }

      void add_summary(JsonObject &summary, const LoadingRun &r) const override;

    private:
      /** ε̇_yy of the loading stage: I / (D̄ √(ρ/σ₀)). */
      static double axial_rate(const Parameters &p)
      {
        return p.biaxial.inertial_number /
               (p.particles.mean_diameter * std::sqrt(p.particles.density / p.compression.confining_pressure));
      }
      /** ε_yy = 1 − H/H₀ and ε_xx = 1 − W/W₀ from the walls (compression positive). */
      double axial_strain(const LoadingRun &r) const { return 1 - r.solver().walls().height() / height0; }
      double lateral_strain(const LoadingRun &r) const { return 1 - r.solver().walls().width() / width0; }

      /** A row of biaxial.csv now (after measure()); the stresses' sums start again. */
      void add_row(const LoadingRun &r);

      std::unique_ptr<LoadingProtocol> isotropic;
      bool                             loading    = false; // in stage 2
      unsigned long                    first_step = 0;     // the step the loading began at
      double                           width0 = 0, height0 = 0; // the walls' distances then
      // Σ σ_xx, Σ σ_yy of the walls over the steps since the last row, and those steps.
      double                           sum_xx = 0, sum_yy = 0, sum_steps = 0;
      double                           lateral_rate = 0; // the side walls' servo's learned rate
      ProtocolSeries                   rows; // biaxial.csv
      std::vector<double>              snapshot_strains; // ascending
      std::size_t                      snapshots_written = 0;
    };

    void BiaxialCompression::add_row(const LoadingRun &r)
    {
      const Parameters    &p      = r.parameters();
      const PackingSolver &solver = r.solver();
      const RunState      &s      = r.state();
      const double         sigma0 = r.confining_pressure();
      // The rows' stresses are the walls' over the steps since the last row: one step's wall
      // stress fluctuates by tens of percent in a small packing under load.
      const double sxx = sum_steps > 0 ? sum_xx / sum_steps : solver.wall_stress_xx();
      const double syy = sum_steps > 0 ? sum_yy / sum_steps : solver.wall_stress_yy();
      sum_xx = sum_yy = sum_steps = 0;
      const double e_yy = axial_strain(r), e_xx = lateral_strain(r);
      const double pressure = 0.5 * (syy + sxx), deviator = 0.5 * (syy - sxx);
      const auto [n_bar, S] = cell_order_and_coaxiality(r.network(), p.analysis.force_threshold);
      std::vector<double> row{double(s.step),
                              s.time,
                              e_yy,
                              e_xx,
                              1 - (1 - e_xx) * (1 - e_yy), // 1 − A/A₀
                              sxx / sigma0,
                              syy / sigma0,
                              pressure / sigma0,
                              deviator / sigma0,
                              deviator / pressure,
                              r.metrics().phi,
                              r.metrics().z,
                              double(r.metrics().n_rattlers),
                              n_bar,
                              S,
                              r.jamming().kinetic_energy_per_particle,
                              s.rate_x};
      if (rows.columns().size() > row.size()) // Ō of the soft bodies
        {
          const auto measures = solver.soft_measures();
          double     o        = measures && !measures->sphericities.empty() ? 0 : NAN;
          for (const double v : measures ? measures->sphericities : std::vector<double>())
            o += v / measures->sphericities.size();
          row.push_back(o);
        }
      rows.row(row);
    }

    void BiaxialCompression::run(LoadingRun &r)
    {
      const Parameters &p      = r.parameters();
      PackingSolver    &solver = r.solver();
      RunState         &s      = r.state();
      const std::string dir    = r.output_directory();
      if (!loading)
        {
          isotropic->run(r);
          if (!r.jamming().jammed)
            {
              std::printf("biaxial compression: the isotropic stage did not jam within Time integration/Maximum "
                          "number of steps (step %lu): no biaxial loading\n", s.step);
              return;
            }
          loading    = true;
          first_step = s.step;
          width0     = solver.walls().width();
          height0    = solver.walls().height();
          rows.open(dir + "/biaxial.csv", false, 0);
          write_analysed_snapshot(r, "biaxial_eps_0"); // the jammed state the test starts from
          add_row(r);
        }
      else
        rows.open(dir + "/biaxial.csv", true, double(s.step));

      const double sigma0 = r.confining_pressure(), rate_y = axial_rate(p), target = p.biaxial.axial_strain;
      const double interval = p.biaxial.strain_interval;
      // The side walls at σ₀; the top and bottom ones at the prescribed rate.
      IntegratingServo       servo{r.servo(sigma0, lateral_rate_factor * rate_y), lateral_rate};
      const JammingCriterion criterion = r.criterion(sigma0);
      if (!p.output.testing && s.step == first_step)
        std::printf("biaxial stage: axial strain rate %.6g 1/s (I = %g), sigma_xx held at %.6g Pa, to eps_yy = %g\n",
                    rate_y, p.biaxial.inertial_number, sigma0, target);

      double e_yy = axial_strain(r), last_row = rows.column("axial_strain").back();
      while (e_yy < target && s.step < r.last_step())
        {
          const double dt     = r.time_step(); // lowered for deformed soft bodies, never raised
          const double rate_x = servo.strain_rate(solver.wall_stress_xx(), solver.affine_stiffness_xx(), dt);
          lateral_rate = servo.learned_rate;
          r.step(rate_x, rate_y);
          r.check_soft_step();
          sum_xx += solver.wall_stress_xx(), sum_yy += solver.wall_stress_yy(), sum_steps += 1;
          e_yy = axial_strain(r);
          const bool   row_due  = std::floor(e_yy / interval) > std::floor(last_row / interval) || e_yy >= target;
          const bool   snap_due = snapshots_written < snapshot_strains.size() &&
                                e_yy >= snapshot_strains[snapshots_written];
          if (!r.at_check() && !row_due && !snap_due)
            continue;
          r.measure(criterion);
          r.record();
          if (row_due)
            add_row(r), last_row = e_yy;
          for (; snapshots_written < snapshot_strains.size() && e_yy >= snapshot_strains[snapshots_written];
               ++snapshots_written)
            {
              char name[64];
              std::snprintf(name, sizeof name, "biaxial_eps_%.4g", snapshot_strains[snapshots_written]);
              write_analysed_snapshot(r, name);
            }
          if (r.progress_due())
            {
              char        stage[96];
              const auto &qp = rows.column("q_over_p");
              std::snprintf(stage, sizeof stage, "biaxial eps_yy %.4f q/p %.3f", e_yy, qp.back());
              const double steps_left = std::log((1 - target) / (1 - e_yy)) / std::log(1 - rate_y * dt);
              r.print_progress(stage, steps_left / std::max(1e-9, r.steps_per_second()));
            }
          if (r.at_check())
            r.write_checkpoint_if_due(*this);
        }
      if (e_yy < target)
        std::printf("biaxial compression: stopped at eps_yy = %.4g of %g by Time integration/Maximum number of steps\n",
                    e_yy, target);
    }

    void BiaxialCompression::add_summary(JsonObject &summary, const LoadingRun &r) const
    {
      isotropic->add_summary(summary, r);
      const Parameters &p = r.parameters();
      summary.add("biaxial_inertial_number", p.biaxial.inertial_number);
      summary.add("biaxial_axial_strain_rate", axial_rate(p));
      summary.add("biaxial_steps", loading ? r.state().step - first_step : 0UL);
      const auto &e_yy = rows.column("axial_strain");
      const auto &e_v  = rows.column("volumetric_strain");
      const auto &qp   = rows.column("q_over_p");
      summary.add("biaxial_axial_strain_reached", e_yy.empty() ? 0.0 : e_yy.back());
      summary.add("biaxial_rows", rows.size());
      if (rows.size() < 2)
        return; // not loaded: nothing more to say
      // The peak of the mobilised friction sin φ_m = q/p, and the state at the end.
      const std::size_t peak = std::max_element(qp.begin() + 1, qp.end()) - qp.begin();
      summary.add("biaxial_peak_q_over_p", qp[peak]);
      summary.add("biaxial_peak_axial_strain", e_yy[peak]);
      summary.add("biaxial_final_q_over_p", qp.back());
      summary.add("biaxial_final_volumetric_strain", e_v.back());
      // σ_xx over the whole loading stage (the servo's work): the rows' means, each over its steps.
      {
        const auto &sxx = rows.column("stress_xx_over_sigma0");
        const auto [m, e] = batch_mean_and_error(std::vector<double>(sxx.begin() + 1, sxx.end()));
        summary.add("biaxial_mean_stress_xx_over_sigma0", finite(m));
        summary.add("biaxial_mean_stress_xx_over_sigma0_se", finite(e));
      }
      // Dilatancy: the most contracted state (the characteristic state, where ε_v turns) and the
      // rate −dε_v/dε_yy over the steady half, with the dilatancy angle of the plane strain test,
      // sin ψ = −dε_v / (dε_yy − dε_xx) = −s / (2 − s), s = dε_v/dε_yy.
      const std::size_t most = std::max_element(e_v.begin(), e_v.end()) - e_v.begin();
      summary.add("biaxial_max_contraction", e_v[most]);
      summary.add("biaxial_max_contraction_axial_strain", e_yy[most]);
      std::vector<std::size_t> steady;
      for (std::size_t k = 1; k < e_yy.size(); ++k)
        if (e_yy[k] >= 0.5 * p.biaxial.axial_strain)
          steady.push_back(k);
      std::vector<double> x, y;
      for (const auto k : steady)
        x.push_back(e_yy[k]), y.push_back(e_v[k]);
      const double s = slope(x, y);
      summary.add("biaxial_steady_rows", steady.size());
      summary.add("biaxial_steady_dilatancy_rate", finite(-s));
      summary.add("biaxial_steady_sin_dilatancy_angle", finite(-s / (2 - s)));
      for (const auto &key : steady_columns())
        {
          std::vector<double> v;
          for (const auto k : steady)
            v.push_back(rows.column(key)[k]);
          const auto [m, e] = batch_mean_and_error(v);
          summary.add("biaxial_steady_" + key, finite(m));
          summary.add("biaxial_steady_" + key + "_se", finite(e));
        }
    }
  } // namespace

  std::unique_ptr<LoadingProtocol> make_biaxial_compression(const Parameters &p)
  {
    return std::make_unique<BiaxialCompression>(p);
  }
} // namespace softpack
