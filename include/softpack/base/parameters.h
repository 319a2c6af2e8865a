#pragma once

#include <string>
#include <utility>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace softpack
{
  /** @brief The particles of the scene: how many, their sizes, which are soft. */
  struct ParticleParameters
  {
    unsigned int n_particles      = 1000;
    double       soft_fraction    = 0.0;   // κ, number fraction of soft particles
    double       mean_diameter    = 0.005; // D̄ [m]
    double       diameter_spread  = 0.33;  // D uniform in [D̄(1-s), D̄(1+s)]
    double       density          = 2500.; // ρ [kg/m³]
    unsigned int seed             = 1;
    double       initial_fraction = 0.35; // packing fraction of the random gas
    bool         spatial_numbering = false; // Numbering = spatial: the gas's discs numbered by x

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * @brief What bounds the packing: four rigid walls (the paper's scene) or a periodic cell
   * (SPEC §9; hard discs only so far).
   */
  struct DomainParameters
  {
    enum class Boundary
    {
      walls,
      periodic
    };
    Boundary boundary = Boundary::walls;

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);
  };

  /** @brief The penalty contact law with Coulomb friction. */
  struct ContactParameters
  {
    std::string law             = "Hookean"; // disc–disc law by name (contact_laws.h)
    double friction_coefficient = 0.1;  // μ
    double normal_modulus       = 1e10; // k_n [Pa = N/m per m of overlap]
    double stiffness_ratio      = 0.9;  // k_t / k_n
    double restitution          = 0.5;  // normal restitution coefficient of a binary collision

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);
  };

  /** @brief The soft particles' material: its law (neo-Hookean by default) and elastic constants. */
  struct SoftMaterialParameters
  {
    std::string law       = "neo-Hookean"; // by name (material_laws.h)
    double youngs_modulus = 5e6;
    double poissons_ratio = 0.495;

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);
  };

  /** @brief The discretisation of the soft bodies (one template for all). */
  struct SoftBodyParameters
  {
    unsigned int refinements = 2; // of deal.II's 5-cell disc
    unsigned int degree      = 2; // of the FE_Q elements
    unsigned int boundary_refinements = 0; // further cuts of the boundary cells along the boundary
    double       safety_factor = 0.5; // Δt / (2/ω_max) for the soft bodies
    unsigned int step_check_interval = 1000; // steps between checks of the deformed bodies' step limit (0: none)
    bool         selective_integration = true; // volumetric energy with the reduced rule
    std::string  solver = "explicit";          // explicit | implicit (quasi-static Newton)
    double       internal_damping_ratio = 0.5; // ζ of the lowest shear mode, damping of the deformation velocity (packings)
    double       mass_scaling = 1; // factor on the soft nodes' masses (packings); 0: just lift the soft step limit to the hard one
    std::string  contact_integration = "nodes"; // nodes | faces: where soft–wall and soft–disc penalties act (packings)
    unsigned int contact_points = 8;            // Gauss points per boundary face with faces

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * @brief The single-grain check (SPEC §7): one soft disc compressed by four walls, or squeezed
   * between two plates (the line-contact check against Johnson).
   */
  struct SingleGrainParameters
  {
    std::string  walls                 = "four walls"; // four walls | two plates
    double       final_pressure_over_e = 1.0; // P/E at the end (two plates: F/(D E), F per unit length)
    unsigned int n_load_steps          = 40;
    double       relaxation_damping    = 0.5; // ζ of the mass-proportional damping of the lowest mode
    double       equilibrium_tolerance = 1e-3; // |P/P_target − 1| and the kinetic-energy bound

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);
  };

  /** @brief Rayleigh damping of the bodies. */
  struct DampingParameters
  {
    double mass_proportional      = 0.7;   // α [1/s]
    double stiffness_proportional = 0.001; // β [s], soft bodies only

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * @brief The loading protocol by name (isotropic compression, SPEC §2, by default), its servo
   * and its jamming criterion.
   */
  struct CompressionParameters
  {
    enum class WallControl
    {
      stress,
      fixed
    };
    std::string loading_protocol      = "isotropic compression"; // by name (app/loading_protocol.h)
    WallControl wall_control          = WallControl::stress;
    double      confining_pressure    = 1e6;  // σ₀ [Pa]
    double      max_strain_rate       = 5.0;  // ε̇₀ [1/s]
    double      servo_gain            = 0.05; // fraction of the stress error corrected per step
    double      stress_tolerance      = 0.01; // |σ_i/σ₀ - 1| allowed at jamming
    double      kinetic_energy_factor = 1e-6; // KE per particle < factor · k_n δ̄²
    bool        exclude_rattlers_from_kinetic_energy = true;
    unsigned int check_interval = 100; // steps between jamming checks
    std::string  initial_state;        // empty: random gas; else a snapshot to start from
    bool         skip_contact_free_stage = true; // a gas at rest compressed in one go to its first contact
    double       loose_strain_rate = 0;    // ε̇ while the packing is loose [1/s]; 0: ε̇₀ throughout
    double       loose_load_bearing = 0.25; // the loose stage ends when this fraction of bodies bears load
    enum class Relaxation
    {
      fire,
      dynamics
    };
    Relaxation relaxation = Relaxation::dynamics; // once σ₀ is held: FIRE, or the damped dynamics alone

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);
  };

  /** @brief Explicit time integration. */
  struct TimeIntegrationParameters
  {
    double       safety_factor   = 0.3; // Δt = safety · Δt_crit
    unsigned int max_steps       = 5000000;
    double       neighbour_skin  = 0.1; // Verlet skin as a fraction of D̄

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);
  };

  /** @brief The cell analysis a compression run ends with (`softpack analyse` on its final.h5). */
  struct AnalysisParameters
  {
    bool   enabled         = true;
    double force_threshold = 0.0; // force-bearing: normal force above this × the mean

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * @brief Simple shear of a periodic packing after its isotropic stage (Compression/Loading
   * protocol = simple shear, app/simple_shear.cc).
   */
  struct ShearParameters
  {
    double              inertial_number = 0.01; // I = γ̇ D̄ √(ρ/σ_n)
    double              shear_strain    = 1;    // total γ of the shear stage
    double              normal_stress   = 0;    // σ_yy held by the servo [Pa] (0: Compression/Confining pressure)
    double              strain_interval = 0.01; // γ between rows of shear.csv
    std::vector<double> snapshot_strains;       // γ at which a snapshot (and its cell analysis) is written

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * @brief The biaxial test between four walls after the isotropic stage (Compression/Loading
   * protocol = biaxial compression, app/biaxial_compression.cc).
   */
  struct BiaxialParameters
  {
    double              inertial_number = 0.01;  // I = ε̇_yy D̄ √(ρ/σ₀)
    double              axial_strain    = 0.1;   // ε_yy = 1 − H/H₀ at which the test ends
    double              strain_interval = 0.001; // ε_yy between rows of biaxial.csv
    std::vector<double> snapshot_strains;        // ε_yy at which a snapshot (and its cell analysis) is written

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);
  };

  /** @brief What a run writes and prints. */
  struct OutputParameters
  {
    bool         testing              = false; // no wall-clock output, no progress line
    double       progress_interval    = 2.0;   // seconds between progress lines
    unsigned int time_series_interval = 1000;  // steps between CSV rows
    unsigned int vtu_interval         = 0;     // steps between ParaView frames (0: first and last)

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * @brief A study (`softpack sweep`): one run per combination of listed values of other entries.
   * Empty entries: the file describes one run.
   */
  struct SweepParameters
  {
    std::string  entries;           // "Particles/Soft fraction: 0, 0.4; Contact/Friction coefficient: 0.01, 10"
    unsigned int parallel_runs = 1; // runs at once, each its own process

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);
  };

  /** @brief Checkpoints of a compression run (checkpoint.h5 in the output directory) and resuming from them. */
  struct CheckpointParameters
  {
    double        interval      = 300; // wall-clock seconds between checkpoints (0: none by time)
    unsigned long step_interval = 0;   // steps between checkpoints (0: none by steps)
    bool          resume        = true; // auto: resume from a matching checkpoint; never: start anew

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);
  };

  /** @brief All parameters of a run, gathered. */
  struct Parameters
  {
    std::string  output_directory = "output";
    std::string  scene            = "isotropic compression"; // or "single grain"
    unsigned int n_threads        = 0; // 0: all cores

    ParticleParameters        particles;
    DomainParameters          domain;
    ContactParameters         contact;
    SoftMaterialParameters    soft_material;
    SoftBodyParameters        soft_bodies;
    SingleGrainParameters     single_grain;
    DampingParameters         damping;
    CompressionParameters     compression;
    ShearParameters           shear;
    BiaxialParameters         biaxial;
    TimeIntegrationParameters time_integration;
    OutputParameters          output;
    AnalysisParameters        analysis;
    SweepParameters           sweep;
    CheckpointParameters      checkpoint;

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);

    /** Checks what the patterns cannot (strict positivity, capabilities not built yet). */
    void check(const std::string &file_name) const;

    /**
     * Reads a prm file; throws InputError with a short message naming the file, the entry,
     * its value and the allowed range. The returned text is the file's effective content.
     */
    static Parameters read(const std::string &file_name, std::string *effective_prm = nullptr);

    /**
     * The effective content of @p file_name with some entries set to other values: each override
     * is ("Subsection/…/Entry", value). Throws InputError naming the entry when it does not exist
     * or the value does not match its pattern.
     */
    static std::string with_overrides(const std::string                                      &file_name,
                                      const std::vector<std::pair<std::string, std::string>> &overrides);

    /** The parameter manual (`softpack --print-parameters`). */
    static void print_manual(std::ostream &out);
    /** The effective text (ShortPRM) of a file that sets nothing: every entry at its default. */
    static std::string default_text();
  };
} // namespace softpack
