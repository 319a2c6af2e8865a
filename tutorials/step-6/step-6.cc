/* ---------------------------------------------------------------------
 *
 * softpack step-6: the distribution of contact forces in a jammed packing,
 * P(f/<f>), its exponential tail, and the strong and weak force networks.
 *
 * A program of its own, built against an installed softpack
 * (find_package(softpack), softpack_setup_target): see README.md beside it.
 *
 * Usage: step-6 NETWORK_DIR [OUTPUT.csv]
 *   NETWORK_DIR holds particles.csv and contacts.csv (SPEC §8's format, as
 *   `softpack export` writes it or another code does); OUTPUT.csv (default
 *   step-6.csv) gets the histogram of f/<f> and the fitted tail.
 *
 * --------------------------------------------------------------------- */

// @sect3{Include files}

// The analysis half of softpack: the contact network as plain data, its reader for CSV files,
// and the packing measurements (rattlers, coordination, packing fraction). None of these headers
// includes deal.II; the program uses deal.II itself, for the stress tensors of the force networks.
#include <softpack/analysis/contact_network.h>
#include <softpack/analysis/packing_metrics.h>
#include <softpack/io/network_csv_reader.h>

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

// The confidence interval of the tail's decay rate is a chi-squared one (Boost.Math, which
// deal.II brings along).
#include <boost/math/distributions/chi_squared.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace step6
{
  using namespace dealii;

  // @sect3{The normal forces between grains}
  //
  // The statistic is about the forces grains exert on each other: a contact with a wall is the
  // boundary, not the bulk, and is left out. A contact whose normal force is not positive (a
  // soft contact that pulls, or one of zero force) bears no load and is left out too. What
  // remains are the force-bearing grain-grain contacts; for each we keep the normal force and
  // the branch vector from the centre of i to the centre of j, which the stresses need.
  struct ForceBearingContact
  {
    double         f;      // normal force [N/m], > 0
    Tensor<1, 2>   branch; // centre of i -> centre of j [m]
    Tensor<1, 2>   force;  // the force exerted by i on j [N/m]
  };

  std::vector<ForceBearingContact> force_bearing_contacts(const softpack::ContactNetwork &network,
                                                          unsigned int &n_wall, unsigned int &n_slack)
  {
    std::vector<ForceBearingContact> contacts;
    n_wall = n_slack = 0;
    for (const auto &c : network.contacts)
      {
        if (c.j < 0)
          {
            ++n_wall;
            continue;
          }
        if (!(c.normal_force > 0))
          {
            ++n_slack;
            continue;
          }
        const auto &bi = network.bodies[c.i], &bj = network.bodies[c.j];
        ForceBearingContact fc;
        fc.f         = c.normal_force;
        fc.branch[0] = bj.x - bi.x;
        fc.branch[1] = bj.y - bi.y;
        fc.force[0]  = c.fx;
        fc.force[1]  = c.fy;
        contacts.push_back(fc);
      }
    return contacts;
  }

  // @sect3{The exponential tail}
  //
  // Above the mean force, P(x) of x = f/<f> falls off as an exponential, P(x) ∝ exp(-β x)
  // (Radjai et al. 1996, Mueth et al. 1998: β ≈ 1.2–1.9 in frictional packings). The
  // maximum-likelihood estimate of β from the n forces above a threshold x0 is the inverse of their
  // mean excess, β = n / Σ (x_i − x0): no binning enters it. Since 2 β Σ (x_i − x0) is
  // chi-squared with 2n degrees of freedom, the 95 % interval is exact. The Kolmogorov–Smirnov
  // distance D between the excesses and the fitted exponential says whether the tail is one:
  // with β estimated from the same data, Stephens' modified statistic
  // (D − 0.2/n)(√n + 0.26 + 0.5/√n) exceeds 1.094 with a probability of 5 % if it is.
  struct TailFit
  {
    double       threshold = 1; // x0
    unsigned int n         = 0;
    double       beta = 0, beta_low = 0, beta_high = 0;
    double       ks_statistic = 0; // Stephens' modified D
  };

  TailFit fit_exponential_tail(const std::vector<double> &x_sorted, const double threshold)
  {
    TailFit fit;
    fit.threshold = threshold;
    std::vector<double> excess;
    for (const double x : x_sorted)
      if (x > threshold)
        excess.push_back(x - threshold);
    fit.n = excess.size();
    if (fit.n < 2)
      return fit;

    double sum = 0;
    for (const double e : excess)
      sum += e;
    fit.beta = fit.n / sum;
    const boost::math::chi_squared chi2(2.0 * fit.n);
    fit.beta_low  = boost::math::quantile(chi2, 0.025) / (2 * sum);
    fit.beta_high = boost::math::quantile(chi2, 0.975) / (2 * sum);

    // excess is sorted, since x_sorted is: the empirical CDF steps by 1/n at each value.
    double d = 0;
    for (unsigned int k = 0; k < fit.n; ++k)
      {
        const double model = 1 - std::exp(-fit.beta * excess[k]);
        d = std::max({d, std::abs(model - double(k) / fit.n), std::abs(double(k + 1) / fit.n - model)});
      }
    const double rn  = std::sqrt(double(fit.n));
    fit.ks_statistic = (d - 0.2 / fit.n) * (rn + 0.26 + 0.5 / rn);
    return fit;
  }

  // @sect3{Strong and weak networks}
  //
  // Radjai et al. (1998) split the contacts at the mean force: the strong network (f > <f>),
  // a minority of the contacts, carries most of the pressure along chains; the weak one props
  // them. The partial stress of a set of contacts is its share of the Love–Weber sum,
  // σ = (1/A) Σ_c ℓ_c ⊗ f_c (compression positive, as in softpack), with p = (σ1 + σ2)/2 and
  // q = (σ1 − σ2)/2 from its principal values.
  struct PartialStress
  {
    SymmetricTensor<2, 2> sigma;
    unsigned int          n = 0;

    double p() const { return 0.5 * trace(sigma); }
    double q() const
    {
      const auto ev = eigenvalues(sigma);
      return 0.5 * (ev[0] - ev[1]);
    }
  };

  // @sect3{The histogram}
  //
  // P(x) on bins of width 0.1 from 0 to the largest force, normalised so that its integral is
  // one, with the fitted tail, (n_tail/N) β exp(−β (x − x0)), at the bins' centres above x0.
  void write_histogram(const std::string &file_name, const std::vector<double> &x_sorted, const TailFit &fit)
  {
    const double       width  = 0.1;
    const unsigned int n_bins = static_cast<unsigned int>(std::ceil(x_sorted.back() / width));
    std::vector<unsigned int> count(n_bins, 0);
    for (const double x : x_sorted)
      ++count[std::min(n_bins - 1, static_cast<unsigned int>(x / width))];

    std::ofstream out(file_name);
    out << "x_low,x_high,count,pdf,tail_fit_pdf\n";
    const double n = x_sorted.size();
    for (unsigned int b = 0; b < n_bins; ++b)
      {
        const double lo = b * width, hi = lo + width, mid = 0.5 * (lo + hi);
        out << lo << ',' << hi << ',' << count[b] << ',' << count[b] / (n * width) << ',';
        if (mid > fit.threshold && fit.n > 0)
          out << fit.n / n * fit.beta * std::exp(-fit.beta * (mid - fit.threshold));
        out << '\n';
      }
  }
} // namespace step6

// @sect3{The main function}
int main(int argc, char **argv)
{
  using namespace step6;
  if (argc < 2 || argc > 3)
    {
      std::cerr << "usage: step-6 NETWORK_DIR [OUTPUT.csv]\n";
      return 2;
    }
  const std::string dir    = argv[1];
  const std::string output = argc == 3 ? argv[2] : "step-6.csv";

  // The network, from CSV: read_network_csv throws softpack::InputError (a std::runtime_error)
  // with the file and the line on a malformed file. The domain is the box the wall contacts span.
  softpack::ContactNetwork network;
  try
    {
      network = softpack::read_network_csv(dir + "/particles.csv", dir + "/contacts.csv");
    }
  catch (const std::exception &e)
    {
      std::cerr << "step-6: " << e.what() << '\n';
      return 1;
    }
  const softpack::PackingMetrics metrics = softpack::compute_packing_metrics(network);
  std::printf("network: %zu particles, %zu contacts, phi %.4f, z %.4f (rattler-free), %u rattlers\n",
              network.bodies.size(), network.contacts.size(), metrics.phi, metrics.z, metrics.n_rattlers);

  // The forces, normalised by their mean.
  unsigned int n_wall = 0, n_slack = 0;
  const std::vector<ForceBearingContact> contacts = force_bearing_contacts(network, n_wall, n_slack);
  if (contacts.size() < 10)
    {
      std::cerr << "step-6: fewer than 10 force-bearing contacts between grains\n";
      return 1;
    }
  double mean_f = 0;
  for (const auto &c : contacts)
    mean_f += c.f;
  mean_f /= contacts.size();

  std::vector<double> x;
  for (const auto &c : contacts)
    x.push_back(c.f / mean_f);
  std::sort(x.begin(), x.end());

  double second_moment = 0;
  unsigned int n_below_tenth = 0;
  for (const double xi : x)
    {
      second_moment += xi * xi;
      n_below_tenth += xi < 0.1;
    }
  second_moment /= x.size();

  std::printf("grain-grain contacts bearing force: %zu (%u with walls and %u slack left out)\n", contacts.size(),
              n_wall, n_slack);
  std::printf("  mean normal force <f>            %.6g N/m\n", mean_f);
  std::printf("  <(f/<f>)^2>                      %.4f\n", second_moment);
  std::printf("  largest f/<f>                    %.4f\n", x.back());
  std::printf("  fraction with f/<f> < 0.1        %.4f\n", double(n_below_tenth) / x.size());

  // The tail above the mean.
  const TailFit fit = fit_exponential_tail(x, 1.0);
  std::printf("exponential tail P(f/<f>) ~ exp(-beta f/<f>) above f/<f> = %.1f:\n", fit.threshold);
  std::printf("  contacts in the tail             %u (%.4f of all)\n", fit.n, double(fit.n) / x.size());
  std::printf("  beta                             %.4f  [%.4f, %.4f] (95 %%)\n", fit.beta, fit.beta_low,
              fit.beta_high);
  std::printf("  Kolmogorov-Smirnov, Stephens     %.4f  (%s the 5 %% value 1.094)\n", fit.ks_statistic,
              fit.ks_statistic < 1.094 ? "below" : "above");
  // Is the tail an exponential? Then β does not depend on where the tail is taken to start; a
  // tail that falls faster than exponentially (a Gaussian one, say) gives a β that grows with x0.
  std::printf("  beta for a tail above x0:        x0   n     beta     KS\n");
  for (const double x0 : {0.5, 1.0, 1.5, 2.0})
    {
      const TailFit f = fit_exponential_tail(x, x0);
      std::printf("                                   %.1f  %-4u  %.4f   %.4f\n", x0, f.n, f.beta, f.ks_statistic);
    }

  // The strong and the weak networks and their shares of the stress: the Love–Weber sum of
  // ℓ ⊗ f over each, symmetrised. (The tangential forces make each ℓ ⊗ f unsymmetric; the
  // grains' torque balance cancels that part in the sum over all contacts, walls included, but
  // not within a subset of them.)
  PartialStress strong, weak, all;
  const double  area = network.domain.area();
  for (const auto &c : contacts)
    {
      const SymmetricTensor<2, 2> s = symmetrize(outer_product(c.branch, c.force)) / area;
      PartialStress &part = c.f > mean_f ? strong : weak;
      part.sigma += s;
      ++part.n;
      all.sigma += s;
      ++all.n;
    }
  std::printf("strong (f > <f>) and weak networks:\n");
  std::printf("  strong: %.4f of the contacts, %.4f of the pressure, q/p %.4f\n", double(strong.n) / all.n,
              strong.p() / all.p(), strong.q() / strong.p());
  std::printf("  weak:   %.4f of the contacts, %.4f of the pressure, q/p %.4f\n", double(weak.n) / all.n,
              weak.p() / all.p(), weak.q() / weak.p());
  std::printf("  all:    pressure of the grain-grain contacts %.6g Pa, q/p %.4f\n", all.p(), all.q() / all.p());

  write_histogram(output, x, fit);
  std::printf("wrote %s\n", output.c_str());
  return 0;
}
