#pragma once

#include <softpack/analysis/contact_network.h>
#include <softpack/contact/boundary_circle.h>
#include <softpack/contact/contact_law.h>
#include <softpack/scene/disc_system.h>
#include <softpack/scene/domain.h>
#include <softpack/soft/soft_bodies.h>

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace softpack
{
  class Checkpoint;

  /**
   * @brief Bounding-circle broad phase over bodies: the pairs (i < j) whose bounding circles
   * come within a skin, from a cell list in O(N), rebuilt only when some body may have moved or
   * grown (bounding radius) by more than half the skin since the last build, affine strain
   * included (as NeighbourList does for discs).
   */
  class BodyPairList
  {
  public:
    std::vector<std::uint32_t> first, second;

    void build(const std::vector<double> &x, const std::vector<double> &y, const std::vector<double> &r,
               const Domain &domain, double skin);
    bool needs_rebuild(const std::vector<double> &x, const std::vector<double> &y,
                       const std::vector<double> &r) const;
    void apply_affine(double s_x, double s_y, double c_x, double c_y);
    std::size_t   n_pairs() const { return first.size(); }
    unsigned long n_builds() const { return builds; }

    void save(Checkpoint &c, const std::string &prefix) const;
    void load(const Checkpoint &c, const std::string &prefix);

  private:
    std::vector<double> x_ref, y_ref, r_ref;
    double              skin_length = 0, cutoff = 0, affine_strain = 0;
    unsigned long       builds = 0;
  };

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
   * Damping: −α m v on every disc and node (Rayleigh α), the contact dashpots (restitution), and
   * on the nodes of each soft body −α_int m (v − v_rigid), v_rigid the body's rigid motion
   * (translation and rotation), which damps the deformation modes only.
   */
  class MixtureSolver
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
    };

    MixtureSolver(DiscSystem &discs, SoftBodies &soft, std::vector<int> soft_index, Domain &domain,
                  const Settings &settings);

    void initialise();

    /**
     * The whole state the next step needs (discs, soft nodes, domain, nodal forces, tangential
     * springs, broad phase, wall forces, the last contact records, timers), under "mixture/";
     * load() replaces initialise() on a restart.
     */
    void save(Checkpoint &c) const;
    void load(const Checkpoint &c);

    /** One velocity-Verlet step with an affine strain at the given rates (compression positive). */
    void step(double strain_rate_x = 0, double strain_rate_y = 0);

    double time_step() const { return s.time_step; }
    const std::array<double, 4> &wall_forces() const { return wall_force; }
    double wall_stress_xx() const;
    double wall_stress_yy() const;
    double affine_stiffness_xx() const { return stiffness[0]; }
    double affine_stiffness_yy() const { return stiffness[1]; }
    /** Smallest J of the soft bodies at the last force evaluation (≤ 0: an inverted element). */
    double min_jacobian() const { return min_j; }
    std::size_t body_of_min_jacobian() const { return min_j_body; }

    /** Per body: translational + rotational (disc) or Σ ½ m v² over nodes (soft). */
    std::vector<double> kinetic_energies() const;

    /** One contact per body pair (and per body–wall): total force, force-weighted point. */
    ContactNetwork network() const;

    /** Sphericity 4πA/L² of every soft body (in SoftBodies order). */
    std::vector<double> sphericities() const;

    /**
     * Deepest penetration of a soft boundary node into any other body (a disc, or the boundary
     * polygon of another soft body), and of a disc through a soft boundary segment, checked
     * against every other body (no broad phase): the no-pass-through check.
     */
    double max_interpenetration() const;

    /** Tangential springs (key, ξ) for a snapshot. */
    const std::unordered_map<std::uint64_t, double> &histories() const { return history; }

    const BodyPairList &pairs() const { return list; }
    unsigned long n_node_contacts() const { return last_node_contacts; }

    /** Points of the midpoint rule along each boundary segment for soft–disc contacts (boundary_circle.h). */
    static constexpr unsigned int points_per_segment = boundary_circle::default_points_per_segment;

    /** Wall-clock seconds spent in: contacts, soft internal forces, hard walls+damping, integration. */
    std::array<double, 4> timers{};

  private:
    struct Record // one node (or disc–disc) contact, force by body `lo` on body `hi`
    {
      int    lo, hi; // hi < 0: a wall, lo the body
      double x, y, fx, fy, fn, overlap;
    };

    void update_soft_bodies(); // centroids, mean velocities, bounding radii
    void compute_forces();
    void node_against_disc(std::size_t soft_body, std::size_t disc, std::vector<Record> &rec,
                           double &kxx, double &kyy, bool &touched);
    void nodes_against_segments(std::size_t a, std::size_t b, double factor, std::vector<Record> &rec,
                                bool &touched);
    /** The contact law with normal stiffness @p k_normal, the tangential one in the law's ratio. */
    ContactLaw law_with_stiffness(double k_normal) const;
    /** @p law at one contact, its tangential spring @p key carried over from the last step. */
    ContactLaw::Force spring_contact(std::uint64_t key, const ContactLaw &law, double overlap, double vn, double vt,
                                     double m_eff);

    DiscSystem &       discs;
    SoftBodies &       soft;
    std::vector<int>   soft_index;
    std::vector<std::size_t> body_of_soft;
    Domain &           domain;
    Settings           s;

    std::vector<double> bound_x, bound_y, bound_r; // bounding circles of all bodies
    BodyPairList        list;
    std::vector<double> nfx, nfy;                  // forces on soft nodes
    std::unordered_map<std::uint64_t, double> history, new_history;
    std::vector<Record> records;
    std::array<double, 4> wall_force{};
    std::array<double, 2> stiffness{};
    double              min_j = 1;
    std::size_t         min_j_body = 0;
    unsigned long       last_node_contacts = 0;
  };
} // namespace softpack
