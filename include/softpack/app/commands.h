#pragma once

#include <string>
#include <vector>

namespace softpack
{
  /**
   * The softpack program: @p args are its arguments (without the program's name). Dispatches to
   * the commands below and maps what ends them to the exit code: 0 done, 2 bad input (InputError:
   * one line "softpack: error: ..." on stderr), 3 a run stopped (RunAborted), 1 an internal error
   * (any other exception: a bug), 2 with the usage for arguments it does not understand.
   */
  int main_command(const std::vector<std::string> &args);

  /** `softpack run FILE.prm`: the scene the file describes; returns the exit code. */
  int run_command(const std::string &prm_file);

  /** `softpack sweep FILE.prm`: one run per combination of Sweep/Entries, resumable, sweep.csv. */
  int sweep_command(const std::string &prm_file);

  /** `softpack export SNAPSHOT.h5 DIR`: the network as particles.csv and contacts.csv. */
  int export_command(const std::string &snapshot, const std::string &directory);

  /** `softpack analyse SNAPSHOT.h5 | --particles P.csv --contacts C.csv [...]`: the cell
   * analysis of SPEC §4–5; @p args are the arguments after `analyse`. */
  int analyse_command(const std::vector<std::string> &args);

  /** `softpack --validate FILE.prm`. */
  int validate_command(const std::string &prm_file);

  /** `softpack --print-parameters`. */
  int print_parameters_command();
} // namespace softpack
