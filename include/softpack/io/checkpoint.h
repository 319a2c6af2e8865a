#pragma once

#include <softpack/base/state_archive.h>

#include <string>

namespace softpack
{
  /**
   * @brief Checkpoints: a StateArchive in HDF5 (`checkpoint.h5`), so that a run continues from it
   * bit for bit.
   *
   * The file holds one dataset per name (float64, int64 or a string of bytes), an index of them
   * and the attribute format = "softpack-checkpoint". Writing goes through PATH.tmp, flushed to
   * disk, then renamed: a kill at any moment leaves the previous checkpoint or the new one, never
   * a partial file.
   */
  void write_checkpoint(const StateArchive &archive, const std::string &path);

  /** Reads a checkpoint; throws InputError if the file is not a complete softpack checkpoint. */
  StateArchive read_checkpoint(const std::string &path);
} // namespace softpack
