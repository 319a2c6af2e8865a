#pragma once

#include <string>

namespace softpack
{
  /**
   * @brief The folder of softpack's python scripts (plot_analysis.py, …), for the figures of
   * `softpack analyse`.
   *
   * In order: the environment variable SOFTPACK_SCRIPTS_DIR if set; the installed folder
   * (share/softpack/scripts, found relative to the loaded libsoftpack.so, so an install moved
   * as a whole still finds it); else the source tree the library was built from.
   */
  std::string scripts_directory();
} // namespace softpack
