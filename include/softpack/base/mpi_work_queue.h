#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

namespace softpack::mpi
{
  /**
   * @brief Jobs 0 … n−1 shared among the MPI ranks, each taken by whichever rank is free first.
   *
   * Rank 0 holds the counter: a rank with a free slot asks it for the next job, and tells it when
   * a job has ended. Every call returns at once, so that a rank watches its child processes
   * between calls; rank 0 answers in serve(), which it calls as often as it looks at its own
   * children (a sweep: every few tens of milliseconds). Plain MPI point-to-point messages, rank 0
   * a worker too. Without MPI (one rank) it is a counter.
   */
  class WorkQueue
  {
  public:
    /** What rank 0 learns: job @p job was handed to rank @p rank, or ended there. */
    struct Event
    {
      enum Kind
      {
        taken,
        ended
      } kind;
      std::size_t  job;
      unsigned int rank;
      int          exit_code; // ended only
      double       seconds;   // ended only
    };

    explicit WorkQueue(std::size_t n_jobs);
    /** Withdraws an unanswered request (an interrupted sweep). */
    ~WorkQueue();
    WorkQueue(const WorkQueue &)            = delete;
    WorkQueue &operator=(const WorkQueue &) = delete;

    /** The next job for this rank if one is ready; std::nullopt while rank 0 has not answered
     * yet, or when none is left (then exhausted()). */
    std::optional<std::size_t> take();

    /** This rank will be given no more jobs. */
    bool exhausted() const { return no_more; }

    /** Tells rank 0 that @p job, taken by this rank, ended. */
    void report(std::size_t job, int exit_code, double seconds);

    /** Rank 0: answers the waiting requests and returns every event since the last call, its
     * own take() and report() included, in the order it saw them. Other ranks: nothing. */
    std::vector<Event> serve();

    /** Rank 0: every job handed out and reported, and every rank told that none is left. Other
     * ranks: exhausted(). */
    bool all_done() const;

  private:
    std::size_t        n_jobs;
    std::size_t        next = 0;          // rank 0: the next job to hand out
    std::size_t        n_ended = 0;       // rank 0: jobs reported ended
    unsigned int       n_ranks_told = 0;  // rank 0: other ranks told that none is left
    bool               no_more = false;
    struct Request; // other ranks: the request waiting for its answer (an MPI_Request)
    std::unique_ptr<Request> request;
    std::vector<Event> events;            // rank 0: since the last serve()
  };
} // namespace softpack::mpi
