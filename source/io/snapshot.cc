#include <softpack/base/input_error.h>
#include <softpack/contact/neighbour_list.h>
#include <softpack/io/snapshot.h>

#include <deal.II/base/hdf5.h>

#include <hdf5.h>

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

    /**
     * What makes @p path not a snapshot, or "" if its layout is complete. Checked with the C API
     * first because deal.II's HDF5 objects abort the program (MPI_Abort) when an exception
     * passes while they are open: a missing dataset must be found before they exist.
     */
    std::string string_attribute(const hid_t object, const char *name)
    {
      const hid_t a = H5Aopen(object, name, H5P_DEFAULT), t = H5Aget_type(a);
      std::string value;
      if (H5Tis_variable_str(t) > 0)
        {
          char       *buffer = nullptr;
          const hid_t memory = H5Tcopy(H5T_C_S1);
          H5Tset_size(memory, H5T_VARIABLE);
          H5Tset_cset(memory, H5Tget_cset(t)); // deal.II and h5py write UTF-8
          if (H5Aread(a, memory, &buffer) >= 0 && buffer)
            {
              value = buffer;
              H5free_memory(buffer);
            }
          H5Tclose(memory);
        }
      else
        {
          std::string buffer(H5Tget_size(t), '\0');
          if (H5Aread(a, t, buffer.data()) >= 0)
            value = buffer.c_str();
        }
      H5Tclose(t);
      H5Aclose(a);
      return value;
    }

    std::string layout_problem(const std::string &path)
    {
      H5E_auto2_t handler;
      void       *data;
      H5Eget_auto2(H5E_DEFAULT, &handler, &data);
      H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); // no HDF5-DIAG stack on the terminal
      std::string problem;
      if (H5Fis_hdf5(path.c_str()) <= 0)
        problem = "it is not an HDF5 file";
      else
        {
          const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
          auto attribute_ok = [](const hid_t object, const std::string &name, const bool string) {
            if (H5Aexists(object, name.c_str()) <= 0)
              return false;
            const hid_t a = H5Aopen(object, name.c_str(), H5P_DEFAULT), t = H5Aget_type(a);
            const bool  ok = (H5Tget_class(t) == H5T_STRING) == string;
            H5Tclose(t);
            H5Aclose(a);
            return ok;
          };
          if (file < 0)
            problem = "HDF5 cannot open it";
          else if (!attribute_ok(file, "format", true))
            problem = "it has no 'format' attribute";
          else if (const auto f = string_attribute(file, "format"); f != format_name)
            problem = "its format is '" + f + "', not '" + format_name + "'";
          else
            {
              for (const char *a : {"time", "step", "density"})
                if (problem.empty() && !attribute_ok(file, a, false))
                  problem = std::string("it has no attribute '") + a + "'";
              if (problem.empty() && !attribute_ok(file, "parameters", true))
                problem = "it has no attribute 'parameters'";
              if (problem.empty() && H5Lexists(file, "domain", H5P_DEFAULT) <= 0)
                problem = "it has no dataset 'domain'";
              const std::vector<std::pair<const char *, std::vector<const char *>>> groups = {
                {"bodies", {"x", "y", "vx", "vy", "omega", "theta", "radius", "area", "soft"}},
                {"contacts", {"i", "j", "x", "y", "fx", "fy", "normal_force", "overlap"}},
                {"history", {"first", "second", "xi"}}};
              for (const auto &g : groups)
                {
                  if (!problem.empty())
                    break;
                  if (H5Lexists(file, g.first, H5P_DEFAULT) <= 0)
                    {
                      problem = std::string("it has no group '") + g.first + "'";
                      break;
                    }
                  const hid_t group = H5Gopen2(file, g.first, H5P_DEFAULT);
                  for (const char *d : g.second)
                    if (problem.empty() && (H5Lexists(group, d, H5P_DEFAULT) <= 0 ||
                                            !attribute_ok(group, std::string(d) + "_size", false)))
                      problem = std::string("it has no dataset '") + g.first + "/" + d + "' with its size";
                  H5Gclose(group);
                }
            }
          if (file >= 0)
            H5Fclose(file);
        }
      H5Eset_auto2(H5E_DEFAULT, handler, data);
      return problem;
    }
  } // namespace

  void write_snapshot(const std::string &   path,
                      const PackingState &  state,
                      const ContactNetwork &net,
                      const double          time,
                      const unsigned long   step,
                      const double          density,
                      const std::string &   parameters)
  {
    const DiscSystem &   d      = state.discs;
    const Domain &       domain = state.domain;
    const SoftNodeState &nodes  = state.nodes;
    const auto &hf = state.history_first, &hs = state.history_second;
    const auto &hx = state.history;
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

      auto history = file.create_group("history");
      write(history, "first", hf);
      write(history, "second", hs);
      write(history, "xi", hx);

      if (!nodes.body.empty())
        {
          auto g = file.create_group("soft_nodes");
          write(g, "body", nodes.body);
          write(g, "x", nodes.x);
          write(g, "y", nodes.y);
          write(g, "vx", nodes.vx);
          write(g, "vy", nodes.vy);
          write(g, "boundary", nodes.boundary);
        }
    }
    std::filesystem::rename(tmp, path);
  }

  Snapshot read_snapshot(const std::string &path)
  {
    if (!std::filesystem::exists(path))
      throw InputError("the snapshot '" + path + "' does not exist");
    if (const auto problem = layout_problem(path); !problem.empty())
      throw InputError("'" + path + "' is not a softpack snapshot: " + problem);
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
