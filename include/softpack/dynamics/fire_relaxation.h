#pragma once

namespace softpack
{
  class PackingSolver;
  class StateArchive;

  /**
   * @brief FIRE, the fast inertial relaxation engine (Bitzek, Koskinen, Gähler, Moseler &
   * Gumbsch, PRL 97 (2006) 170201), at the solver's fixed time step: after each step, while the
   * forces do work on the velocities (P = F·v > 0), the velocity is turned towards the force,
   * v ← (1 − α) v + α |v| F̂; as soon as they do not (P ≤ 0, the packing has passed a valley
   * floor), every velocity is set to zero and α restarts. Norms are in the mass metric, so discs,
   * their rotations and soft-body nodes are steered alike (velocity_power.h).
   *
   * FIRE's time-step growth is left out: the step is at the explicit stability limit already.
   * α decays by f_α after N_min steps downhill, as in the paper (α₀ = 0.1, f_α = 0.99, N_min = 5).
   *
   * Steering can be paused (the jamming criterion is judged on unsteered dynamics, see
   * app/compression_run.cc); its state is part of a checkpoint so that a resumed run takes the
   * same steps.
   */
  class FireRelaxation
  {
  public:
    static constexpr double       alpha_start = 0.1;
    static constexpr double       alpha_decay = 0.99;
    static constexpr unsigned int n_min       = 5;

    /** Steers @p solver's velocities after a step (nothing while paused). */
    void steer(PackingSolver &solver);

    bool paused = false;
    /** How often the velocities were zeroed (for the run's summary). */
    unsigned long n_stops() const { return stops; }

    void save(StateArchive &archive) const;
    void load(const StateArchive &archive);

  private:
    double        alpha      = alpha_start;
    unsigned long n_downhill = 0;
    unsigned long stops      = 0;
  };
} // namespace softpack
