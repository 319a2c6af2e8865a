#pragma once

#include <softpack/base/state_archive.h>

#include <string>

namespace softpack
{
  /**
   * @brief The ranks' own parts of a checkpoint: under MPI a checkpoint is one file, written by
   * rank 0, that holds beside the state every rank shares (the whole packing, the run) each
   * rank's own part (its discs, lists and halo), so that the same number of ranks resumes bit
   * for bit.
   *
   * A solver puts its rank's part under rank_archive_local (every rank, into its own archive);
   * before writing, gather_rank_archives() moves every rank's part into rank 0's archive as
   * "mpi/rank<k>/..."; after reading, take_rank_archive() gives each rank its own part back under
   * rank_archive_local.
   */
  inline const std::string rank_archive_local = "mpi/local/";

  /**
   * Collective: every rank's rank_archive_local entries into rank 0's @p archive as
   * "mpi/rank<k>/..." (its own included) with "mpi/n_ranks"; the local entries leave the
   * archive on every rank. Without MPI: the one part becomes "mpi/rank0/...".
   */
  void gather_rank_archives(StateArchive &archive);

  /** The number of ranks that wrote @p archive: its "mpi/n_ranks", 1 for a run without MPI. */
  unsigned int n_ranks_of(const StateArchive &archive);

  /** Why this run (its number of ranks) cannot resume from @p archive; "" if it can. */
  std::string rank_count_mismatch(const StateArchive &archive);

  /**
   * This rank's "mpi/rank<me>/..." entries of a read @p archive as rank_archive_local, the other
   * ranks' parts dropped. Throws InputError if the archive was written on another number of
   * ranks than this run has (rank_count_mismatch()).
   */
  void take_rank_archive(StateArchive &archive);
} // namespace softpack
