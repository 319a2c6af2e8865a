#include <softpack/base/mpi.h>
#include <softpack/base/mpi_work_queue.h>

#include <mpi.h>

namespace softpack::mpi
{
  namespace
  {
    // A rank's message to rank 0: {ask, -, -, -} or {ended, job, exit code, seconds}.
    constexpr int    to_root = 7101, to_rank = 7102;
    constexpr double ask = 0, ended = 1;
  } // namespace

  struct WorkQueue::Request
  {
    MPI_Request request = MPI_REQUEST_NULL;
    long long   answer  = -1; // the job, or -1: none left
  };

  WorkQueue::WorkQueue(const std::size_t n_jobs)
    : n_jobs(n_jobs)
  {}

  WorkQueue::~WorkQueue()
  {
    if (request && request->request != MPI_REQUEST_NULL)
      {
        MPI_Cancel(&request->request);
        MPI_Wait(&request->request, MPI_STATUS_IGNORE);
      }
  }

  std::optional<std::size_t> WorkQueue::take()
  {
    if (no_more)
      return std::nullopt;
    if (rank() == 0)
      {
        if (next == n_jobs)
          {
            no_more = true;
            return std::nullopt;
          }
        events.push_back({Event::taken, next, 0, 0, 0});
        return next++;
      }
    if (!request)
      {
        const double message[4] = {ask, 0, 0, 0};
        MPI_Send(message, 4, MPI_DOUBLE, 0, to_root, MPI_COMM_WORLD);
        request = std::make_unique<Request>();
        MPI_Irecv(&request->answer, 1, MPI_LONG_LONG, 0, to_rank, MPI_COMM_WORLD, &request->request);
      }
    int answered = 0;
    MPI_Test(&request->request, &answered, MPI_STATUS_IGNORE);
    if (!answered)
      return std::nullopt;
    const long long job = request->answer;
    request.reset();
    if (job < 0)
      {
        no_more = true;
        return std::nullopt;
      }
    return job;
  }

  void WorkQueue::report(const std::size_t job, const int exit_code, const double seconds)
  {
    if (rank() == 0)
      {
        events.push_back({Event::ended, job, 0, exit_code, seconds});
        ++n_ended;
        return;
      }
    const double message[4] = {ended, static_cast<double>(job), static_cast<double>(exit_code), seconds};
    MPI_Send(message, 4, MPI_DOUBLE, 0, to_root, MPI_COMM_WORLD);
  }

  std::vector<WorkQueue::Event> WorkQueue::serve()
  {
    if (rank() != 0)
      return {};
    for (int waiting = 1; n_ranks() > 1;)
      {
        MPI_Status status;
        MPI_Iprobe(MPI_ANY_SOURCE, to_root, MPI_COMM_WORLD, &waiting, &status);
        if (!waiting)
          break;
        double message[4];
        MPI_Recv(message, 4, MPI_DOUBLE, status.MPI_SOURCE, to_root, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        const unsigned int from = status.MPI_SOURCE;
        if (message[0] == ask)
          {
            const long long job = next < n_jobs ? static_cast<long long>(next++) : -1;
            MPI_Send(&job, 1, MPI_LONG_LONG, from, to_rank, MPI_COMM_WORLD);
            if (job >= 0)
              events.push_back({Event::taken, static_cast<std::size_t>(job), from, 0, 0});
            else
              ++n_ranks_told;
          }
        else
          {
            events.push_back({Event::ended, static_cast<std::size_t>(message[1]), from,
                              static_cast<int>(message[2]), message[3]});
            ++n_ended;
          }
      }
    std::vector<Event> seen;
    seen.swap(events);
    return seen;
  }

  bool WorkQueue::all_done() const
  {
    if (rank() != 0)
      return no_more;
    return next == n_jobs && n_ended == n_jobs && n_ranks_told + 1 == n_ranks();
  }
} // namespace softpack::mpi
