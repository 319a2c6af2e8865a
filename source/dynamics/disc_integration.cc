#include <softpack/base/parallel.h>
#include <softpack/dynamics/disc_integration.h>

namespace softpack
{
  namespace
  {
    // Work per task, fixed so that no result depends on the number of threads.
    constexpr std::size_t chunk_size = 512, point_chunk = 2048;
  } // namespace

  namespace disc_integration
  {
    void kick_and_drift(DiscSystem &d, const std::vector<std::uint32_t> &moved, const double dt)
    {
      const double half = 0.5 * dt;
      parallel::for_each_chunk(moved.size(), chunk_size, [&](std::size_t, std::size_t b, std::size_t e) {
        for (std::size_t k = b; k < e; ++k)
          {
            const std::uint32_t i = moved[k];
            d.vx[i] += half * d.fx[i] * d.inv_mass[i];
            d.vy[i] += half * d.fy[i] * d.inv_mass[i];
            d.omega[i] += half * d.torque[i] * d.inv_inertia[i];
            d.x[i] += dt * d.vx[i];
            d.y[i] += dt * d.vy[i];
            d.theta[i] += dt * d.omega[i];
          }
      });
    }

    void kick(DiscSystem &d, const std::vector<std::uint32_t> &moved, const double dt)
    {
      const double half = 0.5 * dt;
      parallel::for_each_chunk(moved.size(), chunk_size, [&](std::size_t, std::size_t b, std::size_t e) {
        for (std::size_t k = b; k < e; ++k)
          {
            const std::uint32_t i = moved[k];
            d.vx[i] += half * d.fx[i] * d.inv_mass[i];
            d.vy[i] += half * d.fy[i] * d.inv_mass[i];
            d.omega[i] += half * d.torque[i] * d.inv_inertia[i];
          }
      });
    }

    VelocityPower velocity_power(const DiscSystem &d, const std::vector<std::uint32_t> &moved)
    {
      std::vector<VelocityPower> parts(parallel::n_chunks(moved.size(), chunk_size));
      parallel::for_each_chunk(moved.size(), chunk_size, [&](std::size_t c, std::size_t b, std::size_t e) {
        VelocityPower q;
        for (std::size_t k = b; k < e; ++k)
          {
            const std::uint32_t i = moved[k];
            q.power += d.fx[i] * d.vx[i] + d.fy[i] * d.vy[i] + d.torque[i] * d.omega[i];
            q.velocity2 += d.mass[i] * (d.vx[i] * d.vx[i] + d.vy[i] * d.vy[i]) + d.omega[i] * d.omega[i] / d.inv_inertia[i];
            q.acceleration2 += (d.fx[i] * d.fx[i] + d.fy[i] * d.fy[i]) * d.inv_mass[i] +
                               d.torque[i] * d.torque[i] * d.inv_inertia[i];
          }
        parts[c] = q;
      });
      VelocityPower sum;
      for (const auto &q : parts)
        sum += q;
      return sum;
    }

    void steer(DiscSystem &d, const std::vector<std::uint32_t> &moved, const double keep, const double toward)
    {
      parallel::for_each_chunk(moved.size(), chunk_size, [&](std::size_t, std::size_t b, std::size_t e) {
        for (std::size_t k = b; k < e; ++k)
          {
            const std::uint32_t i = moved[k];
            d.vx[i]    = keep * d.vx[i] + toward * d.fx[i] * d.inv_mass[i];
            d.vy[i]    = keep * d.vy[i] + toward * d.fy[i] * d.inv_mass[i];
            d.omega[i] = keep * d.omega[i] + toward * d.torque[i] * d.inv_inertia[i];
          }
      });
    }

    std::vector<std::uint32_t> all(const std::size_t n)
    {
      std::vector<std::uint32_t> v(n);
      for (std::size_t i = 0; i < n; ++i)
        v[i] = i;
      return v;
    }
  } // namespace disc_integration

  AffineStep::AffineStep(const Domain &domain, const double rate_x, const double rate_y, const double dt)
    : sx(1 - rate_x * dt)
    , sy(1 - rate_y * dt)
    , cx(domain.centre_x())
    , cy(domain.centre_y())
  {}

  AffineStep AffineStep::scaling(const Domain &domain, const double s)
  {
    AffineStep a(domain, 0, 0, 0);
    a.sx = a.sy = s;
    return a;
  }

  void AffineStep::apply(std::vector<double> &x, std::vector<double> &y, const std::vector<std::uint32_t> &moved) const
  {
    parallel::for_each_chunk(moved.size(), point_chunk, [&](std::size_t, std::size_t b, std::size_t e) {
      for (std::size_t k = b; k < e; ++k)
        {
          const std::uint32_t i = moved[k];
          x[i] = cx + (x[i] - cx) * sx;
          y[i] = cy + (y[i] - cy) * sy;
        }
    });
  }

  void AffineStep::apply(std::vector<double> &x, std::vector<double> &y) const
  {
    parallel::for_each_chunk(x.size(), point_chunk, [&](std::size_t, std::size_t b, std::size_t e) {
      for (std::size_t k = b; k < e; ++k)
        {
          x[k] = cx + (x[k] - cx) * sx;
          y[k] = cy + (y[k] - cy) * sy;
        }
    });
  }

  void AffineStep::apply(Domain &domain) const
  {
    domain.x_min = cx + (domain.x_min - cx) * sx;
    domain.x_max = cx + (domain.x_max - cx) * sx;
    domain.y_min = cy + (domain.y_min - cy) * sy;
    domain.y_max = cy + (domain.y_max - cy) * sy;
  }
} // namespace softpack
