#include <softpack/base/input_error.h>
#include <softpack/contact/neighbour_list.h>
#include <softpack/io/snapshot.h>

#include <deal.II/base/hdf5.h>

#include <hdf5.h>

#include "file_checksum.h"
#include "quiet_hdf5.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

namespace softpack
{
  namespace
  {
    const std::string format_name = "softpack-snapshot";
    // 2: 'format' and 'parameters' fixed-length strings (1: variable-length); both are read.
    // softpack before version 2 cannot read a version-2 file (deal.II aborts on the string type).
    // 3: an HDF5 user block ahead of the file with a checksum of its bytes (file_checksum.h),
    // checked before HDF5 parses anything; files without it (1, 2) are read unchecked.
    constexpr int     format_version = 3;
    const std::string user_block_magic = "softpack snapshot: FNV-1a of the bytes after this block ";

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

    /** What makes a snapshot unusable; the message is completed by read_snapshot. */
    struct Problem
    {
      std::string what;
    };

    void require(const bool ok, const std::string &what)
    {
      if (!ok)
        throw Problem{what};
    }

    /** Closes an HDF5 identifier (file, group, dataset, attribute, type, space) when it goes. */
    class Handle
    {
    public:
      Handle(const hid_t id, herr_t (*close)(hid_t))
        : id(id)
        , close(close)
      {}
      Handle(Handle &&other)
        : id(other.id)
        , close(other.close)
      {
        other.id = -1;
      }
      Handle(const Handle &) = delete;
      Handle &operator=(const Handle &) = delete;
      ~Handle()
      {
        if (id >= 0)
          close(id);
      }
      operator hid_t() const { return id; }
      bool ok() const { return id >= 0; }

    private:
      hid_t id;
      herr_t (*close)(hid_t);
    };

    // The snapshot is read with HDF5's C API, every object checked before it is read (a
    // damaged file may have an attribute of another type or shape, or a dataset of another
    // length than its size attribute says): deal.II's HDF5 classes, which wrote it, abort the
    // program (MPI_Abort) when an exception passes while they are open.

    /** A string attribute, fixed or variable length (deal.II and h5py write UTF-8 variable ones). */
    std::string string_attribute(const hid_t object, const char *name)
    {
      require(H5Aexists(object, name) > 0, std::string("it has no attribute '") + name + "'");
      const Handle a(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
      require(a.ok(), std::string("its attribute '") + name + "' cannot be opened");
      const Handle t(H5Aget_type(a), H5Tclose), space(H5Aget_space(a), H5Sclose);
      require(t.ok() && space.ok() && H5Tget_class(t) == H5T_STRING && H5Sget_simple_extent_npoints(space) == 1,
              std::string("its attribute '") + name + "' is not one string");
      std::string value;
      bool        ok = false;
      if (H5Tis_variable_str(t) > 0)
        {
          char        *buffer = nullptr;
          const Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
          H5Tset_size(memory, H5T_VARIABLE);
          H5Tset_cset(memory, H5Tget_cset(t));
          ok = H5Aread(a, memory, &buffer) >= 0 && buffer;
          if (ok)
            value = buffer;
          if (buffer)
            H5free_memory(buffer);
        }
      else
        {
          const std::size_t size = H5Tget_size(t);
          require(size > 0 && size < (std::size_t(1) << 30), std::string("its attribute '") + name + "' is damaged");
          std::string buffer(size, '\0');
          ok = H5Aread(a, t, buffer.data()) >= 0;
          value = buffer.c_str();
        }
      require(ok, std::string("its attribute '") + name + "' cannot be read");
      return value;
    }

    /** A numeric attribute holding one value; @p shown: its name in messages (with its group). */
    double number_attribute(const hid_t object, const std::string &name, std::string shown = "")
    {
      if (shown.empty())
        shown = name;
      require(H5Aexists(object, name.c_str()) > 0, "it has no attribute '" + shown + "'");
      const Handle a(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
      require(a.ok(), "its attribute '" + shown + "' cannot be opened");
      const Handle t(H5Aget_type(a), H5Tclose), space(H5Aget_space(a), H5Sclose);
      const auto   type_class = t.ok() ? H5Tget_class(t) : H5T_NO_CLASS;
      require(space.ok() && (type_class == H5T_INTEGER || type_class == H5T_FLOAT) &&
                H5Sget_simple_extent_npoints(space) == 1,
              "its attribute '" + shown + "' is not one number");
      double value = 0;
      require(H5Aread(a, H5T_NATIVE_DOUBLE, &value) >= 0, "its attribute '" + shown + "' cannot be read");
      return value;
    }

    /** A one-dimensional numeric dataset; @p size_attribute: its true length is in NAME_size. */
    template <typename T>
    std::vector<T> read_numbers(const hid_t group, const std::string &shown, const std::string &name,
                                const hid_t memory_type, const bool size_attribute = true)
    {
      require(H5Lexists(group, name.c_str(), H5P_DEFAULT) > 0, "it has no dataset '" + shown + "'");
      std::size_t n = 0;
      if (size_attribute)
        {
          const double size = number_attribute(group, name + "_size", shown + "_size");
          require(size >= 0 && size <= 4e9 && size == std::floor(size),
                  "its attribute '" + shown + "_size' is not a length");
          n = std::size_t(size);
        }
      const Handle set(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
      require(set.ok(), "its dataset '" + shown + "' cannot be opened");
      const Handle t(H5Dget_type(set), H5Tclose), space(H5Dget_space(set), H5Sclose);
      const auto   type_class = t.ok() ? H5Tget_class(t) : H5T_NO_CLASS;
      require(type_class == H5T_INTEGER || type_class == H5T_FLOAT, "its dataset '" + shown + "' is not numeric");
      hsize_t extent = 0;
      require(space.ok() && H5Sget_simple_extent_ndims(space) == 1 &&
                H5Sget_simple_extent_dims(space, &extent, nullptr) == 1,
              "its dataset '" + shown + "' is not a list");
      // A damaged extent must not make us allocate more than the file could hold.
      const std::size_t element = H5Tget_size(t);
      hsize_t           file_size = 0;
      const Handle      file(H5Iget_file_id(group), H5Fclose);
      require(element > 0 && file.ok() && H5Fget_filesize(file, &file_size) >= 0 && extent <= file_size / element,
              "its dataset '" + shown + "' claims more values than the file holds");
      if (!size_attribute)
        n = extent;
      // An empty list is written as one padding value.
      require(extent == std::max<std::size_t>(n, 1),
              "its dataset '" + shown + "' holds " + std::to_string(extent) + " values where its size says " +
                std::to_string(n));
      std::vector<T> v(extent);
      require(H5Dread(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0,
              "its dataset '" + shown + "' cannot be read");
      v.resize(n);
      return v;
    }

    Handle open_group(const hid_t file, const std::string &name)
    {
      require(H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0, "it has no group '" + name + "'");
      Handle g(H5Gopen2(file, name.c_str(), H5P_DEFAULT), H5Gclose);
      require(g.ok(), "its group '" + name + "' cannot be opened");
      return g;
    }

    /** Every value of @p v finite (and, with @p positive, > 0). */
    void require_finite(const std::vector<double> &v, const std::string &name, const bool positive = false)
    {
      for (std::size_t k = 0; k < v.size(); ++k)
        if (!std::isfinite(v[k]) || (positive && !(v[k] > 0)))
          {
            std::ostringstream s;
            s << "'" << name << "' [" << k << "] = " << v[k] << " is not a " << (positive ? "positive " : "")
              << "finite number";
            throw Problem{s.str()};
          }
    }

    Snapshot read_layout(const std::string &path)
    {
      const QuietHdf5 quiet;
      const Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
      require(file.ok(), "HDF5 cannot open it");
      require(H5Aexists(file, "format") > 0, "it has no 'format' attribute");
      if (const auto f = string_attribute(file, "format"); f != format_name)
        throw Problem{"its format is '" + f + "', not '" + format_name + "'"};

      Snapshot s;
      s.time                = number_attribute(file, "time");
      const double step     = number_attribute(file, "step");
      s.density             = number_attribute(file, "density");
      s.parameters          = string_attribute(file, "parameters");
      require(std::isfinite(s.time) && s.time >= 0, "its 'time' is not a time");
      require(step >= 0 && step <= 1e18 && step == std::floor(step), "its 'step' is not a step number");
      s.step = static_cast<unsigned long>(step);
      require(std::isfinite(s.density) && s.density > 0, "its 'density' is not a positive number");
      const auto dom = read_numbers<double>(file, "domain", "domain", H5T_NATIVE_DOUBLE, false);
      require(dom.size() == 4, "its dataset 'domain' does not hold four numbers (x_min, x_max, y_min, y_max)");
      require_finite(dom, "domain");
      s.domain = Domain{dom[0], dom[1], dom[2], dom[3]};
      require(s.domain.width() > 0 && s.domain.height() > 0, "its domain has no area");
      if (H5Lexists(file, "periodic_cell", H5P_DEFAULT) > 0)
        {
          const auto h = read_numbers<double>(file, "periodic_cell", "periodic_cell", H5T_NATIVE_DOUBLE, false);
          require(h.size() == 6, "its dataset 'periodic_cell' does not hold six numbers (a_x, a_y, b_x, b_y, x0, y0)");
          require_finite(h, "periodic_cell");
          require(h[0] * h[3] - h[2] * h[1] > 0, "its periodic cell has det [a b] <= 0");
          s.cell = PeriodicCell(h[0], h[1], h[2], h[3], h[4], h[5]);
          // A sheared cell of a simple shear tilts b only (Lees–Edwards); a tilted a is not read.
          require(h[1] == 0, "its periodic cell has a_y != 0 (a tilted a): not read yet");
          s.network.periodic = PeriodicBox{true, h[0], h[3], h[4], h[5], h[2]};
        }

      {
        const Handle b    = open_group(file, "bodies");
        const auto   x    = read_numbers<double>(b, "bodies/x", "x", H5T_NATIVE_DOUBLE);
        const std::size_t n = x.size();
        auto         body = [&](const char *name) {
          auto v = read_numbers<double>(b, std::string("bodies/") + name, name, H5T_NATIVE_DOUBLE);
          require(v.size() == n, std::string("its dataset 'bodies/") + name + "' has " + std::to_string(v.size()) +
                                   " values for " + std::to_string(n) + " bodies");
          return v;
        };
        s.discs.resize(n);
        s.discs.x     = x;
        s.discs.y     = body("y");
        s.discs.vx    = body("vx");
        s.discs.vy    = body("vy");
        s.discs.omega = body("omega");
        s.discs.theta = body("theta");
        const auto r  = body("radius");
        const auto a  = body("area");
        const auto soft = read_numbers<int>(b, "bodies/soft", "soft", H5T_NATIVE_INT);
        require(soft.size() == n, "its dataset 'bodies/soft' has another length than 'bodies/x'");
        for (const char *name : {"x", "y", "vx", "vy", "omega", "theta"})
          require_finite(name == std::string("x") ? s.discs.x : name == std::string("y") ? s.discs.y :
                         name == std::string("vx") ? s.discs.vx : name == std::string("vy") ? s.discs.vy :
                         name == std::string("omega") ? s.discs.omega : s.discs.theta,
                         std::string("bodies/") + name);
        require_finite(r, "bodies/radius", true);
        require_finite(a, "bodies/area", true);
        for (std::size_t i = 0; i < n; ++i)
          {
            require(soft[i] == 0 || soft[i] == 1, "'bodies/soft' [" + std::to_string(i) + "] is not 0 or 1");
            const auto &d = s.domain;
            require(s.discs.x[i] >= d.x_min && s.discs.x[i] <= d.x_max && s.discs.y[i] >= d.y_min &&
                      s.discs.y[i] <= d.y_max && r[i] < std::max(d.width(), d.height()),
                    "body " + std::to_string(i) + " lies outside its domain");
            s.discs.set_disc(i, r[i], s.density);
            s.discs.soft[i] = char(soft[i]);
            s.network.bodies.push_back({x[i], s.discs.y[i], a[i], r[i], soft[i] != 0});
          }
      }
      s.network.domain = s.domain;

      {
        const Handle c  = open_group(file, "contacts");
        const auto   ci = read_numbers<int>(c, "contacts/i", "i", H5T_NATIVE_INT);
        const std::size_t m = ci.size();
        auto         column = [&](const char *name) {
          auto v = read_numbers<double>(c, std::string("contacts/") + name, name, H5T_NATIVE_DOUBLE);
          require(v.size() == m, std::string("its dataset 'contacts/") + name + "' has " +
                                   std::to_string(v.size()) + " values for " + std::to_string(m) + " contacts");
          require_finite(v, std::string("contacts/") + name);
          return v;
        };
        const auto cj = read_numbers<int>(c, "contacts/j", "j", H5T_NATIVE_INT);
        require(cj.size() == m, "its dataset 'contacts/j' has another length than 'contacts/i'");
        const auto cx = column("x"), cy = column("y"), fx = column("fx"), fy = column("fy");
        const auto fn = column("normal_force"), ov = column("overlap");
        const int  n  = s.network.bodies.size();
        std::map<std::pair<int, int>, std::size_t> seen;
        for (std::size_t k = 0; k < m; ++k)
          {
            const int i = ci[k], j = cj[k];
            require(!(s.cell && j < 0), "contact " + std::to_string(k) + " is with a wall in a periodic cell");
            require(i >= 0 && i < n && j >= -4 && j < n && i != j,
                    "contact " + std::to_string(k) + " joins " + std::to_string(i) + " and " + std::to_string(j) +
                      ", not two of its " + std::to_string(n) + " bodies or a body and a wall (-1..-4)");
            const auto key = j < 0 ? std::make_pair(i, j) : std::make_pair(std::min(i, j), std::max(i, j));
            const auto [it, fresh] = seen.emplace(key, k);
            require(fresh, "contacts " + std::to_string(it->second) + " and " + std::to_string(k) + " both join " +
                             (j < 0 ? "body " + std::to_string(i) + " and wall " + std::to_string(j) :
                                      "bodies " + std::to_string(key.first) + " and " + std::to_string(key.second)));
            s.network.contacts.push_back({i, j, cx[k], cy[k], fx[k], fy[k], fn[k], ov[k]});
          }
      }

      {
        const Handle h   = open_group(file, "history");
        s.history_first  = read_numbers<std::uint32_t>(h, "history/first", "first", H5T_NATIVE_UINT32);
        s.history_second = read_numbers<std::uint32_t>(h, "history/second", "second", H5T_NATIVE_UINT32);
        s.history        = read_numbers<double>(h, "history/xi", "xi", H5T_NATIVE_DOUBLE);
        require(s.history_second.size() == s.history_first.size() && s.history.size() == s.history_first.size(),
                "its datasets 'history/first', 'second' and 'xi' differ in length");
        require_finite(s.history, "history/xi");
        const std::size_t n = s.network.bodies.size();
        for (std::size_t k = 0; k < s.history.size(); ++k)
          require(s.history_first[k] < s.history_second[k] && s.history_second[k] < n,
                  "its tangential history " + std::to_string(k) + " names the pair " +
                    std::to_string(s.history_first[k]) + ", " + std::to_string(s.history_second[k]) +
                    ", not two of its " + std::to_string(n) + " bodies in order");
      }
      return s;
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
      // Created here with room for the user block (deal.II's HDF5::File cannot ask for one),
      // then filled through deal.II.
      const QuietHdf5 quiet;
      const Handle    create(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
      const Handle    made(create.ok() && H5Pset_userblock(create, file_checksum::block_size) >= 0 ?
                             H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, create, H5P_DEFAULT) :
                             -1,
                           H5Fclose);
      if (!made.ok())
        throw InputError("cannot write the snapshot '" + tmp + "'");
    }
    {
      dealii::HDF5::File file(tmp, dealii::HDF5::File::FileAccessMode::open);
      file.set_attribute<int>("version", format_version);
      file.set_attribute<double>("time", time);
      file.set_attribute<double>("step", static_cast<double>(step));
      file.set_attribute<double>("density", density);
      file.write_dataset("domain",
                         std::vector<double>{domain.x_min, domain.x_max, domain.y_min, domain.y_max});
      if (const PeriodicCell *c = state.cell)
        file.write_dataset("periodic_cell", std::vector<double>{c->a_x(), c->a_y(), c->b_x(), c->b_y(),
                                                                c->origin_x(), c->origin_y()});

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
    // The two strings as fixed-length attributes (deal.II writes variable-length ones, kept in
    // HDF5's global heap, and HDF5 1.10 reads a damaged heap reference out of bounds: SIGSEGV in
    // H5HG_read, found by tests/fuzz/inputs). read_snapshot takes both kinds.
    {
      const QuietHdf5 quiet;
      const Handle    file(H5Fopen(tmp.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
      bool            ok = file.ok();
      for (const auto &[name, text] : {std::pair<const char *, std::string>{"format", format_name},
                                       std::pair<const char *, std::string>{"parameters", parameters}})
        {
          const Handle type(H5Tcopy(H5T_C_S1), H5Tclose), scalar(H5Screate(H5S_SCALAR), H5Sclose);
          ok = ok && H5Tset_size(type, std::max<std::size_t>(1, text.size())) >= 0 &&
               H5Tset_cset(type, H5T_CSET_UTF8) >= 0;
          const Handle a(ok ? H5Acreate2(file, name, type, scalar, H5P_DEFAULT, H5P_DEFAULT) : -1, H5Aclose);
          ok = ok && a.ok() && H5Awrite(a, type, text.empty() ? "" : text.data()) >= 0;
        }
      if (!ok)
        throw InputError("cannot write the snapshot '" + tmp + "'");
    }
    if (!file_checksum::write_block(tmp, user_block_magic))
      throw InputError("cannot write the snapshot '" + tmp + "'");
    std::filesystem::rename(tmp, path);
  }

  Snapshot read_snapshot(const std::string &path)
  {
    if (!std::filesystem::exists(path))
      throw InputError("the snapshot '" + path + "' does not exist");
    try
      {
        {
          // The signature search that tells an HDF5 file reads no HDF5 structure; the checksum
          // then vouches for the bytes read_layout() reads.
          const QuietHdf5 quiet;
          require(H5Fis_hdf5(path.c_str()) > 0, "it is not an HDF5 file");
        }
        file_checksum::check_block(path, user_block_magic, "snapshot");
        return read_layout(path);
      }
    catch (const Problem &p)
      {
        throw InputError("'" + path + "' is not a softpack snapshot: " + p.what);
      }
  }
} // namespace softpack
