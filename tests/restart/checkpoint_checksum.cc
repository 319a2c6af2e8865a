// The checkpoint's checksum (io/checkpoint.cc, format version 2): a byte flipped inside a
// dataset's values, which the file's structure cannot betray, is refused with a message that says
// so; the untouched file reads back exactly; a version-2 file without its checksum is refused; a
// version-1 file (written before the checksum, no attribute) is still read.
#include <softpack/base/input_error.h>
#include <softpack/base/state_archive.h>
#include <softpack/io/checkpoint.h>

#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace
{
  int n_failed = 0;

  void report(const std::string &what, const bool ok)
  {
    std::printf("%-64s %s\n", what.c_str(), ok ? "ok" : "FAILED");
    n_failed += !ok;
  }

  /** The message read_checkpoint refuses @p path with, or "" if it reads it. */
  std::string refusal(const std::string &path)
  {
    try
      {
        softpack::read_checkpoint(path);
        return "";
      }
    catch (const softpack::InputError &e)
      {
        return e.what();
      }
  }

  /** Where the values of dataset @p name start in the file (contiguous layout). */
  haddr_t data_offset(const std::string &path, const char *name)
  {
    const hid_t   file   = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t   set    = H5Dopen2(file, name, H5P_DEFAULT);
    const haddr_t offset = H5Dget_offset(set);
    H5Dclose(set);
    H5Fclose(file);
    return offset;
  }
} // namespace

int main()
{
  namespace fs = std::filesystem;
  softpack::StateArchive a;
  std::vector<double>    x(200);
  for (std::size_t k = 0; k < x.size(); ++k)
    x[k] = 0.001 * k + 0.5;
  a.put("discs/x", x);
  a.put_integers("run/step", std::vector<std::int64_t>{123456});
  a.put_text("parameters", "set Seed = 1\n");
  softpack::write_checkpoint(a, "good.h5");
  const auto back = softpack::read_checkpoint("good.h5");
  report("the untouched checkpoint reads back exactly", back.get_reals("discs/x") == x);

  // One byte of discs/x[100] flipped: a finite, plausible value (the mantissa's low byte).
  fs::copy_file("good.h5", "flipped.h5", fs::copy_options::overwrite_existing);
  {
    std::fstream f("flipped.h5", std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(data_offset("good.h5", "discs/x") + 100 * sizeof(double));
    const char c = static_cast<char>(f.get());
    f.seekp(data_offset("good.h5", "discs/x") + 100 * sizeof(double));
    f.put(static_cast<char>(c ^ 0x01));
  }
  const std::string flipped = refusal("flipped.h5");
  std::printf("  -> %s\n", flipped.c_str());
  report("a flipped byte in a value: refused for its checksum", flipped.find("checksum does not match") != std::string::npos);

  // Version 2 without the checksum: refused; version 1 without it (an older softpack's): read.
  for (const int version : {2, 1})
    {
      const std::string path = "v" + std::to_string(version) + ".h5";
      fs::copy_file("good.h5", path, fs::copy_options::overwrite_existing);
      const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
      H5Adelete(file, "checksum");
      const hid_t v = H5Aopen(file, "version", H5P_DEFAULT);
      H5Awrite(v, H5T_NATIVE_INT, &version);
      H5Aclose(v);
      H5Fclose(file);
      const std::string why = refusal(path);
      if (version == 2)
        report("version 2 without a checksum: refused (" + why.substr(why.rfind(':') + 2) + ")",
               why.find("no checksum") != std::string::npos);
      else
        report("version 1 (no checksum) still read", why.empty() && softpack::read_checkpoint(path).get_reals("discs/x") == x);
    }
  std::printf("%s\n", n_failed == 0 ? "all checks passed" : "SOME CHECKS FAILED");
  return n_failed == 0 ? 0 : 1;
}
