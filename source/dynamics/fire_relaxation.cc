#include <softpack/base/state_archive.h>
#include <softpack/dynamics/fire_relaxation.h>
#include <softpack/dynamics/packing_solver.h>

#include <cmath>

namespace softpack
{
  void FireRelaxation::steer(PackingSolver &solver)
  {
    if (paused)
      return;
    const VelocityPower p = solver.velocity_power();
    if (p.power > 0)
      {
        if (p.acceleration2 > 0)
          solver.steer_velocities(1 - alpha, alpha * std::sqrt(p.velocity2 / p.acceleration2));
        if (++n_downhill > n_min)
          alpha *= alpha_decay;
      }
    else
      {
        solver.steer_velocities(0, 0);
        alpha      = alpha_start;
        n_downhill = 0;
        ++stops;
      }
  }

  void FireRelaxation::save(StateArchive &a) const
  {
    a.put("fire/alpha", alpha);
    a.put_integer("fire/downhill_steps", n_downhill);
    a.put_integer("fire/stops", stops);
    a.put_integer("fire/paused", paused ? 1 : 0);
  }

  void FireRelaxation::load(const StateArchive &a)
  {
    if (!a.has("fire/alpha"))
      return; // a checkpoint from before FIRE was on
    alpha      = a.get_real("fire/alpha");
    n_downhill = a.get_integer("fire/downhill_steps");
    stops      = a.get_integer("fire/stops");
    paused     = a.get_integer("fire/paused") != 0;
  }
} // namespace softpack
