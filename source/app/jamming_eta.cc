#include <softpack/app/jamming_eta.h>

#include <algorithm>
#include <cmath>

namespace softpack
{
  namespace
  {
    // Isotropic strain from φ to φ' (area ∝ 1/φ, two axes).
    double strain(const double from, const double to)
    {
      return from > 0 && to > from ? 0.5 * std::log(to / from) : 0.0;
    }

    // Lines of the decay fit: about the last ten minutes of a 60 s progress interval.
    constexpr std::size_t decay_window = 10;
  } // namespace

  // φ_J: φ at σ₀ = 1 MPa of this repository's runs, nearly linear in κ, ±0.02 with μ (hard discs
  // 0.814 at μ = 0.1 and 0.783 at μ = 10; κ = 0.4: 0.906 at μ = 0.1, 0.865 at μ = 10;
  // doc/validation.md); a loose stage ends about 0.06 below it.
  JammingEta::JammingEta(const double soft_fraction, const double friction_coefficient, const double initial_phi)
    : phi_jammed(std::min(0.95, 0.80 + 0.2 * soft_fraction))
    , phi_loose_end(phi_jammed - 0.06)
    , relax_fraction(expected_relaxation_fraction(soft_fraction, friction_coefficient))
    , phi_start(initial_phi)
  {}

  double JammingEta::expected_relaxation_fraction(const double kappa, const double mu)
  {
    // Relaxation steps (from both wall stresses ≥ 0.95 σ₀ to the criterion) over the compression's
    // steps before them, in the N = 1000 study's runs (doc/study/N1000, and the seeded study's
    // first seed where it had run: the mean of the two), at its κ and μ. Between them: linear in
    // κ and in log μ, held at the table's edges. Two realisations of one point differ by up to
    // a factor 2 (κ = 0, μ = 0.01: 0.04 and 0.08), so this is an expectation, not a prediction.
    static const double kappas[] = {0, 0.05, 0.1, 0.2, 0.4};
    static const double mus[]    = {0.01, 0.1, 0.5, 10};
    static const double r[5][4]  = {{0.06, 0.065, 0.195, 0.335},
                                    {0.09, 0.055, 0.125, 0.21},
                                    {0.09, 0.04, 0.12, 0.21},
                                    {0.12, 0.03, 0.13, 0.28},
                                    {0.11, 0.15, 0.58, 0.63}};
    const auto bracket = [](const double *x, const int n, const double v, int &i, double &w) {
      i = 0;
      while (i < n - 2 && v > x[i + 1])
        ++i;
      w = std::clamp((v - x[i]) / (x[i + 1] - x[i]), 0.0, 1.0);
    };
    int    i, j;
    double wk, wm;
    bracket(kappas, 5, kappa, i, wk);
    double log_mus[4];
    for (int k = 0; k < 4; ++k)
      log_mus[k] = std::log(mus[k]);
    bracket(log_mus, 4, std::log(std::max(mu, 1e-300)), j, wm);
    const auto at_kappa = [&](const int jj) { return (1 - wk) * r[i][jj] + wk * r[i + 1][jj]; };
    return (1 - wm) * at_kappa(j) + wm * at_kappa(j + 1);
  }

  double JammingEta::compression_seconds(const Sample &s, const double from_phi) const
  {
    const double seconds_per_step = 1 / s.steps_per_second;
    if (s.loose)
      return (strain(from_phi, phi_loose_end) / s.loose_rate +
              strain(std::max(from_phi, phi_loose_end), phi_jammed) / s.max_rate) /
             s.dt * seconds_per_step;
    return strain(from_phi, phi_jammed) / s.max_rate / s.dt * seconds_per_step;
  }

  double JammingEta::seconds(const Sample &s)
  {
    if (!(s.steps_per_second > 0))
      return -1;
    if (!s.stress_control)
      return s.steps_left / s.steps_per_second;
    // The relaxation to come, as a share of the whole compression (at the rates it runs at).
    const double relaxation = relax_fraction * strain(phi_start, phi_jammed) / s.max_rate / s.dt / s.steps_per_second;
    double       eta        = -1;
    if (relax_start < 0 && (s.loose || (s.pressure_over_sigma0 < 0.5 && s.phi < phi_jammed)))
      {
        eta = compression_seconds(s, s.phi);
        // The servo runs below ε̇₀ once contacts carry load: the rate φ grew at since the last
        // line, where that is slower.
        if (!s.loose && phi_last > 0 && s.phi > phi_last && s.elapsed > wall_last)
          eta = std::max(eta, std::log(phi_jammed / s.phi) / (std::log(s.phi / phi_last) / (s.elapsed - wall_last)));
        eta += relaxation;
      }
    else
      {
        if (relax_start < 0)
          relax_start = s.elapsed, relax_budget = relaxation;
        // The expected relaxation less what it has taken; once that is spent and no decay is seen,
        // nothing is known (an ETA of 0 s would be a promise).
        const double expected = relax_budget - (s.elapsed - relax_start);
        eta                   = expected > 0 ? expected : -1;
        if (s.kinetic_energy > 0 && s.kinetic_energy_threshold > 0)
          {
            decay_time.push_back(s.elapsed);
            decay_log.push_back(std::log(s.kinetic_energy / s.kinetic_energy_threshold));
            const std::size_t n = decay_time.size(), k0 = n > decay_window ? n - decay_window : 0;
            if (n - k0 >= 3)
              {
                // Least-squares slope of ln(KE/KE*) over the window.
                double mt = 0, ml = 0;
                for (std::size_t k = k0; k < n; ++k)
                  mt += decay_time[k], ml += decay_log[k];
                mt /= n - k0, ml /= n - k0;
                double stt = 0, stl = 0;
                for (std::size_t k = k0; k < n; ++k)
                  stt += (decay_time[k] - mt) * (decay_time[k] - mt), stl += (decay_time[k] - mt) * (decay_log[k] - ml);
                const double slope = stt > 0 ? stl / stt : 0;
                if (slope < 0)
                  eta = std::max(0.0, decay_log.back() / -slope);
              }
          }
      }
    phi_last  = s.phi;
    wall_last = s.elapsed;
    return eta;
  }
} // namespace softpack
