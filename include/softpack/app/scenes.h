#pragma once

#include <string>

namespace softpack
{
  struct Parameters;

  /** A packing from a gas (or a saved state) to jammed at σ₀ (SPEC §2). */
  int run_isotropic_compression(const Parameters &p, const std::string &prm_text, const std::string &prm_file);

  /** A mixture (Soft fraction > 0) from a gas to jammed at σ₀: hard discs and soft FE bodies. */
  int run_mixture_compression(const Parameters &p, const std::string &prm_text, const std::string &prm_file);

  /** One soft disc compressed by four rigid frictionless walls (SPEC §7): single_grain.csv. */
  int run_single_grain(const Parameters &p);
  /** The cell analysis of a jammed run's final.h5 (Analysis subsection); returns the exit code. */
  int end_of_run_analysis(const Parameters &p, const std::string &output_directory, bool jammed);
} // namespace softpack
