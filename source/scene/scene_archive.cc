#include <softpack/base/input_error.h>
#include <softpack/base/state_archive.h>
#include <softpack/scene/disc_system.h>
#include <softpack/scene/domain.h>
#include <softpack/scene/periodic_cell.h>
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

  void save(StateArchive &c, const std::string &prefix, const PeriodicCell &cell, const std::array<double, 3> &stress)
  {
    c.put(prefix + "periodic_cell",
          std::vector<double>{cell.a_x(), cell.a_y(), cell.b_x(), cell.b_y(), cell.origin_x(), cell.origin_y()});
    c.put(prefix + "contact_stress", std::vector<double>(stress.begin(), stress.end()));
  }

  void load(const StateArchive &c, const std::string &prefix, PeriodicCell &cell, std::array<double, 3> &stress)
  {
    if (!c.has(prefix + "periodic_cell"))
      throw InputError("the checkpoint has no periodic cell: it was written by a run between walls");
    const auto &h = c.get_reals(prefix + "periodic_cell"), &s = c.get_reals(prefix + "contact_stress");
    if (h.size() != 6 || s.size() != 3)
      throw InputError("the checkpoint's periodic cell is damaged (not six numbers and a stress)");
    cell   = PeriodicCell(h[0], h[1], h[2], h[3], h[4], h[5]);
    stress = {{s[0], s[1], s[2]}};
  }
} // namespace softpack
