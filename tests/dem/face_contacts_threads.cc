// With Soft bodies/Contact integration = faces (soft–wall, soft–disc and soft–soft at the faces'
// Gauss points) a mixture gives the same bits on 1 and 2 threads: tests/run/mixture_threads'
// scene (60 bodies, half of them soft, 25 000 steps of a fast compression from a dense gas into
// contact) with the packing template (Q2, 0 + 2 boundary refinements: 89 nodes, 16 faces, 8
// points each); every body's position and velocity and every contact force of final.h5 compared
// exactly, and the soft–soft contacts counted (the test is weak without them).
#include <softpack/app/commands.h>
#include <softpack/io/snapshot.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace
{
  void run(const std::string &dir, const int threads)
  {
    const std::string prm = dir + ".prm";
    std::ofstream(prm) << "include " << SOURCE_DIR << "/../../prm/hard_discs.prm\n"
                       << "set Output directory = " << dir << "\n"
                       << "set Number of threads = " << threads << "\n"
                       << "subsection Particles\n set Number of particles = 60\n set Soft fraction = 0.5\n"
                       << " set Initial packing fraction = 0.5\nend\n"
                       << "subsection Soft bodies\n set Refinements = 0\n set Boundary refinements = 2\n"
                       << " set Contact integration = faces\nend\n"
                       << "subsection Time integration\n set Maximum number of steps = 25000\nend\n"
                       << "subsection Compression\n set Maximum strain rate = 40\nend\n"
                       << "subsection Analysis\n set Cell analysis = false\nend\n"
                       << "subsection Output\n set Testing = true\nend\n";
    softpack::run_command(prm);
  }

  // Number of entries that differ in their bits.
  template <typename V>
  unsigned int n_different(const V &a, const V &b)
  {
    if (a.size() != b.size())
      return a.size() + b.size();
    unsigned int n = 0;
    for (std::size_t k = 0; k < a.size(); ++k)
      n += !(a[k] == b[k]);
    return n;
  }
} // namespace

int main()
{
  run("one_thread", 1);
  run("two_threads", 2);
  const auto a = softpack::read_snapshot("one_thread/final.h5");
  const auto b = softpack::read_snapshot("two_threads/final.h5");
  std::printf("# 1 thread against 2 threads: entries that differ (must be 0)\n");
  unsigned int total = 0;
  auto         report = [&](const char *what, const unsigned int n) {
    std::printf("%-28s %u\n", what, n);
    total += n;
  };
  report("step", a.step != b.step);
  report("body x, y", n_different(a.discs.x, b.discs.x) + n_different(a.discs.y, b.discs.y));
  report("body vx, vy", n_different(a.discs.vx, b.discs.vx) + n_different(a.discs.vy, b.discs.vy));
  std::vector<double> fa, fb;
  for (const auto &c : a.network.contacts)
    fa.push_back(c.fx), fa.push_back(c.fy);
  for (const auto &c : b.network.contacts)
    fb.push_back(c.fx), fb.push_back(c.fy);
  report("contact forces", n_different(fa, fb));
  std::printf("contacts: %s\n", a.network.contacts.size() > 20 ? "more than 20" : "FEW (the test is weak)");
  std::size_t soft_soft = 0;
  for (const auto &c : a.network.contacts)
    soft_soft += c.j >= 0 && a.network.bodies[c.i].soft && a.network.bodies[c.j].soft;
  std::printf("soft-soft contacts: %s\n", soft_soft > 5 ? "more than 5" : "FEW (the test is weak)");
  std::printf("%s\n", total ? "SOME CHECKS FAILED" : "all checks passed");
  return total ? 1 : 0;
}
