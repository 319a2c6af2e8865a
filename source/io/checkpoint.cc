#include <softpack/base/input_error.h>
#include <softpack/io/checkpoint.h>

#include <hdf5.h>

#include "file_checksum.h"
#include "quiet_hdf5.h"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace softpack
{
  namespace
  {
    const std::string format_name = "softpack-checkpoint";
    // 2 (2026-12-21): a checksum of the contents; 1 had none and is still read, without the check.
    // 3 (2026-12-21): also a checksum of the file's bytes in an HDF5 user block ahead of them, checked
    // before HDF5 parses anything: a damaged HDF5 structure could crash libhdf5 itself.
    constexpr int format_version = 3;
    // The user block (file_checksum.h): HDF5 ignores it and finds its superblock after it.
    const std::string user_block_magic = "softpack checkpoint: FNV-1a of the bytes after this block ";

    /**
     * The contents checksum: FNV-1a (64 bit) over every entry in the index's order, its name, then
     * its values' bytes (native order: a checkpoint is resumed on the machine kind that wrote it).
     * It catches what the file's structure cannot betray: a flipped byte in a position or a mass.
     */
    using Checksum = file_checksum::Fnv1a;

    /** A root attribute opened with its type and dataspace (each -1 where HDF5 cannot), closed on exit. */
    struct OpenAttribute
    {
      OpenAttribute(const hid_t file, const char *name)
        : a(H5Aopen(file, name, H5P_DEFAULT))
        , t(a >= 0 ? H5Aget_type(a) : -1)
        , space(a >= 0 ? H5Aget_space(a) : -1)
      {}
      ~OpenAttribute()
      {
        if (t >= 0)
          H5Tclose(t);
        if (space >= 0)
          H5Sclose(space);
        if (a >= 0)
          H5Aclose(a);
      }
      OpenAttribute(const OpenAttribute &) = delete;
      OpenAttribute &operator=(const OpenAttribute &) = delete;
      const hid_t a, t, space;
    };

    /** An integer attribute of the root read as @p memory_type, or @p absent where the file has none. */
    template <typename T>
    T read_integer_attribute(const hid_t file, const char *name, const hid_t memory_type, const T absent)
    {
      if (H5Aexists(file, name) <= 0)
        return absent;
      const OpenAttribute attr(file, name);
      T                   value{};
      if (!(attr.t >= 0 && attr.space >= 0 && H5Tget_class(attr.t) == H5T_INTEGER &&
            H5Sget_simple_extent_npoints(attr.space) == 1 && H5Aread(attr.a, memory_type, &value) >= 0))
        throw std::runtime_error(std::string("its '") + name + "' attribute is damaged");
      return value;
    }

    struct Failure
    {
      std::string what;
    };

    void require(const bool ok, const std::string &what)
    {
      if (!ok)
        throw Failure{what};
    }

    void write_dataset(const hid_t file, const std::string &name, const hid_t file_type, const hid_t memory_type,
                       const void *data, const hsize_t n)
    {
      static const char dummy = 0;
      const hid_t       lcpl  = H5Pcreate(H5P_LINK_CREATE);
      H5Pset_create_intermediate_group(lcpl, 1);
      const hid_t space = H5Screate_simple(1, &n, nullptr);
      const hid_t set   = H5Dcreate2(file, name.c_str(), file_type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
      const bool  ok    = set >= 0 && H5Dwrite(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, n ? data : &dummy) >= 0;
      if (set >= 0)
        H5Dclose(set);
      H5Sclose(space);
      H5Pclose(lcpl);
      require(ok, "cannot write the dataset '" + name + "'");
    }

    /**
     * A one-dimensional dataset of the class @p expected (float or integer) read as
     * @p memory_type. What a damaged file may hold instead (another class, rank or type, an extent
     * larger than the file) is refused before anything is allocated or read.
     */
    template <typename T>
    std::vector<T> read_dataset(const hid_t file, const std::string &name, const hid_t memory_type,
                                const H5T_class_t expected)
    {
      require(H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0, "it has no dataset '" + name + "'");
      const hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
      require(set >= 0, "cannot open the dataset '" + name + "'");
      const hid_t space = H5Dget_space(set), type = H5Dget_type(set);
      hsize_t     n = 0, file_size = 0;
      const std::size_t element = type >= 0 ? H5Tget_size(type) : 0;
      const bool  one_d = space >= 0 && H5Sget_simple_extent_ndims(space) == 1 &&
                         H5Sget_simple_extent_dims(space, &n, nullptr) == 1;
      const bool  typed = type >= 0 && H5Tget_class(type) == expected && element > 0 &&
                         H5Fget_filesize(file, &file_size) >= 0 && n <= file_size / element;
      std::vector<T> v(one_d && typed ? n : 0);
      T              dummy{};
      const bool     ok = one_d && typed &&
                      H5Dread(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, n ? v.data() : &dummy) >= 0;
      if (type >= 0)
        H5Tclose(type);
      if (space >= 0)
        H5Sclose(space);
      H5Dclose(set);
      require(one_d, "the dataset '" + name + "' is not a list");
      require(typed, "the dataset '" + name + "' is not a list of " +
                       (expected == H5T_FLOAT ? "reals" : "integers") + " that the file can hold");
      require(ok, "cannot read the dataset '" + name + "'");
      return v;
    }

    std::string read_text(const hid_t file, const std::string &name)
    {
      const auto bytes = read_dataset<char>(file, name, H5T_NATIVE_CHAR, H5T_INTEGER);
      return std::string(bytes.begin(), bytes.end());
    }

    void write_text(const hid_t file, const std::string &name, const std::string &text)
    {
      write_dataset(file, name, H5T_STD_I8LE, H5T_NATIVE_CHAR, text.data(), text.size());
    }
  } // namespace

  void write_checkpoint(const StateArchive &archive, const std::string &path)
  {
    const std::string tmp = path + ".tmp";
    {
      const QuietHdf5 quiet;
      const hid_t create = H5Pcreate(H5P_FILE_CREATE);
      H5Pset_userblock(create, file_checksum::block_size);
      const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, create, H5P_DEFAULT);
      H5Pclose(create);
      if (file < 0)
        throw InputError("cannot write the checkpoint '" + tmp + "'");
      try
        {
          // The format attribute, then an index of the datasets ("r|i|t NAME" per line).
          const hid_t type = H5Tcopy(H5T_C_S1);
          H5Tset_size(type, format_name.size());
          const hid_t scalar = H5Screate(H5S_SCALAR);
          const hid_t a      = H5Acreate2(file, "format", type, scalar, H5P_DEFAULT, H5P_DEFAULT);
          require(a >= 0 && H5Awrite(a, type, format_name.c_str()) >= 0, "cannot write the format attribute");
          H5Aclose(a);
          const hid_t v = H5Acreate2(file, "version", H5T_STD_I32LE, scalar, H5P_DEFAULT, H5P_DEFAULT);
          require(v >= 0 && H5Awrite(v, H5T_NATIVE_INT, &format_version) >= 0, "cannot write the version");
          H5Aclose(v);
          H5Sclose(scalar);
          H5Tclose(type);

          std::ostringstream index;
          Checksum           sum;
          for (const auto &[name, values] : archive.real_arrays())
            {
              write_dataset(file, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), values.size());
              index << "r " << name << '\n';
              sum.add(name), sum.add(values.data(), values.size() * sizeof(double));
            }
          for (const auto &[name, values] : archive.integer_arrays())
            {
              write_dataset(file, name, H5T_STD_I64LE, H5T_NATIVE_INT64, values.data(), values.size());
              index << "i " << name << '\n';
              sum.add(name), sum.add(values.data(), values.size() * sizeof(std::int64_t));
            }
          for (const auto &[name, text] : archive.text_arrays())
            {
              write_text(file, name, text);
              index << "t " << name << '\n';
              sum.add(name), sum.add(text);
            }
          write_text(file, "index", index.str());
          const std::uint64_t checksum = sum.value();
          const hid_t         one      = H5Screate(H5S_SCALAR);
          const hid_t         c        = H5Acreate2(file, "checksum", H5T_STD_U64LE, one, H5P_DEFAULT, H5P_DEFAULT);
          require(c >= 0 && H5Awrite(c, H5T_NATIVE_UINT64, &checksum) >= 0, "cannot write the checksum");
          H5Aclose(c);
          H5Sclose(one);
        }
      catch (const Failure &f)
        {
          H5Fclose(file);
          throw InputError("cannot write the checkpoint '" + tmp + "': " + f.what);
        }
      if (H5Fclose(file) < 0 || !file_checksum::write_block(tmp, user_block_magic))
        throw InputError("cannot write the checkpoint '" + tmp + "'");
    }
    // On disk before the rename, so that even a crash of the machine keeps a whole file.
    if (const int fd = ::open(tmp.c_str(), O_RDONLY); fd >= 0)
      {
        ::fsync(fd);
        ::close(fd);
      }
    std::filesystem::rename(tmp, path);
  }

  StateArchive read_checkpoint(const std::string &path)
  {
    StateArchive c(path);
    file_checksum::check_block(path, user_block_magic, "checkpoint");
    const QuietHdf5 quiet;
    if (H5Fis_hdf5(path.c_str()) <= 0)
      throw InputError("'" + path + "' is not a softpack checkpoint: it is not an HDF5 file");
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0)
      throw InputError("'" + path + "' is not a softpack checkpoint: HDF5 cannot open it");
    try
      {
        require(H5Aexists(file, "format") > 0, "it has no 'format' attribute");
        {
          const OpenAttribute attr(file, "format");
          const hid_t         t = attr.t, space = attr.space;
          // One fixed-length string, as write() makes it: anything else is not read (a damaged
          // dataspace of many elements would overflow the buffer).
          const bool  one = t >= 0 && space >= 0 && H5Tget_class(t) == H5T_STRING && H5Tis_variable_str(t) == 0 &&
                           H5Sget_simple_extent_npoints(space) == 1 && H5Tget_size(t) > 0 && H5Tget_size(t) <= 1024;
          std::string format(one ? H5Tget_size(t) : 0, '\0');
          const bool  ok = one && H5Aread(attr.a, t, format.data()) >= 0;
          require(ok && format.c_str() == format_name, "its format is not '" + format_name + "'");
        }

        long long     version    = 1;
        std::uint64_t stored_sum = 0;
        try
          {
            version = read_integer_attribute<long long>(file, "version", H5T_NATIVE_LLONG, 1);
            if (version >= 2)
              stored_sum = read_integer_attribute<std::uint64_t>(file, "checksum", H5T_NATIVE_UINT64, 0);
          }
        catch (const std::runtime_error &e)
          {
            require(false, e.what());
          }
        require(version >= 2 ? H5Aexists(file, "checksum") > 0 : true, "it has no checksum");

        // Entries in the index's order (the checksum's); a name in the archive's maps is sorted.
        std::istringstream index(read_text(file, "index"));
        std::string        line;
        Checksum           sum;
        while (std::getline(index, line))
          {
            require(line.size() > 2 && line[1] == ' ', "its index is damaged");
            const std::string name = line.substr(2);
            require(!c.has(name), "its index names '" + name + "' twice");
            sum.add(name);
            if (line[0] == 'r')
              {
                const auto v = read_dataset<double>(file, name, H5T_NATIVE_DOUBLE, H5T_FLOAT);
                // softpack saves finite states only: a NaN or an infinity is damage.
                for (std::size_t k = 0; k < v.size(); ++k)
                  require(std::isfinite(v[k]), "the dataset '" + name + "' holds a value that is not finite (at " +
                                                 std::to_string(k) + ")");
                sum.add(v.data(), v.size() * sizeof(double));
                c.put(name, v);
              }
            else if (line[0] == 'i')
              {
                const auto v = read_dataset<std::int64_t>(file, name, H5T_NATIVE_INT64, H5T_INTEGER);
                sum.add(v.data(), v.size() * sizeof(std::int64_t));
                c.put_integers(name, v);
              }
            else if (line[0] == 't')
              {
                const std::string text = read_text(file, name);
                sum.add(text);
                c.put_text(name, text);
              }
            else
              require(false, "its index is damaged");
          }
        require(version < 2 || stored_sum == sum.value(),
                "its checksum does not match its contents (the file is damaged)");
      }
    catch (const Failure &f)
      {
        H5Fclose(file);
        throw InputError("'" + path + "' is not a softpack checkpoint: " + f.what);
      }
    H5Fclose(file);
    return c;
  }
} // namespace softpack
