// The skip of the contact-free stage (dynamics/gas_compression.h) lands where the step-by-step
// compression would be: a small gas at rest, hard and mixed, compressed at ε̇₀ in x and y, once
// n − 1 steps by step (n = steps_to_first_contact) and once in one scale_gas(sⁿ⁻¹). Checked:
// no contact after n − 1 steps and, for discs, a contact after n (predicted exactly);
// the two landings agree to round-off (hard) or to the lag of the soft bodies' elastic recovery
// from the per-step affine strain of their nodes (mixed); a gas with a velocity is not at rest.
#include <softpack/app/compression_run.h>
#include <softpack/base/parameters.h>
#include <softpack/dynamics/gas_compression.h>
#include <softpack/dynamics/packing_solver.h>

#include "../checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

using namespace softpack;

namespace
{
  Parameters parameters(const std::string &name, const double soft_fraction)
  {
    const std::string prm = name + ".prm";
    std::ofstream(prm) << "include " << SOURCE_DIR << "/../../prm/hard_discs.prm\n"
                       << "set Output directory = " << name << "\n"
                       << "subsection Particles\n set Number of particles = 60\n set Soft fraction = "
                       << soft_fraction << "\nend\n"
                       << "subsection Soft bodies\n set Refinements = 1\nend\n";
    return Parameters::read(prm);
  }

  // Largest distance between the body centres and between the walls of two states, over D̄.
  double distance(const PackingSolver &a, const PackingSolver &b, const double d_mean)
  {
    double d = 0;
    for (std::size_t i = 0; i < a.bodies().size(); ++i)
      d = std::max(d, std::hypot(a.bodies().x[i] - b.bodies().x[i], a.bodies().y[i] - b.bodies().y[i]));
    const Domain &u = a.walls(), &v = b.walls();
    for (const double w : {u.x_min - v.x_min, u.x_max - v.x_max, u.y_min - v.y_min, u.y_max - v.y_max})
      d = std::max(d, std::abs(w));
    return d / d_mean;
  }

  void compare(const std::string &name, const double soft_fraction, const double tolerance, const bool exact_contact)
  {
    const Parameters p = parameters(name, soft_fraction);
    const auto       stepped = soft_fraction > 0 ? make_mixture_scene(p) : make_hard_disc_scene(p);
    const auto       skipped = soft_fraction > 0 ? make_mixture_scene(p) : make_hard_disc_scene(p);
    stepped->start();
    skipped->start();
    PackingSolver &a = stepped->solver(), &b = skipped->solver();
    const double   rate = p.compression.max_strain_rate, s = 1 - rate * a.time_step();
    const unsigned long n = gas_compression::steps_to_first_contact(a.bodies(), a.walls(), s);
    std::printf("%s: first contact predicted after %lu steps\n", name.c_str(), n);
    softpack_tests::check((name + ": at rest at the start").c_str(), gas_compression::at_rest_without_contact(a), 1, 0);
    for (unsigned long k = 0; k + 1 < n; ++k)
      a.step(rate, rate);
    softpack_tests::check((name + ": no contact after n - 1 steps").c_str(), a.network().contacts.empty(), 1, 0);
    b.scale_gas(std::pow(s, double(n - 1)));
    const double d = distance(a, b, p.particles.mean_diameter);
    std::printf("%s: landing of the skip against the steps: %.3g of D\n", name.c_str(), d);
    softpack_tests::check((name + ": landing within tolerance").c_str(), d <= tolerance, 1, 0);
    softpack_tests::check((name + ": skipped state at rest").c_str(), gas_compression::at_rest_without_contact(b), 1, 0);
    if (!exact_contact)
      return;
    a.step(rate, rate);
    b.step(rate, rate);
    softpack_tests::check((name + ": a contact after n steps").c_str(), !a.network().contacts.empty(), 1, 0);
    softpack_tests::check((name + ": the same contacts after the skip + 1 step").c_str(),
                          a.network().contacts.size() == b.network().contacts.size(), 1, 0);
  }
} // namespace

int main()
{
  // Hard discs: sⁿ against n products of s, a few ulps per step over a few hundred steps.
  compare("hard", 0, 1e-12, true);
  // Mixed: in the steps the nodes of a soft body are strained affinely each step and recover
  // elastically; the skip moves the body rigidly. The centroids move affinely in both, so they
  // agree to round-off as well; the walls too. A soft boundary is a polygon inside its bounding
  // circle, so its first contact may come later than the circles': the prediction is the
  // earliest, which is what a safe landing needs (not checked to the step here).
  compare("mixed", 0.5, 1e-12, false);

  // A gas with a velocity is not at rest, so it is not skipped.
  const Parameters p     = parameters("moving", 0);
  const auto       scene = make_hard_disc_scene(p);
  scene->start();
  auto &discs = const_cast<DiscSystem &>(scene->solver().bodies());
  discs.vx[0] = 1e-3;
  softpack_tests::check("a gas with a velocity is not at rest", gas_compression::at_rest_without_contact(scene->solver()), 0, 0);
  return softpack_tests::report();
}
