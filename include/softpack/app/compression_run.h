#pragma once

#include <memory>
#include <string>

namespace softpack
{
  struct Parameters;
  struct DiscSystem;
  class PackingSolver;
  class JsonObject;

  /**
   * @brief A packing set up for the compression protocol: the bodies and their solver, owned
   * together, and what the run reports of them beside the common measurements (a LoadingRun,
   * app/loading_protocol.h, owns it). The hard-disc and the mixture scene
   * (app/hard_disc_scene.cc, app/mixture_scene.cc) differ only here.
   */
  class CompressionScene
  {
  public:
    virtual ~CompressionScene() = default;

    virtual PackingSolver &solver() = 0;

    /** Neighbour lists and forces of the initial state (not called on a resume: load() is). */
    virtual void start() = 0;

    /** The run's first line (scene, models, time step). */
    virtual std::string banner(const std::string &prm_file) const = 0;

    /** The entries of summary.json particular to the scene (its time steps, its models). */
    virtual void add_details(JsonObject &summary) const = 0;

    double        critical_time_step = 0;
    unsigned long first_step = 0; // where the run starts: a saved state's step and time
    double        first_time = 0;
  };

  /** Hard discs from a random gas or Compression/Initial state. */
  std::unique_ptr<CompressionScene> make_hard_disc_scene(const Parameters &p);
  /** Hard discs and soft FE bodies (Soft fraction > 0) from a random gas. */
  std::unique_ptr<CompressionScene> make_mixture_scene(const Parameters &p);

  /**
   * Throws InputError if the periodic cell these bodies fill at φ = 1 (the smallest a compression
   * can reach) is narrower than twice the neighbour search's largest pair distance (two largest
   * diameters plus two skins), where the minimum image is ambiguous. @p bodies names them in the
   * message ("discs", "bodies"). Both scenes check it before a periodic run.
   */
  void check_periodic_cell_size(const DiscSystem &discs, const Parameters &p, const std::string &bodies);

  class LoadingProtocol;

  /**
   * SPEC §2's protocol, `isotropic compression`, the built-in loading protocol (registered in
   * loading_protocols(), app/loading_protocol.h): affine compression and the stress servo, the
   * jamming check, a loose stage and FIRE as options.
   */
  std::unique_ptr<LoadingProtocol> make_isotropic_compression(const Parameters &p);

  /**
   * A packing run, the same as run_loading() (app/loading_protocol.h): the protocol that
   * Compression/Loading protocol names (isotropic compression by default), with the stability
   * and jamming checks, the time series, ParaView frames, progress with an ETA and checkpoints
   * (resumed if Checkpoint/Resume finds one); at the end final.h5, summary.json and the cell
   * analysis. An unstable run stops with its last good state in last_good.h5.
   * Returns the exit code.
   */
  int run_compression(const Parameters &p, const std::string &prm_text, const std::string &prm_file);
} // namespace softpack
