#include <softpack/app/loading_protocol.h>
#include <softpack/base/input_error.h>
#include <softpack/base/output_directory.h>
#include <softpack/base/parameters.h>
#include <softpack/contact/contact_laws.h>
#include <softpack/material/material_laws.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

namespace softpack
{
  using dealii::ParameterHandler;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::Selection;

  namespace
  {
    constexpr double max_double = std::numeric_limits<double>::max();

    // The long deal.II exception text reduced to its "Additional information" in one line.
    std::string short_message(const std::string &what)
    {
      std::string text      = what;
      const auto  info      = text.find("Additional information:");
      if (info != std::string::npos)
        text = text.substr(info + std::string("Additional information:").size());
      const auto trace = text.find("Stacktrace:");
      if (trace != std::string::npos)
        text = text.substr(0, trace);
      text = std::regex_replace(text, std::regex("[\\s]+"), " ");
      text = std::regex_replace(text, std::regex("^ | $"), "");
      text = std::regex_replace(text, std::regex("1\\.79769e\\+308"), "inf");
      text = std::regex_replace(text, std::regex("MAX_DOUBLE"), "inf");
      return text;
    }

    void require_positive(const double       value,
                          const std::string &entry,
                          const std::string &file)
    {
      if (!(value > 0.))
        {
          std::ostringstream s;
          s << file << ": the entry '" << entry << "' = " << value
            << " is out of range: it must be > 0";
          throw InputError(s.str());
        }
    }
  } // namespace

  void ParticleParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Particles");
    prm.declare_entry("Number of particles", "1000", Integer(1, 10000000),
                      "Number of particles N_p.");
    prm.declare_entry("Soft fraction", "0.0", Double(0, 1),
                      "Number fraction κ of soft particles, in [0, 1].");
    prm.declare_entry("Mean diameter", "0.005", Double(0, max_double),
                      "Mean diameter D̄ [m] (> 0).");
    prm.declare_entry("Diameter spread", "0.33", Double(0, 0.99),
                      "Diameters are uniform in [D̄(1-s), D̄(1+s)]; s in [0, 0.99].");
    prm.declare_entry("Density", "2500", Double(0, max_double),
                      "Particle density ρ [kg/m³] (> 0); masses are per unit thickness, ρ·area.");
    prm.declare_entry("Seed", "1", Integer(0),
                      "Seed of the random generator (placement, sizes, which are soft).");
    prm.declare_entry("Initial packing fraction", "0.35", Double(0.01, 0.5),
                      "Packing fraction of the random gas the compression starts from "
                      "(random sequential addition, in [0.01, 0.5]).");
    prm.declare_entry("Numbering", "generation", Selection("generation|spatial"),
                      "How the bodies of the gas are numbered. generation: in the order their sizes are "
                      "drawn (random in space); spatial: by the x of their centre, after the same draw "
                      "(the same gas, soft flags and all). The physics is the same; the bits are not (sums "
                      "run in another order). Under MPI the domain is cut in x, so a rank then holds whole "
                      "chunks of bodies and sends their partial sums rather than their terms: 11x fewer "
                      "bytes per step on 2 ranks at N = 5000 (doc/performance.md).");
    prm.leave_subsection();
  }

  void DomainParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Domain");
    prm.declare_entry("Boundary", "walls", Selection("walls|periodic"),
                      "walls: four rigid frictionless walls around a square (the paper's scene), moved by "
                      "the stress servo. periodic: no walls, a periodic cell (edge vectors and origin, "
                      "SPEC §9) that the servo scales; contacts by the minimum image, the stress from the "
                      "contacts (Love–Weber over the cell area), the cell stored in final.h5 and "
                      "checkpoints, and its network analysed as periodic (no wall cells). Hard discs and "
                      "mixtures (a soft body straddling a face is kept whole, wrapped by its centroid); "
                      "Scene = isotropic compression (Loading protocol = isotropic compression or simple shear); the cell must stay "
                      "wider than twice (largest diameter + Neighbour skin), so it needs enough particles "
                      "(about a dozen at the defaults; fewer are refused at the start).");
    prm.leave_subsection();
  }

  void DomainParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Domain");
    boundary = prm.get("Boundary") == "periodic" ? Boundary::periodic : Boundary::walls;
    prm.leave_subsection();
  }

  void ParticleParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Particles");
    n_particles      = prm.get_integer("Number of particles");
    soft_fraction    = prm.get_double("Soft fraction");
    mean_diameter    = prm.get_double("Mean diameter");
    diameter_spread  = prm.get_double("Diameter spread");
    density          = prm.get_double("Density");
    seed             = prm.get_integer("Seed");
    initial_fraction = prm.get_double("Initial packing fraction");
    spatial_numbering = prm.get("Numbering") == "spatial";
    prm.leave_subsection();
  }

  void ContactParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Contact");
    prm.declare_entry("Contact law", "Hookean", dealii::Patterns::Anything(),
                      "The disc–disc contact law, by name; one of: " + contact_laws().list() +
                        ". Hookean: f_n = k_n δ, a tangential spring k_t; Hertz-Mindlin: f_n = (4/3) E* "
                        "√(δ/R*) δ with E* = the Normal contact modulus and R* = r_i r_j/(r_i + r_j), the "
                        "tangential stiffness (k_t/k_n) ∂f_n/∂δ, hard discs only (Soft fraction = 0). "
                        "Walls stay a linear penalty k_n δ. doc/extending-contact-laws.md adds a law.");
    prm.declare_entry("Friction coefficient", "0.1", Double(0, max_double),
                      "Coulomb friction coefficient μ between particles (walls are frictionless), >= 0.");
    prm.declare_entry("Normal contact modulus", "1e10", Double(0, max_double),
                      "Penalty modulus k_n [Pa]: normal force per unit thickness per unit overlap (> 0).");
    prm.declare_entry("Stiffness ratio", "0.9", Double(0, 10),
                      "Tangential to normal stiffness ratio k_t/k_n, in [0, 10].");
    prm.declare_entry("Restitution coefficient", "0.5", Double(0.14, 1),
                      "Normal restitution coefficient e_n of a binary collision, in [0.14, 1]; sets the "
                      "viscous normal contact damping (1 = none). The dashpot never pulls, which "
                      "bounds e_n from below at about 0.135.");
    prm.leave_subsection();
  }

  void ContactParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Contact");
    law                  = prm.get("Contact law");
    friction_coefficient = prm.get_double("Friction coefficient");
    normal_modulus       = prm.get_double("Normal contact modulus");
    stiffness_ratio      = prm.get_double("Stiffness ratio");
    restitution          = prm.get_double("Restitution coefficient");
    prm.leave_subsection();
  }

  void SoftMaterialParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Soft material");
    prm.declare_entry("Material law", "neo-Hookean", dealii::Patterns::Anything(),
                      "The soft bodies' hyperelastic law, by name; one of: " + material_laws().list() +
                        ". neo-Hookean: S = (λ ln J − G) C⁻¹ + G I (batched SIMD kernel); Saint "
                        "Venant-Kirchhoff: S = λ tr E I + 2 G E (generic path; softens in strong "
                        "compression). λ, G from E and ν. The implicit solver takes neo-Hookean only. "
                        "doc/extending-material-laws.md adds a law.");
    prm.declare_entry("Young's modulus", "5e6", Double(0, max_double),
                      "Young's modulus E of the soft particles [Pa] (> 0).");
    prm.declare_entry("Poisson's ratio", "0.495", Double(-0.99, 0.4999),
                      "Poisson's ratio ν of the soft particles, in [-0.99, 0.4999].");
    prm.leave_subsection();
  }

  void SoftMaterialParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Soft material");
    law            = prm.get("Material law");
    youngs_modulus = prm.get_double("Young's modulus");
    poissons_ratio = prm.get_double("Poisson's ratio");
    prm.leave_subsection();
  }

  void SoftBodyParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Soft bodies");
    prm.declare_entry("Refinements", "2", Integer(0, 5),
                      "Global refinements of deal.II's 5-cell disc mesh (0: 5 cells, 1: 20, 2: 80, ...).");
    prm.declare_entry("Element degree", "2", Integer(1, 4),
                      "Degree of the FE_Q elements and of the mapping of the curved boundary "
                      "(2: 89 nodes at 1 refinement, 337 at 2).");
    prm.declare_entry("Boundary refinements", "0", Integer(0, 5),
                      "Further cuts of the cells on the boundary, along the boundary only (anisotropic "
                      "refinement after the global ones): each doubles the boundary faces and leaves the "
                      "interior coarse; the nodes where a cut cell meets an uncut one hang (interpolated "
                      "from the coarse face). 0: a uniform mesh. doc/validation.md charts the choices.");
    prm.declare_entry("Safety factor", "0.5", Double(0, 10),
                      "Soft-body time step over 2/ω_max (stable below 1; larger values are accepted to "
                      "show what happens) (ω_max by power iteration on the template, "
                      "wall penalty included), in (0, 10].");
    prm.declare_entry("Step check interval", "1000", Integer(0),
                      "In packings: steps between two checks of the soft step in the bodies' deformed state "
                      "(ω_max of every body by 40 power iterations at its current shape, penalty included, "
                      "about 80 evaluations of the internal forces); where Safety factor × 2/ω_max is below "
                      "the step, the step is lowered to it for the rest of the run (never raised) and the run "
                      "says so. A body squeezed at its contacts stiffens: its ω_max can double the undeformed "
                      "one the step was set from (doc/theory.md). 0: no check (the step of the start throughout).");
    prm.declare_entry("Integration", "selective reduced", Selection("selective reduced|full"),
                      "selective reduced: the volumetric energy λ/2 (ln J)² with the reduced Gauss rule "
                      "(no locking at ν → 0.5); full: everything with the full rule (locks, kept to show it).");
    prm.declare_entry("Solver", "explicit", Selection("explicit|implicit"),
                      "explicit: damped velocity Verlet to rest at each load step; implicit: Newton's method "
                      "on the same discrete equilibrium (consistent tangent, UMFPACK), the accuracy reference "
                      "(Scene = single grain only).");
    prm.declare_entry("Internal damping ratio", "0.5", Double(0, 10),
                      "In packings: damping ratio ζ, at the lowest shear mode ω₁ = √(G/ρ)/R of the smallest "
                      "soft body, of a force −α_int m (v − v_rigid) on every node (α_int = 2ζω₁; v_rigid the "
                      "body's rigid motion): it damps the deformation modes, all at the rate α_int/2, and "
                      "not the motion of the body as a whole. In [0, 10].");
    prm.declare_entry("Mass scaling", "1", Double(0, 1e6),
                      "In packings: factor s on the masses of the soft bodies' nodes, which lifts their "
                      "explicit step limit by √s (a quasi-static compression does not need their true "
                      "inertia; the inertial number reported tells). 1: physical masses; 0: the smallest s "
                      "that lifts the soft limit to the hard-disc one (1 if it is already above). The "
                      "internal damping keeps its ratio. 0 or [1, 1e6]; doc/performance.md charts its effect.");
    prm.declare_entry("Contact integration", "nodes", Selection("nodes|faces"),
                      "In packings, where the soft penalties act. nodes: soft–wall at the boundary nodes "
                      "(penalty per tributary length), soft–disc at 8 midpoint-rule points per straight "
                      "segment between boundary nodes, soft–soft each body's nodes against the other's "
                      "segments; faces: at Contact quadrature points Gauss points on each curved boundary "
                      "face, the force spread to the face's nodes by the shape functions (the consistent "
                      "load), soft–soft against the other body's curved faces (reaction at the closest "
                      "point, both ways at half the penalty), smooth as the boundary slides past a corner, a "
                      "disc or another body. The single grain's walls are along the "
                      "faces either way: nodes keeps its own rule (degree + 2 points, current length), faces "
                      "takes these points and the reference length, both solvers.");
    prm.declare_entry("Contact quadrature points", "8", Integer(1, 12),
                      "With Contact integration = faces: Gauss points per boundary face, at least Element "
                      "degree + 1 (fewer leave a mode of a face's nodes the penalty does not see) and at "
                      "most 12. 8: a disc pressed 0.02 R into the packing template's 16-face body varies "
                      "by 4 % as it slides round (4 points: 20 %; the node law: 7 %, and 23 % low), "
                      "tests/dem/face_contacts.");
    prm.leave_subsection();
  }

  void SoftBodyParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Soft bodies");
    refinements   = prm.get_integer("Refinements");
    degree        = prm.get_integer("Element degree");
    boundary_refinements = prm.get_integer("Boundary refinements");
    safety_factor = prm.get_double("Safety factor");
    step_check_interval = prm.get_integer("Step check interval");
    selective_integration = prm.get("Integration") == "selective reduced";
    solver                = prm.get("Solver");
    internal_damping_ratio = prm.get_double("Internal damping ratio");
    mass_scaling           = prm.get_double("Mass scaling");
    contact_integration    = prm.get("Contact integration");
    contact_points         = prm.get_integer("Contact quadrature points");
    prm.leave_subsection();
  }

  void SingleGrainParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Single grain");
    prm.declare_entry("Walls", "four walls", Selection("four walls|two plates"),
                      "four walls: the square box shrinks isotropically, writes single_grain.csv; two plates: "
                      "only a bottom and a top plate approach each other (no side walls), writes "
                      "two_plates.csv with Johnson's line-contact force beside the computed one.");
    prm.declare_entry("Final pressure over E", "1.0", Double(0, 10),
                      "The wall pressure P/E the compression ends at, in (0, 10]. With two plates: the "
                      "nominal plate stress F/(D E), F the plate force per unit length, D the diameter.");
    prm.declare_entry("Number of load steps", "40", Integer(1, 100000),
                      "Equilibrium states between first contact and the final pressure.");
    prm.declare_entry("Relaxation damping", "0.5", Double(0, 10),
                      "Damping ratio of the lowest shear mode of the grain, given to the "
                      "mass-proportional damping that brings each load step to rest.");
    prm.declare_entry("Equilibrium tolerance", "1e-3", Double(0, 0.1),
                      "A load step is in equilibrium when |P/P_target - 1| and the kinetic energy over "
                      "P·A are below this.");
    prm.leave_subsection();
  }

  void SingleGrainParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Single grain");
    walls                 = prm.get("Walls");
    final_pressure_over_e = prm.get_double("Final pressure over E");
    n_load_steps          = prm.get_integer("Number of load steps");
    relaxation_damping    = prm.get_double("Relaxation damping");
    equilibrium_tolerance = prm.get_double("Equilibrium tolerance");
    prm.leave_subsection();
  }

  void DampingParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Damping");
    prm.declare_entry("Mass-proportional damping", "0.7", Double(0, max_double),
                      "Rayleigh α [1/s]: a force -α m v on every body, >= 0.");
    prm.declare_entry("Stiffness-proportional damping", "0.001", Double(0, max_double),
                      "Rayleigh β [s] of the soft bodies' internal forces, >= 0 "
                      "(hard discs are damped at their contacts instead: see Contact/Restitution coefficient).");
    prm.leave_subsection();
  }

  void DampingParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Damping");
    mass_proportional      = prm.get_double("Mass-proportional damping");
    stiffness_proportional = prm.get_double("Stiffness-proportional damping");
    prm.leave_subsection();
  }

  void CompressionParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Compression");
    prm.declare_entry("Loading protocol", "isotropic compression", dealii::Patterns::Anything(),
                      "What the walls do to the packing (Scene = isotropic compression), by name; one of: " +
                        loading_protocols().list() +
                        ". isotropic compression: SPEC §2, the servo at the Confining pressure until jammed, "
                        "with the entries below. doc/extending-loading-protocols.md adds a protocol.");
    prm.declare_entry("Wall control", "stress", Selection("stress|fixed"),
                      "stress: shrink the domain affinely, then hold the walls at the confining pressure "
                      "until jammed; fixed: walls stay where they are for Maximum number of steps.");
    prm.declare_entry("Confining pressure", "1e6", Double(0, max_double),
                      "Confining pressure σ₀ [Pa] (> 0).");
    prm.declare_entry("Maximum strain rate", "5", Double(0, max_double),
                      "Largest compression rate ε̇₀ [1/s] (> 0); the inertial number is I = ε̇ D̄ √(ρ/σ₀).");
    prm.declare_entry("Servo gain", "0.05", Double(0, 1),
                      "Fraction of the wall-stress error the servo corrects per step, through the "
                      "packing's affine stiffness; in (0, 1].");
    prm.declare_entry("Stress tolerance", "0.01", Double(0, 1),
                      "Jammed only when both principal stresses are within this relative tolerance of σ₀.");
    prm.declare_entry("Kinetic energy factor", "1e-6", Double(0, max_double),
                      "Jammed only when the kinetic energy per particle is below this factor times k_n δ̄².");
    prm.declare_entry("Rattlers in kinetic energy", "exclude", Selection("exclude|include"),
                      "exclude: the kinetic-energy criterion averages over the non-rattlers only "
                      "(rattlers are caged, barely damped, and hold most of what is left); include: over all.");
    prm.declare_entry("Check interval", "100", Integer(1),
                      "Steps between two evaluations of the jamming criterion.");
    prm.declare_entry("Initial state", "", dealii::Patterns::Anything(),
                      "Empty: start from a random gas; otherwise a snapshot (final.h5) to start from.");
    prm.declare_entry("Skip contact-free stage", "true", dealii::Patterns::Bool(),
                      "true: while nothing touches and nothing moves (a gas at rest), the affine "
                      "compression at the largest strain rate is a scaling of the body centres and the "
                      "walls; it is taken in one go to a few steps before the first contact (doc/theory.md, "
                      "\"Skipping the contact-free stage\"). false: step by step, as before.");
    prm.declare_entry("Loose strain rate", "0", Double(0, max_double),
                      "Compression rate [1/s] while the packing is loose: from the start to the first check at "
                      "which Loose load-bearing fraction of the bodies are no rattlers; then Maximum strain "
                      "rate caps the servo. "
                      "0 (default): Maximum strain rate throughout. At 50 it takes a fifth of the steps but "
                      "moves z̄ by -0.02 (doc/validation.md). The inertial number reported is that of the "
                      "loaded stage (doc/theory.md, \"A faster way to jam\").");
    prm.declare_entry("Loose load-bearing fraction", "0.25", Double(0, 1),
                      "The loose stage ends once this fraction of the bodies bear load (two or more force-"
                      "bearing contacts, rattlers removed, SPEC §3), in [0, 1]. The wall stress of a gas is "
                      "no measure: one collision with a wall is a percent of σ₀.");
    prm.declare_entry("Relaxation", "dynamics", Selection("dynamics|FIRE"),
                      "Once both wall stresses are within the Stress tolerance of σ₀: FIRE steers the "
                      "velocities downhill (Bitzek et al. 2006, at the fixed time step) and the jamming "
                      "criterion is judged after a check interval of unsteered dynamics; dynamics (default): the "
                      "damped dynamics alone.");
    prm.leave_subsection();
  }

  void CompressionParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Compression");
    loading_protocol = prm.get("Loading protocol");
    wall_control = prm.get("Wall control") == "stress" ? WallControl::stress : WallControl::fixed;
    confining_pressure    = prm.get_double("Confining pressure");
    max_strain_rate       = prm.get_double("Maximum strain rate");
    servo_gain            = prm.get_double("Servo gain");
    stress_tolerance      = prm.get_double("Stress tolerance");
    kinetic_energy_factor = prm.get_double("Kinetic energy factor");
    exclude_rattlers_from_kinetic_energy = prm.get("Rattlers in kinetic energy") == "exclude";
    check_interval = prm.get_integer("Check interval");
    initial_state  = prm.get("Initial state");
    skip_contact_free_stage = prm.get_bool("Skip contact-free stage");
    loose_strain_rate       = prm.get_double("Loose strain rate");
    loose_load_bearing      = prm.get_double("Loose load-bearing fraction");
    relaxation = prm.get("Relaxation") == "FIRE" ? Relaxation::fire : Relaxation::dynamics;
    prm.leave_subsection();
  }

  void TimeIntegrationParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time integration");
    prm.declare_entry("Safety factor", "0.3", Double(0, 1),
                      "Time step over the critical step of the stiffest contact (two smallest discs), in (0, 1].");
    prm.declare_entry("Maximum number of steps", "5000000", Integer(1),
                      "A run stops here with jammed: false if it has not jammed.");
    prm.declare_entry("Neighbour skin", "0.1", Double(0, 2),
                      "Verlet-list skin as a fraction of D̄, in (0, 2].");
    prm.leave_subsection();
  }

  void TimeIntegrationParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time integration");
    safety_factor  = prm.get_double("Safety factor");
    max_steps      = prm.get_integer("Maximum number of steps");
    neighbour_skin = prm.get_double("Neighbour skin");
    prm.leave_subsection();
  }

  void AnalysisParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Analysis");
    prm.declare_entry("Cell analysis", "true", Bool(),
                      "true: a compression run ends with the cell analysis of its final state "
                      "(analysis.json, cells.csv, quadrons.csv beside final.h5, as `softpack analyse`).");
    prm.declare_entry("Force threshold", "0", Double(0, max_double),
                      "A contact bears force when its normal force exceeds this multiple of the mean (>= 0).");
    prm.leave_subsection();
  }

  void AnalysisParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Analysis");
    enabled         = prm.get_bool("Cell analysis");
    force_threshold = prm.get_double("Force threshold");
    prm.leave_subsection();
  }

  void OutputParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    prm.declare_entry("Testing", "false", Bool(),
                      "true: no progress line and no wall-clock figures on screen (for reference outputs).");
    prm.declare_entry("Progress interval", "2", Double(0, max_double),
                      "Seconds of wall time between two progress lines.");
    prm.declare_entry("Time series interval", "1000", Integer(1),
                      "Steps between two rows of time_series.csv.");
    prm.declare_entry("ParaView interval", "0", Integer(0),
                      "Steps between two ParaView frames (0: the first and the last state only).");
    prm.leave_subsection();
  }

  void OutputParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    testing              = prm.get_bool("Testing");
    progress_interval    = prm.get_double("Progress interval");
    time_series_interval = prm.get_integer("Time series interval");
    vtu_interval         = prm.get_integer("ParaView interval");
    prm.leave_subsection();
  }

  void SweepParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Sweep");
    prm.declare_entry("Entries", "", dealii::Patterns::Anything(),
                      "What `softpack sweep` varies: 'Subsection/Entry: v1, v2, ...' items separated by "
                      "';', e.g. 'Particles/Soft fraction: 0, 0.2; Contact/Friction coefficient: 0.01, 10'. "
                      "One run per combination (the last item varies fastest), each in "
                      "<Output directory>/runs/<entry=value_...>. Empty: the file describes one run "
                      "(`softpack run`).");
    prm.declare_entry("Parallel runs", "1", Integer(1, 64),
                      "Runs at once, each its own process (with its own 'Number of threads'). On the "
                      "2-core machine two one-thread runs side by side use both cores best.");
    prm.leave_subsection();
  }

  void SweepParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Sweep");
    entries       = prm.get("Entries");
    parallel_runs = prm.get_integer("Parallel runs");
    prm.leave_subsection();
  }

  void CheckpointParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Checkpoint");
    prm.declare_entry("Interval", "300", Double(0, max_double),
                      "Wall-clock seconds between two checkpoints of a compression run (0: none by time). "
                      "The whole state of the step loop goes to checkpoint.h5 in the output directory, "
                      "through a temporary file and a rename, so a kill never leaves a damaged one; it is "
                      "written at the first jamming check or time-series row after the interval and "
                      "removed when the run ends.");
    prm.declare_entry("Step interval", "0", Integer(0),
                      "Steps between two checkpoints (0: none by steps); with Interval, whichever comes first.");
    prm.declare_entry("Resume", "auto", Selection("auto|never"),
                      "auto: if the output directory holds a checkpoint.h5, continue from it (its parameters "
                      "must be those of this file, the Checkpoint entries, Output/Progress interval, "
                      "Output/Testing, the Output directory and the Number of threads aside; otherwise the run stops, names the "
                      "entry and touches nothing); the resumed run ends as the uninterrupted one would. "
                      "never: start anew and overwrite it.");
    prm.leave_subsection();
  }

  void CheckpointParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Checkpoint");
    interval      = prm.get_double("Interval");
    step_interval = prm.get_integer("Step interval");
    resume        = prm.get("Resume") == "auto";
    prm.leave_subsection();
  }

  void ShearParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Shear");
    prm.declare_entry("Inertial number", "0.01", Double(0, max_double),
                      "Compression/Loading protocol = simple shear: the inertial number I of the shear "
                      "stage (> 0); the shear rate is γ̇ = I / (D̄ √(ρ/σ_n)) (GDR MiDi 2004, da Cruz et al. "
                      "2005; doc/theory.md, \"Simple shear\").");
    prm.declare_entry("Shear strain", "1", Double(0, max_double),
                      "Total shear strain γ of the shear stage (> 0); its second half gives the steady-state "
                      "means of summary.json.");
    prm.declare_entry("Normal stress", "0", Double(0, max_double),
                      "σ_yy [Pa] the servo holds on the cell height while shearing; 0 (default): the "
                      "Compression/Confining pressure.");
    prm.declare_entry("Strain interval", "0.01", Double(0, max_double),
                      "Shear strain between two rows of shear.csv (> 0; at least one step).");
    prm.declare_entry("Snapshot strains", "", dealii::Patterns::List(Double(0, max_double)),
                      "Shear strains (comma-separated, each in (0, Shear strain]) at which the state is "
                      "written as shear_gamma_G.h5 with its cell analysis in shear_gamma_G/ "
                      "(Analysis/Cell analysis = true); empty: none.");
    prm.leave_subsection();
  }

  void ShearParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Shear");
    inertial_number = prm.get_double("Inertial number");
    shear_strain    = prm.get_double("Shear strain");
    normal_stress   = prm.get_double("Normal stress");
    strain_interval = prm.get_double("Strain interval");
    snapshot_strains.clear();
    for (const auto &v : dealii::Utilities::split_string_list(prm.get("Snapshot strains")))
      snapshot_strains.push_back(dealii::Utilities::string_to_double(v));
    prm.leave_subsection();
  }

  void BiaxialParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Biaxial");
    prm.declare_entry("Inertial number", "0.01", Double(0, max_double),
                      "Compression/Loading protocol = biaxial compression: the inertial number I of the "
                      "loading stage (> 0); the top and bottom walls approach at the constant axial strain "
                      "rate ε̇_yy = I / (D̄ √(ρ/σ₀)) while the side walls hold σ_xx = σ₀ (doc/theory.md, "
                      "\"Biaxial test\").");
    prm.declare_entry("Axial strain", "0.1", Double(0, max_double),
                      "Axial strain ε_yy = 1 − H/H₀ (H the wall distance, H₀ at jamming) at which the test "
                      "ends, in (0, 1); its second half gives the steady-state means of summary.json.");
    prm.declare_entry("Strain interval", "0.001", Double(0, max_double),
                      "Axial strain between two rows of biaxial.csv (> 0; at least one step).");
    prm.declare_entry("Snapshot strains", "", dealii::Patterns::List(Double(0, max_double)),
                      "Axial strains (comma-separated, each in (0, Axial strain]) at which the state is "
                      "written as biaxial_eps_E.h5 with its cell analysis in biaxial_eps_E/ "
                      "(Analysis/Cell analysis = true); the jammed start is always biaxial_eps_0.h5; "
                      "empty: no others.");
    prm.leave_subsection();
  }

  void BiaxialParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Biaxial");
    inertial_number = prm.get_double("Inertial number");
    axial_strain    = prm.get_double("Axial strain");
    strain_interval = prm.get_double("Strain interval");
    snapshot_strains.clear();
    for (const auto &v : dealii::Utilities::split_string_list(prm.get("Snapshot strains")))
      snapshot_strains.push_back(dealii::Utilities::string_to_double(v));
    prm.leave_subsection();
  }

  void Parameters::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("Output directory", "output", dealii::Patterns::Anything(),
                      "Directory the run writes into (created if missing).");
    prm.declare_entry("Scene", "isotropic compression", Selection("isotropic compression|single grain"),
                      "isotropic compression: a packing from a gas to jammed (SPEC §2); single grain: "
                      "one soft disc compressed by four walls (SPEC §7) or two plates (Single grain/Walls), "
                      "writes single_grain.csv or two_plates.csv.");
    prm.declare_entry("Number of threads", "0", Integer(0, 1024),
                      "Threads of the step loop (0: all cores). Results do not depend on it (the same "
                      "bits on any number). In a sweep, 0 gives each of the Parallel runs its share of the cores.");
    ParticleParameters::declare_parameters(prm);
    DomainParameters::declare_parameters(prm);
    ContactParameters::declare_parameters(prm);
    SoftMaterialParameters::declare_parameters(prm);
    SoftBodyParameters::declare_parameters(prm);
    SingleGrainParameters::declare_parameters(prm);
    DampingParameters::declare_parameters(prm);
    CompressionParameters::declare_parameters(prm);
    ShearParameters::declare_parameters(prm);
    BiaxialParameters::declare_parameters(prm);
    TimeIntegrationParameters::declare_parameters(prm);
    OutputParameters::declare_parameters(prm);
    AnalysisParameters::declare_parameters(prm);
    SweepParameters::declare_parameters(prm);
    CheckpointParameters::declare_parameters(prm);
  }

  void Parameters::parse_parameters(ParameterHandler &prm)
  {
    output_directory = prm.get("Output directory");
    scene            = prm.get("Scene");
    n_threads        = prm.get_integer("Number of threads");
    particles.parse_parameters(prm);
    domain.parse_parameters(prm);
    contact.parse_parameters(prm);
    soft_material.parse_parameters(prm);
    soft_bodies.parse_parameters(prm);
    single_grain.parse_parameters(prm);
    damping.parse_parameters(prm);
    compression.parse_parameters(prm);
    shear.parse_parameters(prm);
    biaxial.parse_parameters(prm);
    time_integration.parse_parameters(prm);
    output.parse_parameters(prm);
    analysis.parse_parameters(prm);
    sweep.parse_parameters(prm);
    checkpoint.parse_parameters(prm);
  }

  void Parameters::check(const std::string &file) const
  {
    // The laws by name: an unknown one is one line listing the known ones.
    if (!contact_laws().contains(contact.law))
      throw InputError(file + ": the entry 'Contact/Contact law' = " +
                       contact_laws().unknown_name_message(contact.law));
    if (!material_laws().contains(soft_material.law))
      throw InputError(file + ": the entry 'Soft material/Material law' = " +
                       material_laws().unknown_name_message(soft_material.law));
    if (!loading_protocols().contains(compression.loading_protocol))
      throw InputError(file + ": the entry 'Compression/Loading protocol' = " +
                       loading_protocols().unknown_name_message(compression.loading_protocol));
    if (contact.law != "Hookean" && particles.soft_fraction > 0. && scene == "isotropic compression")
      throw InputError(file + ": the entry 'Contact/Contact law' = '" + contact.law +
                       "' applies to hard disc–disc contacts only; a mixture (Particles/Soft fraction > 0) "
                       "takes the Hookean law");
    if (soft_material.law != "neo-Hookean" && soft_bodies.solver == "implicit")
      throw InputError(file + ": the entry 'Soft material/Material law' = '" + soft_material.law +
                       "' with 'Soft bodies/Solver' = implicit: the implicit solver has the neo-Hookean "
                       "tangent only; use Solver = explicit");
    require_positive(particles.mean_diameter, "Particles/Mean diameter", file);
    require_positive(particles.density, "Particles/Density", file);
    require_positive(contact.normal_modulus, "Contact/Normal contact modulus", file);
    require_positive(soft_material.youngs_modulus, "Soft material/Young's modulus", file);
    require_positive(compression.confining_pressure, "Compression/Confining pressure", file);
    require_positive(compression.max_strain_rate, "Compression/Maximum strain rate", file);
    require_positive(compression.servo_gain, "Compression/Servo gain", file);
    require_positive(time_integration.safety_factor, "Time integration/Safety factor", file);
    require_positive(time_integration.neighbour_skin, "Time integration/Neighbour skin", file);
    if (output_directory.empty())
      throw InputError(file + ": the entry 'Output directory' is empty: name a directory");
    // Checked here, before a run starts, for every command that writes there (run, sweep).
    if (const auto problem = output_directory_problem(output_directory); !problem.empty())
      throw InputError(file + ": the entry 'Output directory' = '" + output_directory +
                       "' cannot be a directory: " + problem);
    require_positive(soft_bodies.safety_factor, "Soft bodies/Safety factor", file);
    if (soft_bodies.mass_scaling != 0 && soft_bodies.mass_scaling < 1)
      {
        std::ostringstream s;
        s << file << ": the entry 'Soft bodies/Mass scaling' = " << soft_bodies.mass_scaling
          << " is out of range: it must be 0 (automatic) or in [1, 1e6] (masses are only ever scaled up)";
        throw InputError(s.str());
      }
    if (soft_bodies.contact_integration == "faces" &&
        (soft_bodies.contact_points < soft_bodies.degree + 1 || soft_bodies.contact_points > 12))
      throw InputError(file + ": the entry 'Soft bodies/Contact quadrature points' = " +
                       std::to_string(soft_bodies.contact_points) + " is out of range: with Element degree = " +
                       std::to_string(soft_bodies.degree) + " it must be in [" +
                       std::to_string(soft_bodies.degree + 1) +
                       ", 12] (fewer than degree + 1 points leave a mode of a face's nodes the penalty does not see)");
    require_positive(single_grain.final_pressure_over_e, "Single grain/Final pressure over E", file);
    require_positive(single_grain.equilibrium_tolerance, "Single grain/Equilibrium tolerance", file);
    if (particles.soft_fraction > 0. && scene == "isotropic compression" && !compression.initial_state.empty())
      {
        std::ostringstream s;
        s << file << ": the entry 'Particles/Soft fraction' = " << particles.soft_fraction
          << " with 'Compression/Initial state' = '" << compression.initial_state
          << "': a mixture cannot start from a saved final state yet (an interrupted mixture run resumes "
             "from the checkpoint.h5 in its Output directory instead: see the Checkpoint entries); "
             "allowed here: Soft fraction = 0, or an empty Initial state";
        throw InputError(s.str());
      }
    if (domain.boundary == DomainParameters::Boundary::periodic && scene != "isotropic compression")
      throw InputError(file + ": the entry 'Domain/Boundary' = periodic with 'Scene' = " + scene +
                       ": a periodic cell is for packings; allowed here: Boundary = walls, or Scene = "
                       "isotropic compression");
    if (compression.loading_protocol == "simple shear")
      {
        // The shear stage: a periodic cell of hard discs under the stress servo.
        require_positive(shear.inertial_number, "Shear/Inertial number", file);
        require_positive(shear.shear_strain, "Shear/Shear strain", file);
        require_positive(shear.strain_interval, "Shear/Strain interval", file);
        if (domain.boundary != DomainParameters::Boundary::periodic)
          throw InputError(file + ": the entry 'Compression/Loading protocol' = simple shear with 'Domain/Boundary' = "
                           "walls: simple shear tilts a periodic cell; allowed here: Boundary = periodic");
        if (compression.wall_control != CompressionParameters::WallControl::stress)
          throw InputError(file + ": the entry 'Compression/Wall control' = fixed with 'Compression/Loading protocol' "
                           "= simple shear: the shear stage holds the normal stress; allowed here: Wall control = stress");
        for (const double g : shear.snapshot_strains)
          if (!(g > 0 && g <= shear.shear_strain))
            {
              std::ostringstream s;
              s << file << ": the entry 'Shear/Snapshot strains' holds " << g
                << ", out of range: each must be in (0, Shear strain = " << shear.shear_strain << "]";
              throw InputError(s.str());
            }
      }
    if (compression.loading_protocol == "biaxial compression")
      {
        // The loading stage: four walls, the side ones under the stress servo.
        require_positive(biaxial.inertial_number, "Biaxial/Inertial number", file);
        if (!(biaxial.axial_strain > 0 && biaxial.axial_strain < 1))
          {
            std::ostringstream s;
            s << file << ": the entry 'Biaxial/Axial strain' = " << biaxial.axial_strain
              << " is out of range: it must be in (0, 1) (ε_yy = 1 - H/H0: 1 closes the walls)";
            throw InputError(s.str());
          }
        require_positive(biaxial.strain_interval, "Biaxial/Strain interval", file);
        if (domain.boundary != DomainParameters::Boundary::walls)
          throw InputError(file + ": the entry 'Domain/Boundary' = periodic with 'Compression/Loading protocol' = "
                           "biaxial compression: the biaxial test moves four walls; allowed here: Boundary = walls");
        if (compression.wall_control != CompressionParameters::WallControl::stress)
          throw InputError(file + ": the entry 'Compression/Wall control' = fixed with 'Compression/Loading protocol' "
                           "= biaxial compression: the side walls hold the confining pressure; allowed here: Wall "
                           "control = stress");
        for (const double e : biaxial.snapshot_strains)
          if (!(e > 0 && e <= biaxial.axial_strain))
            {
              std::ostringstream s;
              s << file << ": the entry 'Biaxial/Snapshot strains' holds " << e
                << ", out of range: each must be in (0, Axial strain = " << biaxial.axial_strain << "]";
              throw InputError(s.str());
            }
      }
    if (!compression.initial_state.empty() && !std::filesystem::exists(compression.initial_state))
      throw InputError(file + ": the entry 'Compression/Initial state' names '" +
                       compression.initial_state + "', which does not exist");
  }

  namespace
  {
    // deal.II follows `include FILE` (FILE relative to the working directory) without a limit:
    // a file that includes itself, directly or through others, recursed until the stack ran out.
    // The chain is followed here first, and a cycle refused.
    void check_includes(const std::string &file_name, std::vector<std::string> &chain)
    {
      std::error_code   ec;
      const std::string canonical = std::filesystem::weakly_canonical(file_name, ec).string();
      for (const auto &f : chain)
        if (f == canonical)
          {
            std::string cycle;
            for (const auto &g : chain)
              cycle += "'" + std::filesystem::path(g).filename().string() + "' includes ";
            throw InputError(cycle + "'" + std::filesystem::path(file_name).filename().string() +
                             "' again: parameter files must not include themselves");
          }
      if (chain.size() >= 32)
        throw InputError("'" + file_name + "': more than 32 parameter files include one another");
      chain.push_back(canonical);
      std::ifstream in(file_name);
      for (std::string line; std::getline(in, line);)
        {
          line = line.substr(0, line.find('#'));
          const auto b = line.find_first_not_of(" \t"), e = line.find_last_not_of(" \t\r");
          if (b == std::string::npos)
            continue;
          line = line.substr(b, e - b + 1);
          if (line.rfind("include ", 0) == 0 || line.rfind("INCLUDE ", 0) == 0)
            {
              const std::string included = std::regex_replace(line.substr(8), std::regex("^\\s+"), "");
              if (std::filesystem::is_regular_file(included, ec))
                check_includes(included, chain);
            }
        }
      chain.pop_back();
    }

    // The effective text of @p prm (ShortPRM), stored in every final.h5 and checkpoint.h5 and in
    // a sweep's run.prm: every entry, so a new entry changes the stored text (a checkpoint from
    // before it is resumed by comparing values, entry by entry).
    std::string effective_text(const ParameterHandler &prm)
    {
      std::ostringstream out;
      prm.print_parameters(out, ParameterHandler::ShortPRM);
      return out.str();
    }

    // Declares every entry and reads the file into @p prm; a bad file becomes an InputError.
    void parse_file(ParameterHandler &prm, const std::string &file_name)
    {
      const std::string shown = std::filesystem::path(file_name).filename().string();
      if (!std::filesystem::exists(file_name))
        throw InputError("the parameter file '" + file_name + "' does not exist");
      {
        std::ifstream probe(file_name);
        if (!probe)
          throw InputError("the parameter file '" + file_name + "' cannot be read");
      }
      std::vector<std::string> chain;
      check_includes(file_name, chain);
      Parameters::declare_parameters(prm);
      try
        {
          prm.parse_input(file_name);
        }
      catch (const dealii::ExceptionBase &e)
        {
          std::string m = short_message(e.what());
          // deal.II names the file with its full path: keep the user's name only.
          m = std::regex_replace(m, std::regex("of file <[^>]*>"), "of file <" + shown + ">");
          throw InputError(m);
        }
    }
  } // namespace

  std::string Parameters::with_overrides(const std::string                                      &file_name,
                                         const std::vector<std::pair<std::string, std::string>> &overrides)
  {
    const std::string shown = std::filesystem::path(file_name).filename().string();
    ParameterHandler  prm;
    parse_file(prm, file_name);
    for (const auto &[path, value] : overrides)
      {
        std::vector<std::string> parts;
        std::stringstream        s(path);
        for (std::string part; std::getline(s, part, '/');)
          parts.push_back(std::regex_replace(part, std::regex("^\\s+|\\s+$"), ""));
        for (std::size_t k = 0; k + 1 < parts.size(); ++k)
          prm.enter_subsection(parts[k]);
        try
          {
            prm.set(parts.back(), value);
          }
        catch (const dealii::ExceptionBase &e)
          {
            throw InputError(shown + ": the swept entry '" + path + "' = '" + value +
                             "' is not possible: " + short_message(e.what()));
          }
        for (std::size_t k = 0; k + 1 < parts.size(); ++k)
          prm.leave_subsection();
      }
    return effective_text(prm);
  }

  Parameters Parameters::read(const std::string &file_name, std::string *effective_prm)
  {
    const std::string shown = std::filesystem::path(file_name).filename().string();
    ParameterHandler  prm;
    parse_file(prm, file_name);

    Parameters p;
    try
      {
        p.parse_parameters(prm);
      }
    catch (const dealii::ExceptionBase &e)
      {
        // A value its pattern let through that deal.II then cannot convert (1e-320: a subnormal
        // number matches Patterns::Double, but get_double refuses it); the message names the entry.
        throw InputError(shown + ": " + short_message(e.what()));
      }
    p.check(shown);
    if (effective_prm)
      {
        *effective_prm = effective_text(prm);
      }
    return p;
  }

  std::string Parameters::default_text()
  {
    ParameterHandler prm;
    declare_parameters(prm);
    return effective_text(prm);
  }

  void Parameters::print_manual(std::ostream &out)
  {
    ParameterHandler prm;
    declare_parameters(prm);
    prm.print_parameters(out,
                         static_cast<ParameterHandler::OutputStyle>(ParameterHandler::PRM |
                                                                    ParameterHandler::KeepDeclarationOrder));
  }
} // namespace softpack
