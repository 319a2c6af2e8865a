// The mixture scene of a compression (κ > 0): hard discs and soft finite-element bodies from a
// random gas, their time step (the hard and the soft limit, mass scaling) and their solver.
#include <softpack/app/compression_run.h>
#include <softpack/base/input_error.h>
#include <softpack/base/parameters.h>
#include <softpack/dynamics/mixture_solver.h>
#include <softpack/dynamics/time_step.h>
#include <softpack/io/json_writer.h>
#include <softpack/material/material_laws.h>
#include <softpack/scene/packing_generator.h>
#include <softpack/scene/periodic_cell.h>
#include <softpack/soft/soft_bodies.h>
#include <softpack/soft/soft_body_template.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace softpack
{
  namespace
  {
    class MixtureScene : public CompressionScene
    {
    public:
      explicit MixtureScene(const Parameters &p)
        : material(material_laws().create(p.soft_material.law, p.soft_material))
        , shape(p.soft_bodies.refinements, p.soft_bodies.degree, p.soft_bodies.boundary_refinements,
                p.soft_bodies.contact_integration == "faces" ? p.soft_bodies.contact_points : 0)
        , soft(shape, material, p.particles.density, p.soft_bodies.selective_integration)
      {
        const bool periodic = p.domain.boundary == DomainParameters::Boundary::periodic;
        generate_random_gas(p.particles, discs, domain, periodic);
        // The soft bodies replace the discs flagged soft, at the same place and size.
        std::vector<int> soft_index(discs.size(), -1);
        double           r_soft_min = INFINITY;
        for (std::size_t i = 0; i < discs.size(); ++i)
          if (discs.soft[i])
            {
              soft_index[i] = soft.add_body(discs.x[i], discs.y[i], discs.radius[i]);
              r_soft_min    = std::min(r_soft_min, discs.radius[i]);
            }

        MixtureSolver::Settings &set = settings;
        set.law.normal_stiffness     = p.contact.normal_modulus;
        set.law.tangential_stiffness = p.contact.stiffness_ratio * p.contact.normal_modulus;
        set.law.friction             = p.contact.friction_coefficient;
        set.law.damping_ratio        = ContactLaw::damping_ratio_from_restitution(p.contact.restitution);
        set.line_stiffness           = p.contact.normal_modulus / p.particles.mean_diameter;
        const double nu              = p.soft_material.poissons_ratio;
        set.soft_contact_modulus     = p.soft_material.youngs_modulus / (1 - nu * nu);
        set.mass_damping             = p.damping.mass_proportional;
        set.internal_damping         = 2 * p.soft_bodies.internal_damping_ratio *
                               std::sqrt(material->shear_modulus() / p.particles.density) / r_soft_min;
        set.skin = p.time_integration.neighbour_skin * p.particles.mean_diameter;
        set.face_contacts = p.soft_bodies.contact_integration == "faces";

        // Time step: the smaller of the hard limit (disc contacts) and the soft limit (the body's
        // highest mode with the stiffest node penalty on its lightest boundary node).
        double m_hard = INFINITY;
        for (std::size_t i = 0; i < discs.size(); ++i)
          if (!discs.soft[i])
            m_hard = std::min(m_hard, discs.mass[i]);
        hard_estimate = estimate_time_step(std::isfinite(m_hard) ? m_hard : discs.mass[0], set.law.normal_stiffness,
                                           set.law.tangential_stiffness, set.law.damping_ratio,
                                           p.time_integration.safety_factor);
        SoftBodies probe(shape, material, p.particles.density, p.soft_bodies.selective_integration);
        probe.add_body(0, 0, r_soft_min);
        // With the penalty at the face points, its consistent matrix does not lump to the nodes:
        // the bound of max_frequency with the penalty on the whole boundary instead.
        double omega2_node = 0;
        for (std::size_t kb = 0; kb < shape.boundary_nodes.size(); ++kb)
          omega2_node = std::max(omega2_node, set.line_stiffness * r_soft_min * shape.boundary_tributary_length[kb] /
                                                probe.mass[shape.boundary_nodes[kb]]);
        const double omega_soft = set.face_contacts ?
                                    probe.max_frequency(r_soft_min, set.line_stiffness) :
                                    std::sqrt(std::pow(probe.max_frequency(r_soft_min), 2) + omega2_node);
        const double dt_soft_natural = p.soft_bodies.safety_factor * 2 / omega_soft;

        // Mass scaling: heavier soft nodes, a √s longer soft limit; the internal damping keeps its ratio.
        mass_scaling = p.soft_bodies.mass_scaling > 0 ? p.soft_bodies.mass_scaling :
                                                        std::max(1.0, std::pow(hard_estimate.step / dt_soft_natural, 2));
        for (double &m : soft.mass)
          m *= mass_scaling;
        set.internal_damping /= std::sqrt(mass_scaling);
        dt_soft            = dt_soft_natural * std::sqrt(mass_scaling);
        set.time_step      = std::min(hard_estimate.step, dt_soft);
        // What the run's check of the deformed bodies needs (soft_step_limit()), masses scaled.
        // Its factor: the start's Safety factor covers a deformation not yet known; a measured
        // ω_max needs room only for the contact damping (ζ = 0.22 at e = 0.5 moves the limit to
        // 0.81 · 2/ω), its drift between two checks (≤ 3 % per 1000 steps in the μ = 10 packing)
        // and the short power iteration (~1 %): 0.7, or the user's factor if that is larger.
        set.soft_safety_factor  = p.soft_bodies.step_check_interval > 0 ? std::max(0.7, p.soft_bodies.safety_factor) : 0;
        set.soft_penalty_omega2 = set.face_contacts ? 0 : omega2_node / mass_scaling;
        set.soft_wall_stiffness = set.face_contacts ? set.line_stiffness : 0;
        critical_time_step = std::min(hard_estimate.critical, 2 / omega_soft * std::sqrt(mass_scaling));
        sigma0             = p.compression.confining_pressure;

        mixture = std::make_unique<MixtureSolver>(discs, soft, soft_index, domain, set);
        if (periodic)
          {
            // The gas was placed in this square as a periodic one.
            cell = PeriodicCell::rectangle(domain);
            check_periodic_cell_size(discs, p, "bodies");
            mixture->set_periodic_cell(cell);
          }
      }

      PackingSolver &solver() override { return *mixture; }

      void start() override { mixture->initialise(); }

      std::string banner(const std::string &prm_file) const override
      {
        std::ostringstream s;
        s << "softpack run " << prm_file << ": " << discs.size() << " bodies (" << soft.n_bodies() << " soft, "
          << shape.n_nodes() << " nodes each)" << (mixture->periodic_cell() ? " in a periodic cell" : "") << ", mu = " << settings.law.friction << ", sigma0 = " << sigma0
          << " Pa, dt = " << settings.time_step << " s (hard limit " << hard_estimate.step << " s, soft limit "
          << dt_soft << " s)";
        return s.str();
      }

      void add_details(JsonObject &summary) const override
      {
        summary.add("time_step_hard", hard_estimate.step);
        summary.add("time_step_soft", dt_soft);
        summary.add("soft_nodes_per_body", shape.n_nodes());
        summary.add("soft_mass_scaling", mass_scaling);
        summary.add("internal_damping", settings.internal_damping);
        if (settings.face_contacts) // the default's summary keeps its keys
          summary.add("contact_integration", "faces " + std::to_string(shape.contact_faces.n_points) + " points");
      }

    private:
      DiscSystem                     discs;
      Domain                         domain;
      PeriodicCell                   cell;
      const std::shared_ptr<const MaterialLaw> material;
      const SoftBodyTemplate         shape;
      SoftBodies                     soft;
      MixtureSolver::Settings        settings;
      TimeStepEstimate               hard_estimate;
      double                         mass_scaling = 1, dt_soft = 0, sigma0 = 0;
      std::unique_ptr<MixtureSolver> mixture;
    };
  } // namespace

  std::unique_ptr<CompressionScene> make_mixture_scene(const Parameters &p)
  {
    return std::make_unique<MixtureScene>(p);
  }
} // namespace softpack
