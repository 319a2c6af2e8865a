#include <softpack/base/input_error.h>
#include <softpack/contact/neighbour_list.h>
#include <softpack/io/snapshot.h>

#include <deal.II/base/hdf5.h>

#include <filesystem>

namespace softpack
{
  namespace
  {
    const std::string format_name = "softpack-snapshot";
    constexpr int     format_version = 1;

    template <typename T>
    void write(dealii::HDF5::Group &g, const std::string &name, const std::vector<T> &v)
    {
      // Every dataset has at least one value (an empty list is one padding value) and its true
      // length in an attribute: no zero-size dataspaces for readers to special-case.
      g.set_attribute<unsigned int>(name + "_size", v.size());
      if (v.empty())
        g.write_dataset(name, std::vector<T>(1, T()));
      else
        g.write_dataset(name, v);
    }

    template <typename T>
    std::vector<T> read(const dealii::HDF5::Group &g, const std::string &name)
    {
      const auto     n = g.get_attribute<unsigned int>(name + "_size");
      std::vector<T> v = g.open_dataset(name).read<std::vector<T>>();
      v.resize(n);
      return v;
    }
  } // namespace

  void write_snapshot(const std::string &path,
                      const DiscSystem & d,
                      const Domain &     domain,
                      const ContactNetwork &net,
                      const NeighbourList & list,
                      const double       time,
                      const unsigned long step,
                      const double       density,
                      const std::string &parameters)
  {
    const std::string tmp = path + ".tmp";
    {
      dealii::HDF5::File file(tmp, dealii::HDF5::File::FileAccessMode::create);
      file.set_attribute("format", format_name);
      file.set_attribute<int>("version", format_version);
      file.set_attribute<double>("time", time);
      file.set_attribute<double>("step", static_cast<double>(step));
      file.set_attribute<double>("density", density);
      file.set_attribute("parameters", parameters);
      file.write_dataset("domain",
                         std::vector<double>{domain.x_min, domain.x_max, domain.y_min, domain.y_max});

      auto bodies = file.create_group("bodies");
      write(bodies, "x", d.x);
      write(bodies, "y", d.y);
      write(bodies, "vx", d.vx);
      write(bodies, "vy", d.vy);
      write(bodies, "omega", d.omega);
      write(bodies, "theta", d.theta);
      write(bodies, "radius", d.radius);
      std::vector<double> area(d.size());
      std::vector<int>    soft(d.size());
      for (std::size_t i = 0; i < d.size(); ++i)
        {
          area[i] = net.bodies[i].area;
          soft[i] = d.soft[i];
        }
      write(bodies, "area", area);
      write(bodies, "soft", soft);

      auto contacts = file.create_group("contacts");
      const std::size_t m = net.contacts.size();
      std::vector<int> ci(m), cj(m);
      std::vector<double> cx(m), cy(m), fx(m), fy(m), fn(m), ov(m);
      for (std::size_t k = 0; k < m; ++k)
        {
          const auto &c = net.contacts[k];
          ci[k] = c.i, cj[k] = c.j, cx[k] = c.x, cy[k] = c.y;
          fx[k] = c.fx, fy[k] = c.fy, fn[k] = c.normal_force, ov[k] = c.overlap;
        }
      write(contacts, "i", ci);
      write(contacts, "j", cj);
      write(contacts, "x", cx);
      write(contacts, "y", cy);
      write(contacts, "fx", fx);
      write(contacts, "fy", fy);
      write(contacts, "normal_force", fn);
      write(contacts, "overlap", ov);

      // Tangential springs that are loaded.
      auto history = file.create_group("history");
      std::vector<unsigned int> hf, hs;
      std::vector<double>       hx;
      for (std::size_t p = 0; p < list.n_pairs(); ++p)
        if (list.history[p] != 0)
          {
            hf.push_back(list.first[p]);
            hs.push_back(list.second[p]);
            hx.push_back(list.history[p]);
          }
      write(history, "first", hf);
      write(history, "second", hs);
      write(history, "xi", hx);
    }
    std::filesystem::rename(tmp, path);
  }

  Snapshot read_snapshot(const std::string &path)
  {
    if (!std::filesystem::exists(path))
      throw InputError("the snapshot '" + path + "' does not exist");
    Snapshot s;
    try
      {
        dealii::HDF5::File file(path, dealii::HDF5::File::FileAccessMode::open);
        if (file.get_attribute<std::string>("format") != format_name)
          throw InputError("'" + path + "' is not a softpack snapshot");
        s.time       = file.get_attribute<double>("time");
        s.step       = static_cast<unsigned long>(file.get_attribute<double>("step"));
        s.density    = file.get_attribute<double>("density");
        s.parameters = file.get_attribute<std::string>("parameters");
        const auto dom = file.open_dataset("domain").read<std::vector<double>>();
        s.domain       = Domain{dom.at(0), dom.at(1), dom.at(2), dom.at(3)};

        const auto b = file.open_group("bodies");
        const auto x = read<double>(b, "x");
        s.discs.resize(x.size());
        s.discs.x      = x;
        s.discs.y      = read<double>(b, "y");
        s.discs.vx     = read<double>(b, "vx");
        s.discs.vy     = read<double>(b, "vy");
        s.discs.omega  = read<double>(b, "omega");
        s.discs.theta  = read<double>(b, "theta");
        const auto r   = read<double>(b, "radius");
        const auto a   = read<double>(b, "area");
        const auto soft = read<int>(b, "soft");
        for (std::size_t i = 0; i < x.size(); ++i)
          {
            s.discs.set_disc(i, r.at(i), s.density);
            s.discs.soft[i] = soft.at(i);
            s.network.bodies.push_back({x[i], s.discs.y[i], a.at(i), r[i], soft[i] != 0});
          }
        s.network.domain = s.domain;

        const auto c  = file.open_group("contacts");
        const auto ci = read<int>(c, "i"), cj = read<int>(c, "j");
        const auto cx = read<double>(c, "x"), cy = read<double>(c, "y");
        const auto fx = read<double>(c, "fx"), fy = read<double>(c, "fy");
        const auto fn = read<double>(c, "normal_force"), ov = read<double>(c, "overlap");
        for (std::size_t k = 0; k < ci.size(); ++k)
          s.network.contacts.push_back({ci[k], cj[k], cx.at(k), cy.at(k), fx.at(k), fy.at(k), fn.at(k), ov.at(k)});

        const auto h     = file.open_group("history");
        s.history_first  = read<unsigned int>(h, "first");
        s.history_second = read<unsigned int>(h, "second");
        s.history        = read<double>(h, "xi");
      }
    catch (const InputError &)
      {
        throw;
      }
    catch (const std::exception &e)
      {
        throw InputError("'" + path + "' is not a readable softpack snapshot (HDF5 layout of "
                         "doc/user-guide.md expected)");
      }
    return s;
  }
} // namespace softpack
