#pragma once

#include <softpack/analysis/contact_network.h>
#include <softpack/analysis/packing_metrics.h>
#include <softpack/app/run_checkpoints.h>
#include <softpack/base/named_registry.h>
#include <softpack/dynamics/jamming_criterion.h>
#include <softpack/dynamics/stress_servo.h>

#include <memory>
#include <string>
#include <utility>

namespace softpack
{
  struct Parameters;
  class PackingSolver;
  class CompressionScene;
  class JsonObject;
  class LoadingProtocol;

  /**
   * @brief A run of a packing (Scene = isotropic compression: hard discs or a mixture) under a
   * loading protocol: the scene and its solver, and every piece of the run loop that does not
   * depend on what the walls do: stepping, the stress servo and the jamming criterion built from
   * the Compression entries, the measurements at checks, the time series, ParaView frames,
   * progress lines, checkpoints, the fall-back on the last good state, and the final outputs.
   *
   * A LoadingProtocol assembles these in its run(); `softpack run` (run_loading() below) makes
   * the LoadingRun, the protocol by the name in Compression/Loading protocol, calls
   * LoadingRun::start(), LoadingProtocol::run() and LoadingRun::finish().
   *
   * Its loop, in the form of the built-in isotropic compression (app/compression_run.cc):
   * @code
   * const StressServo servo = run.servo(sigma, run.parameters().compression.max_strain_rate);
   * while (run.state().step < run.last_step())
   *   {
   *     const auto [rx, ry] = run.servo_rates(servo);
   *     run.step(rx, ry);                 // one solver step under the affine strain rates
   *     if (!run.at_check())              // Check interval, Time series interval, the last step
   *       continue;
   *     const auto jam = run.measure(run.criterion(sigma)); // network, metrics, stability
   *     run.record();                     // a time-series row and a ParaView frame, where due
   *     if (jam.jammed)
   *       break;
   *     run.write_checkpoint_if_due(*this);
   *   }
   * @endcode
   */
  class LoadingRun
  {
  public:
    /**
     * A checkpoint to resume from (Checkpoint/Resume) and the scene, both checked before
     * anything is written; then the output directory is created. Throws InputError.
     */
    LoadingRun(const Parameters &p, const std::string &prm_text, const std::string &prm_file);
    ~LoadingRun();
    LoadingRun(const LoadingRun &) = delete;
    LoadingRun &operator=(const LoadingRun &) = delete;

    /**
     * The initial state (or the resumed checkpoint's, with @p protocol's part of it: load()), the
     * time series, the banner and the first ParaView frame (or the line that says where the run
     * resumes, with protocol.describe()).
     */
    void start(LoadingProtocol &protocol);

    /**
     * The final state: final.h5, the last ParaView frame, summary.json (with protocol.add_summary()),
     * the figures on screen and the cell analysis; the checkpoint goes. `jammed` is SPEC §2's
     * criterion at Compression/Confining pressure (false with Wall control = fixed).
     * Returns the exit code.
     */
    int finish(const LoadingProtocol &protocol);

    /** @name What the run is */
    /** @{ */
    const Parameters &   parameters() const;
    PackingSolver &      solver();
    const PackingSolver &solver() const;
    const std::string &  output_directory() const;
    /** The checkpoint the run resumes from, nullptr on a fresh start. */
    const StateArchive *resumed_from() const;
    /** step, time, the strain rates of the last step, the largest rate (the inertial number), ... */
    RunState &      state();
    const RunState &state() const;
    double          time_step() const;
    /** The scene's first step (a saved state's) and first + Time integration/Maximum number of steps. */
    unsigned long first_step() const;
    unsigned long last_step() const;
    /** Compression/Confining pressure σ₀, the scale of the time series' stresses. */
    double confining_pressure() const;
    /** (σ_xx + σ_yy)/2 from the walls now. */
    double wall_pressure() const;
    /** Whether the Compression/Wall control is stress (the walls may move). */
    bool stress_control() const;
    /** @} */

    /** @name Stepping */
    /** @{ */
    /**
     * The servo toward @p target_stress at most at @p max_strain_rate, with the Compression
     * entries' gain and dead band (half the Stress tolerance).
     */
    StressServo servo(double target_stress, double max_strain_rate) const;
    /** The strain rates (x, y) that @p servo asks for now, from the wall stresses and stiffnesses. */
    std::pair<double, double> servo_rates(const StressServo &servo) const;
    /** One solver step at the strain rates (compression positive): step, time and rates advance. */
    void step(double strain_rate_x, double strain_rate_y);
    /**
     * At every Soft bodies/Step check interval-th step: the soft step of the bodies as deformed
     * now (PackingSolver::soft_step_limit()), and the run's step lowered to it where it is
     * smaller (said on the terminal, counted in summary.json's time_step_lowerings). A protocol
     * whose steps are counted in advance (the shear's strain per step) does not call it.
     */
    void check_soft_step();
    /**
     * A gas at rest at the start (not on a resume, and only with Compression/Skip contact-free
     * stage): its compression under @p servo in one go to a few steps before the first contact
     * (gas_compression.h). @p loaded: its rate counts in the reported inertial number.
     * Returns the steps skipped (0: none).
     */
    unsigned long skip_contact_free_stage(const StressServo &servo, bool loaded);
    /** @} */

    /** @name Checks */
    /** @{ */
    /** The jamming criterion at @p target_stress with the Compression entries' tolerances. */
    JammingCriterion criterion(double target_stress) const;
    /** Whether the step just taken is a check: Check interval, Time series interval or the last step. */
    bool at_check() const;
    /**
     * At a check: the contact network and the packing metrics now, the criterion's verdict, and
     * the stability check. An unstable state ends the run: the last good state goes to
     * last_good.h5 and RunAborted is thrown; a stable one becomes the last good state.
     */
    const JammingCriterion::State &measure(const JammingCriterion &criterion);
    const ContactNetwork &         network() const;
    const PackingMetrics &         metrics() const;
    /** The verdict of the last measure() (of the criterion it was given). */
    const JammingCriterion::State &jamming() const;
    /** @} */

    /** @name Outputs */
    /** @{ */
    /** After measure(): a time-series row (Time series interval) and a ParaView frame, where due. */
    void record();
    /** Whether a progress line is due (never when Output/Testing). */
    bool progress_due() const;
    /** The progress line (step, φ, wall stresses, KE/KE*, z̄, @p stage) with an ETA (< 0: unknown). */
    void print_progress(const std::string &stage, double eta_seconds);
    /** Steps per wall second since stepping began, and the wall seconds so far. */
    double steps_per_second() const;
    double elapsed_seconds() const;
    /** A checkpoint (the solver, @p protocol's save(), the run state) where one is due. */
    void write_checkpoint_if_due(const LoadingProtocol &protocol);
    /** The state now as a snapshot (the layout of final.h5, with the run's parameters) at @p path. */
    void write_state(const std::string &path) const;
    /** @} */

  private:
    struct Impl;
    std::unique_ptr<Impl> impl;
  };

  /**
   * @brief What the walls do to a packing from its start to its end: the extension point chosen
   * by name in Compression/Loading protocol (doc/extending-loading-protocols.md).
   *
   * The built-in `isotropic compression` (SPEC §2, app/compression_run.cc) is registered in
   * loading_protocols() the same way a user's protocol is.
   */
  class LoadingProtocol
  {
  public:
    virtual ~LoadingProtocol() = default;

    /**
     * Steps the run from where LoadingRun::start() left it (step state().step, possibly a
     * resumed checkpoint's) to the protocol's end, at most to run.last_step().
     */
    virtual void run(LoadingRun &run) = 0;

    /** The protocol's own state, saved with each checkpoint and loaded on a resume. */
    virtual void save(StateArchive &) const {}
    virtual void load(const StateArchive &) {}

    /** Where in the protocol the run is ("loaded stage"), for the line of a resume; "" for none. */
    virtual std::string describe(const LoadingRun &) const { return ""; }

    /** The protocol's entries of summary.json (after contact_free_steps_skipped). */
    virtual void add_summary(JsonObject &, const LoadingRun &) const {}
  };

  /**
   * The registry of loading protocols, made from the parameters of the run; `isotropic
   * compression` is added on first use. A program adds its own before it reads a prm file.
   */
  NamedRegistry<LoadingProtocol, Parameters> &loading_protocols();

  /**
   * A packing run under the protocol Compression/Loading protocol names: LoadingRun, then the
   * protocol's run(), then finish(). Returns the exit code.
   */
  int run_loading(const Parameters &p, const std::string &prm_text, const std::string &prm_file);
} // namespace softpack
