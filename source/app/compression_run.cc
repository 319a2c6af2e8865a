// The loading protocol of SPEC §2, `isotropic compression`, the built-in one of the extension
// point app/loading_protocol.h: affine compression under the stress servo to a jammed state at
// σ₀, with a loose stage and FIRE as options. It is assembled from the pieces of LoadingRun
// (stepping, servo, checks, records, checkpoints); the scene (hard discs or a mixture) only hands
// the run a PackingSolver, and the run writes the outputs (SPEC §8).
#include <softpack/app/compression_run.h>
#include <softpack/app/jamming_eta.h>
#include <softpack/app/loading_protocol.h>
#include <softpack/base/input_error.h>
#include <softpack/base/parameters.h>
#include <softpack/dynamics/fire_relaxation.h>
#include <softpack/dynamics/packing_solver.h>
#include <softpack/io/json_writer.h>
#include <softpack/scene/disc_system.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <tuple>

namespace softpack
{
  namespace
  {
    /**
     * SPEC §2: the servo at σ₀ with the largest strain rate ε̇₀ (after a loose stage at its own
     * rate, if Compression/Loose strain rate > 0) until the jamming criterion holds at a check,
     * with FIRE once σ₀ is held if Compression/Relaxation = FIRE. With Wall control = fixed the
     * walls stand still for Maximum number of steps.
     */
    class IsotropicCompression : public LoadingProtocol
    {
    public:
      void run(LoadingRun &r) override;
      void save(StateArchive &c) const override { fire.save(c); }
      void load(const StateArchive &c) override { fire.load(c); }
      std::string describe(const LoadingRun &r) const override
      {
        return r.state().loose ? "loose stage" : r.state().relaxing ? "FIRE relaxation" : "loaded stage";
      }
      void add_summary(JsonObject &summary, const LoadingRun &r) const override;

    private:
      FireRelaxation fire;
    };

    void IsotropicCompression::run(LoadingRun &r)
    {
      const Parameters &p              = r.parameters();
      PackingSolver    &solver         = r.solver();
      RunState         &s              = r.state();
      const bool        stress_control = r.stress_control();
      if (!r.resumed_from())
        s.loose = stress_control && p.compression.loose_strain_rate > 0;

      const double      sigma0 = p.compression.confining_pressure;
      const StressServo servo  = r.servo(sigma0, p.compression.max_strain_rate);
      // While the packing is loose (few bodies bear load), the same servo at the loose strain rate;
      // the stage ends once, for good, at a check.
      const double      loose_rate  = p.compression.loose_strain_rate;
      const StressServo loose_servo = r.servo(sigma0, loose_rate > 0 ? loose_rate : p.compression.max_strain_rate);
      const bool        use_fire    = p.compression.relaxation == CompressionParameters::Relaxation::fire;
      const JammingCriterion criterion    = r.criterion(sigma0);
      const std::size_t      n_bodies_all = solver.bodies().size();
      const unsigned long    first_step   = r.first_step();
      const unsigned long    last_step    = r.last_step();

      // A gas at rest at the start: its contact-free compression in one go, to a few steps before
      // the first contact (gas_compression.h).
      if (stress_control)
        r.skip_contact_free_stage(s.loose ? loose_servo : servo, !s.loose);

      JammingEta eta(p.particles.soft_fraction, p.contact.friction_coefficient, r.metrics().phi);
      while (s.step < last_step)
        {
          double rate_x = s.rate_x, rate_y = s.rate_y;
          if (stress_control)
            {
              std::tie(rate_x, rate_y) = r.servo_rates(s.loose ? loose_servo : servo);
              if (!s.loose) // the inertial number reported is that of the loaded packing
                s.max_rate = std::max({s.max_rate, std::abs(rate_x), std::abs(rate_y)});
            }
          r.step(rate_x, rate_y);
          r.check_soft_step();
          if (s.relaxing)
            fire.steer(solver);
          if (!r.at_check())
            continue;

          const JammingCriterion::State jam = r.measure(criterion);
          r.record();
          if (r.progress_due())
            {
              const double pressure = r.wall_pressure() / sigma0;
              const char  *stage    = !stress_control ? "fixed walls" : s.loose ? "loose" : s.relaxing ? "FIRE" : "loaded";
              const double steps_per_second = r.steps_per_second();
              r.print_progress(stage, eta.seconds({stress_control, s.loose, pressure, r.metrics().phi,
                                                   loose_servo.max_strain_rate, servo.max_strain_rate, r.time_step(),
                                                   steps_per_second, last_step - s.step, r.elapsed_seconds(),
                                                   jam.kinetic_energy_per_particle, jam.kinetic_energy_threshold}));
            }
          if (s.loose && double(n_bodies_all - r.metrics().n_rattlers) >= p.compression.loose_load_bearing * n_bodies_all)
            {
              // A gas of stiff bodies with a velocity-independent restitution compressed at the rate
              // ε̇ is the gas compressed at ε̇₀ seen in a time ε̇/ε̇₀ faster: the same configurations,
              // velocities ε̇/ε̇₀ larger. Scaling the velocities by ε̇₀/ε̇ is meant to hand the loaded
              // stage the state the slow compression would have reached; measured, it does not
              // quite (z̄ 0.02 lower; doc/theory.md, doc/validation.md), so the stage is off by default.
              solver.steer_velocities(servo.max_strain_rate / loose_servo.max_strain_rate, 0);
              s.loose       = false;
              s.loose_steps = s.step - first_step;
            }
          if (stress_control && use_fire && !s.relaxing && jam.stress_reached)
            s.relaxing = true; // σ₀ is held: FIRE from here on
          if (stress_control && jam.jammed)
            {
              // Under FIRE, a zeroed velocity field says nothing of rest: the criterion must hold
              // again after a check interval of unsteered dynamics.
              if (!s.relaxing || fire.paused)
                break;
              fire.paused = true;
            }
          else if (s.relaxing)
            fire.paused = false;
          r.write_checkpoint_if_due(*this);
        }
    }

    void IsotropicCompression::add_summary(JsonObject &summary, const LoadingRun &r) const
    {
      const Parameters &p = r.parameters();
      const RunState   &s = r.state();
      summary.add("loose_strain_rate", p.compression.loose_strain_rate);
      summary.add("loose_stage_steps", s.loose ? s.step - r.first_step() : s.loose_steps);
      summary.add("relaxation", p.compression.relaxation == CompressionParameters::Relaxation::fire ? "FIRE" : "dynamics");
      summary.add("fire_velocity_stops", fire.n_stops());
    }
  } // namespace

  std::unique_ptr<LoadingProtocol> make_isotropic_compression(const Parameters &)
  {
    return std::make_unique<IsotropicCompression>();
  }

  int run_compression(const Parameters &p, const std::string &prm_text, const std::string &prm_file)
  {
    return run_loading(p, prm_text, prm_file);
  }

  void check_periodic_cell_size(const DiscSystem &discs, const Parameters &p, const std::string &bodies)
  {
    const double d_max = 2 * *std::max_element(discs.radius.begin(), discs.radius.end());
    const double skin  = p.time_integration.neighbour_skin * p.particles.mean_diameter;
    const double side  = std::sqrt(discs.total_area());
    const double need  = 2 * (d_max + skin);
    if (side < need)
      {
        std::ostringstream s;
        s << "the entry 'Particles/Number of particles' = " << discs.size()
          << " is too few for 'Domain/Boundary' = periodic: the cell these " << bodies << " fill at phi = 1 is "
          << side << " m wide, less than two largest diameters plus two skins (" << need
          << " m); allowed: about " << std::ceil(discs.size() * need * need / (side * side)) << " particles or more";
        throw InputError(s.str());
      }
  }
} // namespace softpack
