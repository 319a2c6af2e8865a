#include <softpack/base/mpi.h>

#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <thread>

#include <sched.h>

extern char **environ;

namespace softpack::mpi
{
  namespace
  {
    bool started_here = false; // this process called MPI_Init

    bool running()
    {
      int initialised = 0, finalised = 0;
      MPI_Initialized(&initialised);
      MPI_Finalized(&finalised);
      return initialised && !finalised;
    }
  } // namespace

  // Open MPI's mpirun sets OMPI_COMM_WORLD_SIZE; srun and other PMIx launchers set PMIX_RANK.
  // Without either, MPI_Init would make a singleton: slower to start (it forks a helper daemon)
  // and of no use, so a plain `softpack ...` never calls it.
  bool launched_by_mpirun()
  {
    return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr;
  }

  Session::Session()
  {
    if (!launched_by_mpirun() || running())
      return;
    // Only the main thread calls MPI; the runs' threads are in their own processes.
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    initialised_here = started_here = true;
  }

  Session::~Session()
  {
    if (initialised_here && running())
      MPI_Finalize();
  }

  unsigned int n_ranks()
  {
    if (!running())
      return 1;
    int n = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &n);
    return n;
  }

  unsigned int rank()
  {
    if (!running())
      return 0;
    int r = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
  }

  unsigned int first_failed(const bool ok)
  {
    if (!running())
      return ok ? 1 : 0;
    int mine = ok ? static_cast<int>(n_ranks()) : static_cast<int>(rank()), first = 0;
    MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return first;
  }

  void abort(const int exit_code)
  {
    if (running())
      MPI_Abort(MPI_COMM_WORLD, exit_code);
    std::exit(exit_code);
  }

  void broadcast(std::vector<long long> &values)
  {
    if (!running())
      return;
    long long n = values.size();
    MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    values.resize(n);
    MPI_Bcast(values.data(), static_cast<int>(n), MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  }

  void broadcast(std::string &text)
  {
    if (!running())
      return;
    long long n = text.size();
    MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    text.resize(n);
    MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
  }

  unsigned int cores_of_this_rank()
  {
    if (!running())
      return std::thread::hardware_concurrency();
    cpu_set_t mine;
    CPU_ZERO(&mine);
    if (sched_getaffinity(0, sizeof mine, &mine) != 0)
      return std::thread::hardware_concurrency();
    // The ranks of this node, and how many of them may run on the same CPUs as this one.
    MPI_Comm node;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
    int n_local = 1;
    MPI_Comm_size(node, &n_local);
    std::vector<cpu_set_t> masks(n_local);
    MPI_Allgather(&mine, sizeof mine, MPI_BYTE, masks.data(), sizeof mine, MPI_BYTE, node);
    MPI_Comm_free(&node);
    unsigned int sharing = 0;
    for (auto &m : masks)
      {
        cpu_set_t both;
        CPU_AND(&both, &m, &mine);
        sharing += CPU_COUNT(&both) > 0;
      }
    return std::max(1u, static_cast<unsigned int>(CPU_COUNT(&mine)) / std::max(1u, sharing));
  }

  std::vector<std::string> environment_without_launcher()
  {
    static const char *prefixes[] = {"OMPI_", "OPAL_", "ORTE_", "PRTE_", "PMIX_", "PMI_"};
    std::vector<std::string> kept;
    for (char **e = environ; *e; ++e)
      if (std::none_of(std::begin(prefixes), std::end(prefixes),
                       [&](const char *p) { return std::strncmp(*e, p, std::strlen(p)) == 0; }))
        kept.emplace_back(*e);
    return kept;
  }
} // namespace softpack::mpi

// LeakSanitizer (scripts/sanitize.sh) asks this at exit. A process that started MPI is not
// checked: Open MPI unloads its components in MPI_Finalize, and what they allocated in MPI_Init
// is then reported from modules without a name, which no suppression can match. Every process
// without MPI (all but the ranks of an mpirun) is checked as before.
extern "C" int __lsan_is_turned_off()
{
  return softpack::mpi::started_here;
}
