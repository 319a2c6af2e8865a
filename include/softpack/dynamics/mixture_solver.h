#pragma once

#include <softpack/analysis/contact_network.h>
#include <softpack/contact/body_pair_list.h>
#include <softpack/contact/boundary_circle.h>
#include <softpack/contact/contact_law.h>
#include <softpack/contact/face_curve.h>
#include <softpack/contact/tangential_springs.h>
#include <softpack/dynamics/packing_solver.h>
#include <softpack/scene/disc_system.h>
#include <softpack/scene/domain.h>
#include <softpack/soft/soft_bodies.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace softpack
{
  struct AffineStep;

  /**
   * @brief Explicit dynamics of a mixture of rigid discs and soft (finite-element) bodies
   * between four frictionless walls (doc/theory.md, "Soft contacts").
   *
   * Bodies are numbered 0..N-1 as in the DiscSystem; `soft_index[i]` is body i's index in the
   * SoftBodies, or -1 for a hard disc. For a soft body the DiscSystem holds its mass centroid,
   * mean velocity and reference radius (kept up to date after every step).
   *
   * Contacts: hard–hard by the disc–disc law; soft–soft: the nodes of each body against the boundary segments
   * of the other (two passes, each with half the penalty, so the pair's stiffness is that of one
   * pass and neither body can push a node or a segment through the other); soft–disc: the
   * boundary polygon against the circle, integrated along each segment (midpoint rule,
   * points_per_segment points; the forces go to the segment's two nodes), so that the disc cannot
   * bulge between two nodes; soft–wall: each boundary node against the wall (a straight wall
   * cannot cross a polygon between its vertices). A node's penalty is k_n/D̄ per unit boundary
   * length times its tributary length ℓ_i (half its two boundary segments; for the disc, the same
   * spread over the segment's points), with Coulomb friction and a tangential spring ξ per
   * (node or segment point, other body) carried from step to step.
   *
   * With Settings::face_contacts, soft–wall and soft–disc act instead at the Gauss points of each
   * boundary face (SoftBodyTemplate::contact_faces), at the face's FE interpolation of the nodes
   * (the curved face), with the penalty k_n/D̄ times the point's reference length w_q R and the
   * force spread to the face's nodes by their shape functions (the consistent load); a tangential
   * spring per (face point, disc). Soft–soft too: the Gauss points of each body's faces against
   * the other's curved faces (the closest point of the curve, FaceCurve), in two passes of half
   * the penalty each, the force on the point's face nodes and its reaction on the other face's
   * nodes at the closest point, both by the shape functions; a spring per (face point, other body).
   *
   * Damping: −α m v on every disc and node (Rayleigh α), the contact dashpots (restitution), and
   * on the nodes of each soft body −α_int m (v − v_rigid), v_rigid the body's rigid motion
   * (translation and rotation), which damps the deformation modes only.
   *
   * In a periodic cell (set_periodic_cell()) there are no walls. A soft body's nodes stay
   * unwrapped about it (the body is one piece in the plane); when its mass centroid leaves the
   * cell, all its nodes move by the same cell vector, and a hard disc by its centre. The broad
   * phase pairs bodies by the minimum image of their centres, and the narrow phase of each pair
   * moves one body by the pair's image shift (a cell vector, PeriodicCell::image_shift), so it
   * sees both bodies whole. The affine strain maps the nodes and the cell together; the stress
   * the servo reads is the contacts' Love–Weber tensor over the cell, σ = (1/|det h|) Σ_p d_p ⊗ F_p
   * with d_p the minimum-image branch vector between the two bodies' centres and F_p the pair's
   * whole force on the second (doc/theory.md, "Mixtures in a periodic cell").
   *
   * The pieces, a file each: the broad phase (contact/body_pair_list.h), the tangential springs
   * (contact/tangential_springs.h), the disc integration (dynamics/disc_integration.h); here the
   * step and the forces (mixture_solver.cc), the contacts between bodies (mixture_contacts.cc),
   * and what the state measures (mixture_measures.cc).
   */
  class MixtureSolver : public PackingSolver
  {
  public:
    struct Settings
    {
      ContactLaw law;                  // hard–hard (k_n, k_t, μ, ζ)
      double     line_stiffness = 0;   // k_n / D̄ [Pa/m]: node penalty per unit boundary length
      double     soft_contact_modulus = 0; // E/(1−ν²): for the servo's stiffness estimate only
      double     mass_damping = 0;     // α [1/s]
      double     internal_damping = 0; // α_int [1/s] on the deformation velocity of soft nodes
      double     time_step = 0;
      double     skin = 0;             // broad-phase skin [m]
      /**
       * false: soft–wall at the boundary nodes, soft–disc by the midpoint rule on the node polygon
       * (above); true: both at the Gauss points of the template's contact_faces, on the curved
       * faces (doc/theory.md, "Contacts along the faces").
       */
      bool       face_contacts = false;
      /**
       * The soft step in the deformed state (soft_step_limit()): Soft bodies/Safety factor, the
       * penalty's ω² added to the bodies' own (the node law's nodal bound, 0 with faces) and the
       * penalty stiffness on the whole boundary (with faces, as SoftBodies::max_frequency()).
       * A safety factor of 0 turns the check off.
       */
      double     soft_safety_factor = 0;
      double     soft_penalty_omega2 = 0;
      double     soft_wall_stiffness = 0;
    };

    MixtureSolver(DiscSystem &discs, SoftBodies &soft, std::vector<int> soft_index, Domain &domain,
                  const Settings &settings);

    void initialise();

    /**
     * Makes the scene periodic in @p cell (before initialise() or load(); the caller owns it and
     * the solver strains it in place); the Domain becomes the cell's bounding box.
     */
    void set_periodic_cell(PeriodicCell &cell);
    const PeriodicCell *periodic_cell() const override { return cell; }

    /**
     * Simple shear at @p rate γ̇ (periodic cell only, else false), as DemSolver's: each step tilts
     * b by γ̇ Δt b_y and moves every disc centre and every soft node by γ̇ Δt (y − y_c) along x
     * (the nodes at their unwrapped positions, so a body straddling a face is sheared as one
     * piece), velocities peculiar with the SLLOD half kicks, the Lees–Edwards flip past
     * |b_x| = a_x/2. The contacts add the streaming velocity difference of their two points.
     */
    bool   set_shear_rate(double rate) override;
    double wall_stress_xy() const override { return cell ? contact_stress[2] : 0.0; }

    /**
     * The whole state the next step needs (discs, soft nodes, domain, nodal forces, tangential
     * springs, broad phase, wall forces, the last contact records, timers), under "mixture/";
     * load() replaces initialise() on a restart.
     */
    void save(StateArchive &c) const override;
    void load(const StateArchive &c) override;

    void scale_gas(double scale) override;
    VelocityPower velocity_power() const override;
    void          steer_velocities(double keep, double toward) override;

    /** One velocity-Verlet step with an affine strain at the given rates (compression positive). */
    void step(double strain_rate_x, double strain_rate_y) override;

    double time_step() const override { return s.time_step; }
    SoftStepLimit soft_step_limit() const override;
    void lower_time_step(double dt) override;
    const std::array<double, 4> &wall_forces() const { return wall_force; }
    double wall_stress_xx() const override;
    double wall_stress_yy() const override;
    double affine_stiffness_xx() const override { return stiffness[0]; }
    double affine_stiffness_yy() const override { return stiffness[1]; }
    /** Smallest J of the soft bodies at the last force evaluation (≤ 0: an inverted element). */
    double min_jacobian() const { return min_j; }
    std::size_t body_of_min_jacobian() const { return min_j_body; }
    /** An inverted element, if there is one. */
    std::string instability() const override;

    /** Per body: translational + rotational (disc) or Σ ½ m v² over nodes (soft). */
    std::vector<double> kinetic_energies() const override;

    /** One contact per body pair (and per body–wall): total force, force-weighted point. */
    ContactNetwork network() const override;

    const DiscSystem &bodies() const override { return discs; }
    const Domain &    walls() const override { return domain; }

    /** Bodies, walls, the loaded disc–disc springs (the per-node ones are not kept) and the nodes. */
    PackingState state() const override;

    /** Sphericity 4πA/L² of every soft body (in SoftBodies order). */
    std::vector<double> sphericities() const;
    std::optional<SoftBodyMeasures> soft_measures() const override;

    /**
     * Deepest penetration of a soft boundary node into any other body (a disc, or the boundary
     * polygon of another soft body), and of a disc through a soft boundary segment, checked
     * against every other body (no broad phase): the no-pass-through check.
     */
    double max_interpenetration() const override;

    /** Tangential springs (key, ξ) of the last step's contacts, grouped by body pair. */
    std::vector<std::pair<std::uint64_t, double>> histories() const { return springs.all(); }

    /** Forces on the soft nodes at the last evaluation (internal, contacts, damping). */
    const std::vector<double> &node_forces_x() const { return nfx; }
    const std::vector<double> &node_forces_y() const { return nfy; }

    const BodyPairList &pairs() const { return list; }
    unsigned long n_list_builds() const override { return list.n_builds(); }
    unsigned long n_node_contacts() const { return last_node_contacts; }

    /** Points of the midpoint rule along each boundary segment for soft–disc contacts (boundary_circle.h). */
    static constexpr unsigned int points_per_segment = boundary_circle::default_points_per_segment;

    /** Wall-clock seconds spent in: contacts, soft internal forces, hard walls+damping, integration. */
    std::array<double, 4> timers{};
    std::vector<std::pair<std::string, double>> timings() const override;

  private:
    struct Record // one node (or disc–disc) contact, force by body `lo` on body `hi`
    {
      int    lo, hi; // hi < 0: a wall, lo the body
      double x, y, fx, fy, fn, overlap;
    };

    using Spring = TangentialSprings::Spring;

    /**
     * What the contacts of one chunk of body pairs add, in the order the serial loop would add
     * it: applied chunk after chunk once the chunks are done, so that every force sum gets its
     * terms in the same order on any number of threads (the same bits).
     */
    struct ContactChunk
    {
      struct NodeForce { std::uint32_t node; double fx, fy; };
      struct DiscForce { std::uint32_t disc; double fx, fy, torque; };
      std::vector<NodeForce> node_forces;
      std::vector<DiscForce> disc_forces;
      std::vector<double>    stiffness_xx, stiffness_yy; // terms of the servo's estimate
      std::vector<Record>    records;
      std::vector<Spring>    springs;      // this step's springs, pair after pair
      std::vector<std::uint32_t> springs_end; // per pair of the chunk: end of its springs
      std::array<double, 4>  stress{};     // periodic cell: Σ d ⊗ F (xx, yy, xy, yx) of its pairs
      // The pair being evaluated: its springs of the last step, and where the search resumes.
      std::size_t last_begin = 0, last_end = 0, cursor = 0;
      bool        touched = false;
      void clear();
      /** A point force (fx, fy) spread to the m nodes of a face (first + nodes[a]) by the weights N. */
      void spread(std::size_t first, const unsigned int *nodes, const double *N, unsigned int m, double fx, double fy)
      {
        for (unsigned int a = 0; a < m; ++a)
          node_forces.push_back({std::uint32_t(first + nodes[a]), N[a] * fx, N[a] * fy});
      }
    };

    void update_soft_bodies(); // centroids, mean velocities, bounding radii
    void compute_forces();
    /** The contacts of pairs [begin, end) of the list into @p chunk. */
    void evaluate_pairs(std::size_t begin, std::size_t end, ContactChunk &chunk) const;
    /** The disc's centre is moved by (@p ox, @p oy) (an image shift) here and in faces_against_disc(). */
    void node_against_disc(std::size_t soft_body, std::size_t disc, ContactChunk &chunk, double ox = 0,
                           double oy = 0) const;
    /** The nodes of soft body @p a, moved by (@p ox, @p oy) (an image shift), against the segments of @p b. */
    void nodes_against_segments(std::size_t a, std::size_t b, double factor, ContactChunk &chunk, double ox = 0,
                                double oy = 0) const;
    /**
     * Settings::face_contacts: the Gauss points of soft body @p a's faces, moved by (@p ox, @p oy)
     * (an image shift), against the curved faces of soft body @p b, with @p factor times the
     * penalty (one of the two passes).
     */
    void faces_against_faces(std::size_t a, std::size_t b, double factor, ContactChunk &chunk, double ox = 0,
                             double oy = 0) const;
    /** Settings::face_contacts: the Gauss points of soft body @p soft_body's faces against disc @p disc. */
    void faces_against_disc(std::size_t soft_body, std::size_t disc, ContactChunk &chunk, double ox = 0,
                            double oy = 0) const;
    /**
     * The wall penalty on soft body @p b into the forces, wall forces @p w and records: at its
     * boundary nodes, or at its face points with Settings::face_contacts; which walls it touched.
     */
    std::array<bool, 4> soft_against_walls(std::size_t b, std::array<double, 4> &w);
    /** Rebuilds the pair list and carries the springs of the pairs that stay over to it. */
    void rebuild_pairs();
    /** Periodic cell: each disc, and each soft body whose centroid left, back into the cell. */
    void wrap_into_cell();
    /** The affine strain of a step or a gas scaling on the walls, or on the cell. */
    void strain_boundary(const AffineStep &affine);
    /** v_x −= ½ γ̇ Δt v_y on every disc and node: half of the SLLOD term of a sheared cell. */
    void sllod_half_kick();
    /** γ̇ of the cell's shear (0: none, or between walls). */
    double shear_rate() const;
    /** The contact law with normal stiffness @p k_normal, the tangential one in the law's ratio. */
    ContactLaw law_with_stiffness(double k_normal) const;
    /** @p law at one contact, its tangential spring @p key carried over from the last step. */
    ContactLaw::Force spring_contact(ContactChunk &chunk, std::uint64_t key, const ContactLaw &law, double overlap,
                                     double vn, double vt, double m_eff) const;

    DiscSystem &       discs;
    SoftBodies &       soft;
    std::vector<int>   soft_index;
    std::vector<std::size_t> body_of_soft;
    Domain &           domain;
    Settings           s;
    std::optional<FaceCurve> face_curve; // Settings::face_contacts: the faces between their Gauss points

    std::vector<double> bound_x, bound_y, bound_r; // bounding circles of all bodies
    BodyPairList        list;
    std::vector<double> nfx, nfy;                  // forces on soft nodes
    std::vector<std::uint32_t> rigid;              // the hard discs, which disc_integration moves
    TangentialSprings   springs;                   // of the last step, pair after pair
    std::vector<ContactChunk>  chunks;
    std::vector<Record> records;
    std::array<double, 4> wall_force{};
    std::array<double, 2> stiffness{};
    double              min_j = 1;
    std::size_t         min_j_body = 0;
    unsigned long       last_node_contacts = 0;
    PeriodicCell *      cell = nullptr;
    std::array<double, 3> contact_stress{}; // σ_xx, σ_yy, σ_xy of the pairs, periodic cells only
  };
} // namespace softpack
