#include <softpack/base/input_error.h>
#include <softpack/base/state_archive.h>
#include <softpack/scene/disc_system.h>
#include <softpack/scene/domain.h>
#include <softpack/scene/scene_archive.h>

namespace softpack
{
  namespace
  {
    // The disc arrays by name, in one place for save and load.
    template <typename Discs, typename F>
    void for_each_array(Discs &d, F f)
    {
      f("x", d.x), f("y", d.y), f("vx", d.vx), f("vy", d.vy), f("omega", d.omega), f("theta", d.theta);
      f("fx", d.fx), f("fy", d.fy), f("torque", d.torque);
      f("radius", d.radius), f("mass", d.mass), f("inv_mass", d.inv_mass), f("inv_inertia", d.inv_inertia);
    }
  } // namespace

  void save(StateArchive &c, const std::string &prefix, const DiscSystem &discs)
  {
    for_each_array(discs, [&](const char *name, const std::vector<double> &v) { c.put(prefix + name, v); });
    c.put_integers(prefix + "soft", discs.soft);
  }

  void load(const StateArchive &c, const std::string &prefix, DiscSystem &discs)
  {
    const std::size_t n = discs.size();
    for_each_array(discs, [&](const char *name, std::vector<double> &v) { v = c.get_reals(prefix + name); });
    discs.soft = c.get_integers<char>(prefix + "soft");
    bool same_size = discs.soft.size() == n;
    for_each_array(discs, [&](const char *, const std::vector<double> &v) { same_size = same_size && v.size() == n; });
    if (!same_size)
      throw InputError("the checkpoint holds another number of bodies than the scene (" + std::to_string(n) + ")");
  }

  void save(StateArchive &c, const std::string &prefix, const Domain &domain)
  {
    c.put(prefix + "domain", std::vector<double>{domain.x_min, domain.x_max, domain.y_min, domain.y_max});
  }

  void load(const StateArchive &c, const std::string &prefix, Domain &domain)
  {
    const auto &v = c.get_reals(prefix + "domain");
    domain        = Domain{v.at(0), v.at(1), v.at(2), v.at(3)};
  }
} // namespace softpack
