// `softpack run`: the scene a parameter file describes (a compression of hard discs or a mixture
// to a jammed state at σ₀, or the single grain), `--validate` and `--print-parameters`.
#include <softpack/app/commands.h>
#include <softpack/app/compression_run.h>
#include <softpack/app/scenes.h>
#include <softpack/base/input_error.h>
#include <softpack/base/mpi.h>
#include <softpack/base/parallel.h>
#include <softpack/base/parameters.h>
#include <softpack/io/checkpoint.h>
#include <softpack/parallel/distributed_run.h>
#include <softpack/parallel/rank_archives.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <stdlib.h>

namespace softpack
{
  namespace
  {
    /**
     * The run on this rank. An unstable state stops the run on every rank at the same check (the
     * decision is taken on the gathered packing): rank 0 says why, every rank ends with 3. Any
     * other error may be this rank's alone while the others wait for it in a collective: it ends
     * every rank (MPI_Abort with main_command's exit code for it), after this rank's @p scratch
     * directory (if any) is removed.
     */
    int ending_every_rank_on_error(const Parameters &p, const std::string &prm_text, const std::string &prm_file,
                                   const std::string &scratch)
    {
      int code = 1;
      try
        {
          return run_compression(p, prm_text, prm_file);
        }
      catch (const RunAborted &e)
        {
          std::cerr << "softpack: run stopped: " << e.what() << std::endl;
          return 3;
        }
      catch (const InputError &e)
        {
          std::cerr << "softpack: error: " << e.what() << std::endl;
          code = 2;
        }
      catch (const std::exception &e)
        {
          std::cerr << "softpack: internal error on rank " << mpi::rank() << ": " << e.what() << std::endl;
        }
      if (!scratch.empty())
        std::filesystem::remove_all(scratch);
      mpi::abort(code);
    }

    /**
     * `mpirun -np K softpack run FILE.prm`, K > 1: one packing across the ranks (parallel/). What
     * cannot run so is refused by rank 0 in one line (exit 2 on every rank) before anything is
     * written. Every rank runs the same loading run (its decisions follow from global sums);
     * rank 0 writes the outputs, the others run it into a scratch directory of their own, removed
     * at the end, with their screen output dropped. Checkpoints are rank 0's file, holding every
     * rank's part (app/run_checkpoints.h); the same number of ranks resumes them.
     */
    int run_on_ranks(Parameters p, const std::string &prm_text, const std::string &prm_file)
    {
      const unsigned int n_ranks = mpi::n_ranks(), rank = mpi::rank();
      std::string        refusal = distributed_run_refusal(p, n_ranks);
      // A checkpoint of another rank count: refused here, in one line, rather than by every rank
      // at once inside the run (which would end the job through MPI_Abort).
      const std::string checkpoint = p.output_directory + "/checkpoint.h5";
      if (refusal.empty() && rank == 0 && p.checkpoint.resume && std::filesystem::exists(checkpoint))
        try
          {
            if (const std::string why = rank_count_mismatch(read_checkpoint(checkpoint)); !why.empty())
              refusal = "cannot resume: " + why + "; set Checkpoint/Resume = never to start anew (the checkpoint "
                        "is then overwritten), or choose another Output directory";
          }
        catch (const InputError &)
          {
            // A damaged checkpoint: the run itself refuses it, naming what is wrong.
          }
      mpi::broadcast(refusal);
      if (!refusal.empty())
        {
          if (rank == 0)
            std::cerr << "softpack: error: " << refusal << std::endl;
          return 2;
        }
      // The cores of each rank as its threads, unless the file says how many.
      const unsigned int cores = mpi::cores_of_this_rank();
      parallel::set_thread_limit(p.n_threads > 0 ? p.n_threads : cores);
      if (rank == 0)
        return ending_every_rank_on_error(p, prm_text, prm_file, "");

      // In $TMPDIR where it is set (a test keeps its ranks' scratch apart from other tests'), else /tmp.
      const char *tmpdir = std::getenv("TMPDIR");
      std::string pattern = std::string(tmpdir && *tmpdir ? tmpdir : "/tmp") + "/softpack-rank-XXXXXX";
      std::vector<char> name(pattern.begin(), pattern.end());
      name.push_back('\0');
      if (!mkdtemp(name.data()))
        throw std::runtime_error("rank " + std::to_string(rank) + " cannot make a scratch directory in " +
                                 pattern.substr(0, pattern.rfind('/')));
      const std::string scratch(name.data());
      struct Remove
      {
        std::string dir;
        ~Remove() { std::filesystem::remove_all(dir); }
      } remove{scratch};
      p.output_directory = scratch;
      p.analysis.enabled = false;
      std::fflush(stdout);
      if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr))
        throw std::runtime_error("rank " + std::to_string(rank) + " cannot silence its screen output");
      return ending_every_rank_on_error(p, prm_text, prm_file, scratch);
    }
  } // namespace

  int run_command(const std::string &prm_file)
  {
    std::string      prm_text;
    const Parameters p = Parameters::read(prm_file, &prm_text);
    if (!p.sweep.entries.empty())
      throw InputError(std::filesystem::path(prm_file).filename().string() +
                       ": the entry 'Sweep/Entries' is set, so this file describes a study: run it with "
                       "`softpack sweep FILE.prm` (or empty 'Sweep/Entries' for one run)");
    if (mpi::n_ranks() > 1)
      return run_on_ranks(p, prm_text, prm_file);
    parallel::set_thread_limit(p.n_threads);
    if (p.scene == "single grain")
      return run_single_grain(p);
    return run_compression(p, prm_text, prm_file);
  }

  int end_of_run_analysis(const Parameters &p, const std::string &dir, const bool jammed)
  {
    std::fflush(stdout);
    if (!p.analysis.enabled || !jammed)
      return 0;
    char threshold[32];
    std::snprintf(threshold, sizeof threshold, "%.17g", p.analysis.force_threshold);
    std::vector<std::string> args{dir + "/final.h5", "-o", dir, "--force-threshold", threshold};
    if (p.output.testing)
      args.push_back("--no-figures");
    return analyse_command(args);
  }

  int validate_command(const std::string &prm_file)
  {
    Parameters::read(prm_file);
    std::cout << prm_file << ": valid" << std::endl;
    return 0;
  }

  int print_parameters_command()
  {
    Parameters::print_manual(std::cout);
    return 0;
  }
} // namespace softpack
