// The DEM pair loop before and after the contact-law extension point, in one binary on the same
// data: the jammed state of prm/hard_discs.prm (1000 discs; its final.h5, given as argument), its
// neighbour list, and the pair forces computed again and again by
//  - "inline (before)": a copy of the pair loop as DemSolver::compute_forces had it before
//    (ContactLaw::force called directly in the loop), and
//  - "DiscContactLaw (after)": the loop the solver runs now, through the virtual
//    DiscContactLaw::pair_forces() of the registry's "Hookean" (DiscContactLawOf<HookeanDiscLaw>),
//  - the same for "Hertz-Mindlin".
// Trials alternate between the variants; each time is the best of `trials`. The forces of the
// first two must agree bit for bit. One thread.
// Build: cmake --build build --target dem_pair_loop
// Run:   build/bench/dem_pair_loop FINAL.h5 [calls per trial] [trials]
#include <softpack/base/parallel.h>
#include <softpack/contact/contact_laws.h>
#include <softpack/contact/disc_pair_loop.h>
#include <softpack/contact/hookean_disc_law.h>
#include <softpack/contact/neighbour_list.h>
#include <softpack/io/snapshot.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{
  using namespace softpack;

  // The pair loop of DemSolver::compute_forces at commit d534cca, verbatim but for the names of
  // the arrays (members there, arguments here).
  void inline_loop(const ContactLaw &law, const DiscSystem &discs, NeighbourList &list, const double dt,
                   std::vector<double> &pair_fx, std::vector<double> &pair_fy, std::vector<double> &pair_tq_first,
                   std::vector<double> &pair_tq_second, std::vector<std::array<double, 2>> &chunk_stiffness)
  {
    constexpr std::size_t chunk_size = 512;
    const std::size_t     n_pairs    = list.n_pairs();
    pair_fx.resize(n_pairs);
    pair_fy.resize(n_pairs);
    pair_tq_first.resize(n_pairs);
    pair_tq_second.resize(n_pairs);
    chunk_stiffness.assign(parallel::n_chunks(n_pairs, chunk_size), {{0.0, 0.0}});
    parallel::for_each_chunk(n_pairs, chunk_size, [&](std::size_t c, std::size_t b, std::size_t e) {
      double kxx = 0, kyy = 0;
      for (std::size_t p = b; p < e; ++p)
        {
          const std::uint32_t i = list.first[p], j = list.second[p];
          const double dx = discs.x[j] - discs.x[i], dy = discs.y[j] - discs.y[i];
          const double r_sum = discs.radius[i] + discs.radius[j];
          const double d2    = dx * dx + dy * dy;
          if (d2 >= r_sum * r_sum)
            {
              list.history[p] = 0;
              pair_fx[p] = pair_fy[p] = pair_tq_first[p] = pair_tq_second[p] = 0;
              continue;
            }
          const double d = std::sqrt(d2), nx = dx / d, ny = dy / d;
          const double tx = -ny, ty = nx;
          const double overlap = r_sum - d;
          const double a_i = discs.radius[i] - 0.5 * overlap, a_j = discs.radius[j] - 0.5 * overlap;
          const double spin = discs.omega[i] * a_i + discs.omega[j] * a_j;
          const double rvx = discs.vx[j] - discs.vx[i] - spin * tx;
          const double rvy = discs.vy[j] - discs.vy[i] - spin * ty;
          const double m_eff = discs.mass[i] * discs.mass[j] / (discs.mass[i] + discs.mass[j]);
          const auto f = law.force(overlap, rvx * nx + rvy * ny, rvx * tx + rvy * ty, m_eff, dt, list.history[p]);
          pair_fx[p]        = f.normal * nx + f.tangential * tx;
          pair_fy[p]        = f.normal * ny + f.tangential * ty;
          pair_tq_first[p]  = -a_i * f.tangential;
          pair_tq_second[p] = -a_j * f.tangential;
          kxx += d2 * nx * nx * nx * nx;
          kyy += d2 * ny * ny * ny * ny;
        }
      chunk_stiffness[c] = {{kxx, kyy}};
    });
  }
} // namespace

int main(int argc, char **argv)
{
  if (argc < 2)
    {
      std::fprintf(stderr, "usage: dem_pair_loop FINAL.h5 [calls per trial] [trials]\n");
      return 2;
    }
  const int calls  = argc > 2 ? std::atoi(argv[2]) : 2000;
  const int trials = argc > 3 ? std::atoi(argv[3]) : 15;
  parallel::set_thread_limit(1);
  Snapshot s = read_snapshot(argv[1]);
  for (std::size_t i = 0; i < s.discs.size(); ++i)
    s.discs.set_disc(i, s.discs.radius[i], 2500);
  NeighbourList list;
  list.build(s.discs, s.domain, 0.1 * 0.005);
  std::size_t in_contact = 0;
  for (std::size_t p = 0; p < list.n_pairs(); ++p)
    {
      const auto   i = list.first[p], j = list.second[p];
      const double dx = s.discs.x[j] - s.discs.x[i], dy = s.discs.y[j] - s.discs.y[i];
      in_contact += dx * dx + dy * dy < std::pow(s.discs.radius[i] + s.discs.radius[j], 2);
    }
  ContactParameters p; // the defaults of prm/hard_discs.prm
  const ContactLaw  law = hookean_contact_law(p);
  const auto        hookean = contact_laws().create("Hookean", p);
  ContactParameters ph      = p;
  ph.law                    = "Hertz-Mindlin";
  const auto   hertz        = contact_laws().create("Hertz-Mindlin", ph);
  const double dt           = 5e-7;
  std::printf("# DEM pair loop: %zu discs, %zu pairs in the list, %zu in contact; %d calls per trial, best of %d, "
              "1 thread\n",
              s.discs.size(), list.n_pairs(), in_contact, calls, trials);

  std::vector<double> fx, fy, t1, t2, gx, gy, u1, u2;
  std::vector<std::array<double, 2>> ks;
  std::array<double, 3>              best{{1e300, 1e300, 1e300}};
  const std::vector<double>          history0 = list.history;
  for (int t = 0; t < trials; ++t)
    for (int variant = 0; variant < 3; ++variant)
      {
        list.history = history0;
        DiscPairForces out{gx, gy, u1, u2, {}, {}};
        const auto     start = std::chrono::steady_clock::now();
        for (int c = 0; c < calls; ++c)
          if (variant == 0)
            inline_loop(law, s.discs, list, dt, fx, fy, t1, t2, ks);
          else
            (variant == 1 ? hookean : hertz)->pair_forces(s.discs, list, dt, out);
        best[variant] = std::min(best[variant], std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
  // Bit-for-bit agreement of the Hookean variants from the same history.
  list.history = history0;
  inline_loop(law, s.discs, list, dt, fx, fy, t1, t2, ks);
  const auto h_inline = list.history;
  list.history        = history0;
  DiscPairForces out{gx, gy, u1, u2, {}, {}};
  hookean->pair_forces(s.discs, list, dt, out);
  const bool same = fx == gx && fy == gy && t1 == u1 && t2 == u2 && ks == out.stiffness_sums && h_inline == list.history;
  const char *names[3] = {"inline (before)", "DiscContactLaw Hookean (after)", "DiscContactLaw Hertz-Mindlin"};
  for (int v = 0; v < 3; ++v)
    std::printf("{\"variant\": \"%s\", \"nanoseconds_per_pair\": %.4f, \"over_inline\": %.4f}\n", names[v],
                1e9 * best[v] / (double(calls) * list.n_pairs()), best[v] / best[0]);
  std::printf("# Hookean before and after: forces, torques, stiffness sums and histories identical: %s\n",
              same ? "yes" : "NO");
  return same ? 0 : 1;
}
