#pragma once
// The tangent of QuasiStaticSolver against central differences of its residual, along random
// directions: max over the directions of |(r(x + h v) − r(x − h v))/(2h) − K v| / |K v|.
// The positions are restored; the tangent must have been assembled at them.

#include <softpack/quasistatic/quasistatic_solver.h>

#include <algorithm>
#include <random>

namespace softpack_tests
{
  inline double tangent_difference_error(softpack::QuasiStaticSolver &solver, softpack::SoftBodies &bodies,
                                         const double h, std::mt19937 &rng, const int n_directions = 4)
  {
    std::uniform_real_distribution<double> u(-1, 1);
    const auto   x0 = bodies.x, y0 = bodies.y;
    double       worst = 0;
    std::size_t  body;
    for (int direction = 0; direction < n_directions; ++direction)
      {
        dealii::Vector<double> v(2 * bodies.n_nodes()), kv(2 * bodies.n_nodes()), rp, rm;
        for (auto &vi : v)
          vi = u(rng);
        for (std::size_t i = 0; i < bodies.n_nodes(); ++i)
          bodies.x[i] = x0[i] + h * v[2 * i], bodies.y[i] = y0[i] + h * v[2 * i + 1];
        solver.residual(rp, body);
        for (std::size_t i = 0; i < bodies.n_nodes(); ++i)
          bodies.x[i] = x0[i] - h * v[2 * i], bodies.y[i] = y0[i] - h * v[2 * i + 1];
        solver.residual(rm, body);
        solver.tangent().vmult(kv, v);
        rp -= rm;
        rp /= 2 * h;
        rp -= kv;
        worst = std::max(worst, rp.l2_norm() / kv.l2_norm());
      }
    bodies.x = x0, bodies.y = y0;
    return worst;
  }
} // namespace softpack_tests
