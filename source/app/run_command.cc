// `softpack run`: the scene a parameter file describes (a compression of hard discs or a mixture
// to a jammed state at σ₀, or the single grain), `--validate` and `--print-parameters`.
#include <softpack/app/commands.h>
#include <softpack/app/compression_run.h>
#include <softpack/app/scenes.h>
#include <softpack/base/input_error.h>
#include <softpack/base/parallel.h>
#include <softpack/base/parameters.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace softpack
{
  int run_command(const std::string &prm_file)
  {
    std::string      prm_text;
    const Parameters p = Parameters::read(prm_file, &prm_text);
    if (!p.sweep.entries.empty())
      throw InputError(std::filesystem::path(prm_file).filename().string() +
                       ": the entry 'Sweep/Entries' is set, so this file describes a study: run it with "
                       "`softpack sweep FILE.prm` (or empty 'Sweep/Entries' for one run)");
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
