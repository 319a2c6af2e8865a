#pragma once

#include <string>

namespace softpack
{
  /**
   * @brief Why @p dir cannot be made a directory to write into, or "" if it can: it (or one of
   * its parents) is an existing file that is not a directory. Asks the file system only, creates
   * nothing; for checking a parameter before a run touches anything.
   */
  std::string output_directory_problem(const std::string &dir);

  /**
   * @brief Creates @p dir and its missing parents (nothing if it is a directory already).
   * Throws InputError, one line naming @p dir and the reason, if it cannot: an existing file of
   * that name or a parent that is a file, no permission, a full or read-only disk.
   */
  void create_output_directory(const std::string &dir);
} // namespace softpack
