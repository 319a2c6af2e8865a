#pragma once

#include <softpack/base/state_archive.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace softpack
{
  struct Parameters;

  /** @brief What a compression run's step loop carries beside its solver, saved in every checkpoint. */
  struct RunState
  {
    unsigned long       step = 0;
    double              time = 0, rate_x = 0, rate_y = 0, max_rate = 0;
    double              wall_seconds = 0;  // spent so far, by this process and those it resumes
    std::vector<double> paraview_frames;   // times of the frames written
    unsigned long       skipped_steps = 0; // of the contact-free stage, taken in one go at the start
    bool                loose         = false; // in the loose stage (Compression/Loose strain rate)
    unsigned long       loose_steps   = 0;     // steps the loose stage took, once it is over
    bool                relaxing      = false; // FIRE on (Compression/Relaxation)
    unsigned long       step_lowerings = 0;    // times the soft step was lowered for deformed bodies
  };

  /**
   * @brief Checkpoints of a compression run, shared by the hard-disc and the mixture run:
   * when one is due (Checkpoint/Interval, Checkpoint/Step interval), writing it as
   * OUTPUT/checkpoint.h5 with the run state and the effective parameters, and, at the start,
   * finding the one to resume from (Checkpoint/Resume).
   */
  class RunCheckpoints
  {
  public:
    RunCheckpoints(const Parameters &p, const std::string &prm_text);

    /**
     * With Resume = auto, the checkpoint in the output directory, if there is one. Throws
     * InputError, before anything is written, if it cannot be read or if its parameters differ
     * from this run's (the message names the first entry that differs). Step intervals count
     * on from the checkpoint's step.
     */
    std::optional<StateArchive> find();

    /** The run state a checkpoint holds. */
    static RunState run_state(const StateArchive &c);

    /** Whether a checkpoint is due after @p step (never at or after the last step). */
    bool due(unsigned long step, unsigned long last_step) const;

    /** Adds the run state and the parameters to @p c and writes it atomically. */
    void write(StateArchive &c, const RunState &s);

    /** The run is over (its final state written): its checkpoint goes (and a temporary one a kill left). */
    void finished() const;

    const std::string &path() const { return file; }

  private:
    std::string   file, prm_text;
    double        interval;
    unsigned long step_interval;
    bool          resume, verbose;
    unsigned long last_step_written = 0;
    std::chrono::steady_clock::time_point last_written;
  };

  /**
   * The first entry ("Subsection/Name") whose value differs between two effective prm texts
   * (ShortPRM), the entries a resumed run may change aside, and both values; "" if none.
   */
  std::string first_parameter_difference(const std::string &saved, const std::string &current);
} // namespace softpack
