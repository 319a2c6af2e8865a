#pragma once

#include <string>

namespace softpack
{
  struct Parameters;

  /** One soft disc compressed by four rigid frictionless walls (SPEC §7): single_grain.csv. */
  int run_single_grain(const Parameters &p);
  /** The cell analysis of a jammed run's final.h5 (Analysis subsection); returns the exit code. */
  int end_of_run_analysis(const Parameters &p, const std::string &output_directory, bool jammed);
} // namespace softpack
