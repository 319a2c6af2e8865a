// The hard-disc scene of a compression: rigid discs from a random gas or a saved state
// (Compression/Initial state), between walls or in a periodic cell (Domain/Boundary), and their
// DEM solver.
#include <softpack/app/compression_run.h>
#include <softpack/base/input_error.h>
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
          generate_random_gas(p.particles, discs, domain, p.domain.boundary == DomainParameters::Boundary::periodic);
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

        law = hookean_contact_law(p.contact); // the walls' penalty
        estimate = hard_disc_time_step(p.particles, discs.mass, law, p.time_integration.safety_factor);
        critical_time_step = estimate.critical;
        safety             = p.time_integration.safety_factor;
        sigma0             = p.compression.confining_pressure;
        dem = std::make_unique<DemSolver>(discs, domain, law, p.damping.mass_proportional, estimate.step,
                                          p.time_integration.neighbour_skin * p.particles.mean_diameter);
        // The disc–disc law by name (Contact/Contact law); `law` stays the walls' penalty.
        dem->set_disc_contact_law(contact_laws().create(p.contact.law, p.contact));

        const bool periodic = p.domain.boundary == DomainParameters::Boundary::periodic;
        if (!p.compression.initial_state.empty() && saved.cell.has_value() != periodic)
          throw InputError("the entry 'Domain/Boundary' = " + std::string(periodic ? "periodic" : "walls") +
                           " with 'Compression/Initial state' = '" + p.compression.initial_state + "', a " +
                           (saved.cell ? "periodic" : "walled") + " snapshot: allowed here: Boundary = " +
                           (saved.cell ? "periodic" : "walls"));
        if (periodic)
          {
            // A random gas starts in the square it was placed in, periodic already; a saved state
            // in its own cell.
            cell = saved.cell ? *saved.cell : PeriodicCell::rectangle(domain);
            check_periodic_cell_size(discs, p, "discs");
            dem->set_periodic_cell(cell);
          }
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
        s << "softpack run " << prm_file << ": " << discs.size() << " discs"
          << (dem->periodic_cell() ? " in a periodic cell" : "") << ", mu = " << law.friction
          << ", sigma0 = " << sigma0 << " Pa, dt = " << estimate.step << " s (" << safety << " of the critical "
          << estimate.critical << " s)";
        return s.str();
      }

      void add_details(JsonObject &) const override {}

    private:
      DiscSystem                 discs;
      Domain                     domain;
      PeriodicCell               cell;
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
