// The hard-disc scene of a compression: rigid discs from a random gas or a saved state
// (Compression/Initial state), and their DEM solver.
#include <softpack/app/compression_run.h>
#include <softpack/base/parameters.h>
#include <softpack/contact/contact_law.h>
#include <softpack/contact/contact_laws.h>
#include <softpack/dynamics/dem_solver.h>
#include <softpack/dynamics/time_step.h>
#include <softpack/io/json_writer.h>
#include <softpack/io/snapshot.h>
#include <softpack/scene/packing_generator.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace softpack
{
  namespace
  {
    class HardDiscScene : public CompressionScene
    {
    public:
      explicit HardDiscScene(const Parameters &p)
      {
        if (p.compression.initial_state.empty())
          generate_random_gas(p.particles, discs, domain);
        else
          {
            saved  = read_snapshot(p.compression.initial_state);
            discs  = saved.discs;
            domain = saved.domain;
            for (std::size_t i = 0; i < discs.size(); ++i)
              discs.set_disc(i, discs.radius[i], p.particles.density);
            first_time = saved.time;
            first_step = saved.step;
          }

        law.normal_stiffness     = p.contact.normal_modulus;
        law.tangential_stiffness = p.contact.stiffness_ratio * p.contact.normal_modulus;
        law.friction             = p.contact.friction_coefficient;
        law.damping_ratio        = ContactLaw::damping_ratio_from_restitution(p.contact.restitution);

        const double d_min = p.particles.mean_diameter * (1 - p.particles.diameter_spread);
        const double m_min = std::min(p.particles.density * M_PI * d_min * d_min / 4,
                                      *std::min_element(discs.mass.begin(), discs.mass.end()));
        estimate = estimate_time_step(m_min, law.normal_stiffness, law.tangential_stiffness, law.damping_ratio,
                                      p.time_integration.safety_factor);
        critical_time_step = estimate.critical;
        safety             = p.time_integration.safety_factor;
        sigma0             = p.compression.confining_pressure;
        dem = std::make_unique<DemSolver>(discs, domain, law, p.damping.mass_proportional, estimate.step,
                                          p.time_integration.neighbour_skin * p.particles.mean_diameter);
        // The disc–disc law by name (Contact/Contact law); `law` stays the walls' penalty.
        dem->set_disc_contact_law(contact_laws().create(p.contact.law, p.contact));
      }

      PackingSolver &solver() override { return *dem; }

      void start() override
      {
        if (saved.history.empty())
          dem->initialise();
        else
          dem->initialise(saved.history_first, saved.history_second, saved.history);
      }

      std::string banner(const std::string &prm_file) const override
      {
        std::ostringstream s;
        s << "softpack run " << prm_file << ": " << discs.size() << " discs, mu = " << law.friction
          << ", sigma0 = " << sigma0 << " Pa, dt = " << estimate.step << " s (" << safety << " of the critical "
          << estimate.critical << " s)";
        return s.str();
      }

      void add_details(JsonObject &) const override {}

    private:
      DiscSystem                 discs;
      Domain                     domain;
      Snapshot                   saved;
      ContactLaw                 law;
      TimeStepEstimate           estimate;
      double                     safety = 0, sigma0 = 0;
      std::unique_ptr<DemSolver> dem;
    };
  } // namespace

  std::unique_ptr<CompressionScene> make_hard_disc_scene(const Parameters &p)
  {
    return std::make_unique<HardDiscScene>(p);
  }
} // namespace softpack
