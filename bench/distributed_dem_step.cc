// The step of the hard-disc DEM on MPI ranks against the serial one, in one binary on the same
// state (a final.h5 between walls or in a periodic cell, given as argument; e.g. a jammed
// prm/hard_discs.prm or prm/periodic_hard_discs.prm): walls (or cell) fixed, `steps` steps of DemSolver (rank 0 only, alone) and of DistributedDemSolver on every
// rank. On 1 rank it measures what the distributed machinery costs without any message
// (every chunk of the sums is then the rank's); on K ranks, the whole. The states must
// agree bit for bit at the end. One thread per rank. With `by-x` the discs are first numbered
// by x (both solvers), so that the chunks of the serial sums lie on one rank each but at the
// parts' edges: what a packing numbered in space would send (a generated packing's ids are
// random in space, so on 2 ranks or more every chunk straddles them).
// Build: cmake --build build --target distributed_dem_step
// Run:   mpirun -np K build/bench/distributed_dem_step FINAL.h5 [steps] [by-x]
#include <softpack/base/mpi.h>
#include <softpack/base/parallel.h>
#include <softpack/contact/contact_law.h>
#include <softpack/dynamics/dem_solver.h>
#include <softpack/io/snapshot.h>
#include <softpack/parallel/distributed_dem_solver.h>
#include <softpack/scene/periodic_cell.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <numeric>
#include <vector>

int main(int argc, char **argv)
{
  using namespace softpack;
  const mpi::Session session;
  if (argc < 2)
    return 2;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 2000;
  parallel::set_thread_limit(1);
  Snapshot s = read_snapshot(argv[1]);
  if (argc > 3 && std::strcmp(argv[3], "by-x") == 0)
    {
      // Disc k of the new numbering is disc order[k] of the file; the springs follow.
      const std::size_t        n = s.discs.size();
      std::vector<std::size_t> order(n), new_id(n);
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return s.discs.x[a] < s.discs.x[b]; });
      DiscSystem d = s.discs;
      for (std::size_t k = 0; k < n; ++k)
        {
          const std::size_t i = order[k];
          new_id[i]           = k;
          for (auto field : {&DiscSystem::x, &DiscSystem::y, &DiscSystem::vx, &DiscSystem::vy, &DiscSystem::omega,
                             &DiscSystem::theta, &DiscSystem::fx, &DiscSystem::fy, &DiscSystem::torque,
                             &DiscSystem::radius, &DiscSystem::mass, &DiscSystem::inv_mass, &DiscSystem::inv_inertia})
            (d.*field)[k] = (s.discs.*field)[i];
          d.soft[k] = s.discs.soft[i];
        }
      s.discs = d;
      for (auto &id : s.history_first)
        id = new_id[id];
      for (auto &id : s.history_second)
        id = new_id[id];
    }
  // prm/hard_discs.prm's contact and time step (its summary.json: dt).
  ContactLaw law;
  law.normal_stiffness = 1e10, law.tangential_stiffness = 0.9e10, law.friction = 0.1;
  law.damping_ratio    = ContactLaw::damping_ratio_from_restitution(0.5);
  const double dt = 3.8e-7, skin = 0.1 * 0.005; // Neighbour skin 0.1 of the mean diameter

  auto seconds = [](auto t0) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  // This process's CPU time (the machine is shared: wall time includes the others' slices).
  auto cpu = [] {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
  };
  double cpu_serial = 0;
  DiscSystem serial_discs = s.discs;
  Domain     serial_domain = s.domain;
  PeriodicCell serial_cell = s.cell ? *s.cell : PeriodicCell();
  double     t_serial      = 0;
  if (mpi::rank() == 0)
    {
      DemSolver serial(serial_discs, serial_domain, law, 0, dt, skin);
      if (s.cell)
        serial.set_periodic_cell(serial_cell);
      serial.initialise(s.history_first, s.history_second, s.history);
      const auto   t0 = std::chrono::steady_clock::now();
      const double c0 = cpu();
      for (int k = 0; k < steps; ++k)
        serial.step(0, 0);
      t_serial   = seconds(t0);
      cpu_serial = cpu() - c0;
    }
  DistributedDemSolver ranks(s.discs, s.domain, law, 0, dt, skin);
  if (s.cell)
    ranks.set_periodic_cell(*s.cell);
  ranks.initialise(s.history_first, s.history_second, s.history);
  const auto   t0 = std::chrono::steady_clock::now();
  const double c0 = cpu();
  for (int k = 0; k < steps; ++k)
    ranks.step(0, 0);
  const double t_ranks   = seconds(t0);
  const double cpu_ranks = cpu() - c0;
  const auto   parts   = ranks.timings();
  const auto  &d       = ranks.bodies();
  if (mpi::rank() == 0)
    {
      const bool same = std::memcmp(d.x.data(), serial_discs.x.data(), d.size() * sizeof(double)) == 0 &&
                        std::memcmp(d.vx.data(), serial_discs.vx.data(), d.size() * sizeof(double)) == 0;
      const auto chunks = ranks.chunks();
      std::printf("%zu discs%s, %d steps, %u rank(s): serial %.2f us/step (CPU %.2f), distributed %.2f us/step "
                  "(CPU %.2f; %.2fx); rank 0: halo %.2f, rebuilds %.2f, global sums %.2f us/step; %.1f ghosts, "
                  "%.0f bytes sent/step; chunks held whole by one rank: discs %zu of %zu, pairs %zu of %zu; "
                  "same state: %s\n",
                  d.size(), s.cell ? " in a periodic cell" : "", steps, mpi::n_ranks(), 1e6 * t_serial / steps, 1e6 * cpu_serial / steps,
                  1e6 * t_ranks / steps, 1e6 * cpu_ranks / steps, t_serial / t_ranks, 1e6 * parts[0].second / steps,
                  1e6 * parts[1].second / steps, 1e6 * parts[2].second / steps, ranks.mean_ghosts(),
                  ranks.bytes_per_step(), chunks[0], chunks[1], chunks[2], chunks[3], same ? "yes" : "NO");
    }
  return 0;
}
