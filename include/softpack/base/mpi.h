#pragma once

#include <string>
#include <vector>

namespace softpack
{
  /**
   * @brief MPI as softpack uses it: started only when a launcher (mpirun, srun) started this
   * process, so that a plain `softpack ...` neither pays for MPI_Init nor depends on it; then the
   * world's size and this process's rank, and the few collectives the commands need. Nothing here
   * names an MPI type: <mpi.h> stays in the .cc.
   */
  namespace mpi
  {
    /** True if a launcher started this process (Open MPI's OMPI_COMM_WORLD_SIZE or PMIx's
     * PMIX_RANK in the environment). */
    bool launched_by_mpirun();

    /**
     * @brief MPI's lifetime: the constructor initialises MPI if launched_by_mpirun() and MPI is not
     * running yet, the destructor finalises what it initialised. One per program, around main.
     */
    class Session
    {
    public:
      Session();
      ~Session();
      Session(const Session &)            = delete;
      Session &operator=(const Session &) = delete;

    private:
      bool initialised_here = false;
    };

    /** The number of MPI processes; 1 without MPI. */
    unsigned int n_ranks();

    /** This process's rank; 0 without MPI. */
    unsigned int rank();

    /** The first rank whose @p ok is false, n_ranks() if none (collective): after a step that
     * may fail on any rank, so that one rank reports and every rank stops. */
    unsigned int first_failed(bool ok);

    /** Ends every rank of the job with @p exit_code (MPI_Abort; without MPI, std::exit): for an
     * error on one rank once the ranks work together, where the others would wait for it. */
    [[noreturn]] void abort(int exit_code);

    /** Rank 0's @p values on every rank (collective; unchanged without MPI). */
    void broadcast(std::vector<long long> &values);
    /** Rank 0's @p text on every rank (collective; unchanged without MPI). */
    void broadcast(std::string &text);

    /**
     * The cores this rank may give its child processes: the CPUs of its affinity mask (mpirun
     * binds a rank to a core or a socket unless told `--bind-to none`, and children inherit the
     * mask), divided among the ranks of its node whose masks overlap it. Collective under MPI;
     * without MPI, every core of the machine.
     */
    unsigned int cores_of_this_rank();

    /**
     * This process's environment without the variables of the MPI launcher (OMPI_*, PMIX_*, ...),
     * as "NAME=value" strings: a child started with it is a process of its own, not a rank.
     */
    std::vector<std::string> environment_without_launcher();
  } // namespace mpi
} // namespace softpack
