#pragma once

#include <string>

namespace softpack
{
  /** `softpack run FILE.prm`: the scene the file describes; returns the exit code. */
  int run_command(const std::string &prm_file);

  /** `softpack export SNAPSHOT.h5 DIR`: the network as particles.csv and contacts.csv. */
  int export_command(const std::string &snapshot, const std::string &directory);

  /** `softpack --validate FILE.prm`. */
  int validate_command(const std::string &prm_file);

  /** `softpack --print-parameters`. */
  int print_parameters_command();
} // namespace softpack
