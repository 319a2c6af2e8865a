// Inputs that cannot crash softpack: a few hundred randomly damaged inputs (fixed seed) handed to
// softpack, each of which must end in exit 0, or in exit 2 with one line "softpack: error: ..."
// on stderr. Anything else is a failure: a signal, no end within the time limit (a hang), exit 1
// (an uncaught exception, "internal error"), exit 2 with more or other than that one line.
//
//  - parameter files (every prm/ and tutorials/ file): `softpack --validate`;
//  - CSV networks (particles.csv, contacts.csv exported from a small run): `softpack analyse
//    --particles P --contacts C`;
//  - HDF5 snapshots (that run's final.h5): `softpack analyse SNAPSHOT` and `softpack export`;
//  - checkpoints (a small run killed after its one checkpoint): `softpack run` with Resume = auto
//    into the damaged directory, through the executable only.
//
// Damage: truncation, flipped bytes, zeroed blocks, removed lines, fields, columns, datasets and
// attributes, duplicated rows, and huge or non-finite values (nan, inf, 1e308, -0, empty) in
// fields, datasets and attributes. The first three kinds run in a forked copy of this process
// calling softpack::main_command (what the executable's main calls), because starting the
// executable costs about 0.5 s (loading deal.II and its ~200 libraries); a few of those cases are
// also run through the executable, which must give the same exit status. The checkpoints go
// through the executable.
#include <softpack/app/commands.h>

#include <hdf5.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace
{
  // Seconds a case may take (a damaged input must be refused or run as fast as a good one);
  // SOFTPACK_FUZZ_TIMEOUT raises it for slow builds (sanitizers).
  int case_timeout()
  {
    const char *t = std::getenv("SOFTPACK_FUZZ_TIMEOUT");
    return t ? std::max(1, std::atoi(t)) : 20;
  }

  /** splitmix64: the same sequence on every platform (std's distributions are not). */
  struct Random
  {
    std::uint64_t state;
    std::uint64_t next()
    {
      std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
      z               = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z               = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      return z ^ (z >> 31);
    }
    std::size_t below(const std::size_t n) { return n == 0 ? 0 : next() % n; }
  };

  std::string read(const std::string &path)
  {
    std::ifstream      in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  void write(const std::string &path, const std::string &text)
  {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  }

  // ---------------------------------------------------------------------------------------------
  // Running a case.

  enum class Mode
  {
    in_process, // fork, then softpack::main_command(args) in the child
    executable  // fork, then exec the softpack executable
  };

  struct Outcome
  {
    bool        failure = false;
    bool        accepted = false; // exit 0 (else: refused cleanly, exit 2)
    int         code     = -1;    // exit status, or -signal
    std::string detail;           // for a failure: what happened and what softpack printed
  };

  /**
   * Runs softpack with @p args. @p may_stop: exit 3 with one line "softpack: run stopped: ..."
   * is clean as well: a resumed run whose checkpoint has a wrong value that nothing in the file
   * betrays runs into the instability check, which stops it and saves its last good state (since
   * format version 2 the checksum refuses such a value first; a version-1 file has none:
   * doc/user-guide.md, "Checkpoints and resuming an interrupted run").
   */
  /**
   * stderr without the lines AddressSanitizer adds under scripts/sanitize.sh: with
   * allocator_may_return_null=1 it notes each allocation it refuses ("==PID==WARNING:
   * AddressSanitizer failed to allocate ..."; libhdf5 asks for 2^63 bytes on some damaged files,
   * and then reports an error). Those lines are the sanitizer's, not softpack's; nothing else is
   * dropped, and the Release build never writes them.
   */
  std::string without_sanitizer_notes(const std::string &err)
  {
    std::string kept;
    std::size_t begin = 0;
    while (begin < err.size())
      {
        std::size_t end = err.find('\n', begin);
        end             = end == std::string::npos ? err.size() : end + 1;
        const std::string line = err.substr(begin, end - begin);
        const bool note = line.rfind("==", 0) == 0 && line.find("==WARNING: AddressSanitizer failed to allocate") != std::string::npos;
        if (!note)
          kept += line;
        begin = end;
      }
    return kept;
  }

  Outcome run_case(const std::vector<std::string> &args, const Mode mode, const bool may_stop = false)
  {
    std::fflush(nullptr);
    std::cout.flush();
    const int   timeout = case_timeout();
    const pid_t pid     = fork();
    if (pid == 0)
      {
        const int out = open("case.stdout", O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = open("case.stderr", O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(out, 1);
        dup2(err, 2);
        close(out);
        close(err);
        alarm(timeout); // kept across exec: SIGALRM ends a case that does not end
        if (mode == Mode::executable)
          {
            std::vector<char *> argv{const_cast<char *>(SOFTPACK_BINARY)};
            for (const auto &a : args)
              argv.push_back(const_cast<char *>(a.c_str()));
            argv.push_back(nullptr);
            execv(SOFTPACK_BINARY, argv.data());
            _exit(127);
          }
        const int code = softpack::main_command(args);
        std::cout.flush();
        std::cerr.flush();
        // _exit: the static destructors and atexit handlers of deal.II and the libraries it
        // loads take longer than most cases (about 70 ms); the cases run through the executable
        // have them.
        _exit(code);
      }
    int status = 0;
    waitpid(pid, &status, 0);
    Outcome           o;
    const std::string err = without_sanitizer_notes(read("case.stderr"));
    if (WIFSIGNALED(status))
      {
        o.code    = -WTERMSIG(status);
        o.failure = true;
        o.detail  = WTERMSIG(status) == SIGALRM ? "no end within " + std::to_string(timeout) + " s" :
                                                  std::string("killed by signal ") + strsignal(WTERMSIG(status));
      }
    else
      {
        o.code = WEXITSTATUS(status);
        if (o.code == 0)
          o.accepted = true;
        else if (o.code == 2)
          {
            const bool one_line = !err.empty() && err.find('\n') == err.size() - 1;
            const bool clear    = err.rfind("softpack: error: ", 0) == 0 && err.find("internal error") == std::string::npos;
            if (!(one_line && clear))
              {
                o.failure = true;
                o.detail  = "exit 2 without one clear line";
              }
          }
        else if (o.code == 3 && may_stop)
          {
            const bool one_line = !err.empty() && err.find('\n') == err.size() - 1;
            if (!one_line || err.rfind("softpack: run stopped: ", 0) != 0)
              {
                o.failure = true;
                o.detail  = "exit 3 without one clear line";
              }
          }
        else
          {
            o.failure = true;
            o.detail  = "exit " + std::to_string(o.code);
          }
      }
    if (o.failure)
      o.detail += "; stderr: " + err.substr(0, 600);
    return o;
  }

  struct Tally
  {
    std::string name;
    unsigned    n = 0, accepted = 0, refused = 0, failed = 0;
  };

  unsigned n_failures_total = 0;

  // With SOFTPACK_FUZZ_TIMES set, the seconds each part took (on stderr, not in the output).
  void lap(const char *what)
  {
    static auto t = std::chrono::steady_clock::now();
    if (std::getenv("SOFTPACK_FUZZ_TIMES"))
      std::fprintf(stderr, "time: %-28s %6.2f s\n", what,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count());
    t = std::chrono::steady_clock::now();
  }

  /** Runs one damaged case, counts it, and keeps the input of a failure in failures/. */
  void count(Tally &t, const std::vector<std::string> &args, const Mode mode, const std::string &what,
             const std::vector<std::string> &inputs, const bool may_stop = false)
  {
    const Outcome o = run_case(args, mode, may_stop);
    ++t.n;
    // Every case and how it ended, for a look at what was refused and why.
    static std::ofstream log("cases.log");
    std::string          err = read("case.stderr");
    log << t.name << " " << t.n << " (" << what << "): exit " << o.code << ": " << err.substr(0, err.find('\n'))
        << std::endl;
    if (o.failure)
      {
        ++t.failed;
        ++n_failures_total;
        const std::string keep = "failures/" + t.name + "_" + std::to_string(t.n);
        fs::create_directories(keep);
        for (const auto &f : inputs)
          if (fs::is_regular_file(f))
            fs::copy_file(f, keep + "/" + fs::path(f).filename().string(), fs::copy_options::overwrite_existing);
        std::printf("FAILURE %s case %u (%s): %s\n  kept in %s\n", t.name.c_str(), t.n, what.c_str(), o.detail.c_str(),
                    keep.c_str());
      }
    else if (o.accepted)
      ++t.accepted;
    else
      ++t.refused;
  }

  void print(const Tally &t, const bool with_split = true)
  {
    if (with_split)
      std::printf("%-28s %4u cases: %4u accepted, %4u refused cleanly, %u failures\n", t.name.c_str(), t.n,
                  t.accepted, t.refused, t.failed);
    else
      std::printf("%-28s %4u cases: %4u resumed, refused or stopped cleanly, %u failures\n", t.name.c_str(), t.n,
                  t.accepted + t.refused, t.failed);
  }

  // ---------------------------------------------------------------------------------------------
  // Damage to text (prm, CSV).

  const std::vector<std::string> bad_numbers = {"nan", "inf", "-inf", "1e308", "-1e308", "-0", "", "1e-320",
                                                "4294967296", "-1", "0", "x", "1e999", "99999999999999999999"};

  std::vector<std::string> lines_of(const std::string &text)
  {
    std::vector<std::string> lines;
    std::stringstream        s(text);
    for (std::string l; std::getline(s, l);)
      lines.push_back(l);
    return lines;
  }

  std::string joined(const std::vector<std::string> &lines)
  {
    std::string t;
    for (const auto &l : lines)
      t += l + "\n";
    return t;
  }

  /** Byte-level damage, any file. */
  std::string damage_bytes(std::string data, Random &r, std::string &what)
  {
    switch (r.below(4))
      {
        case 0:
          {
            const std::size_t n = r.below(data.size());
            what                = "truncated to " + std::to_string(n) + " bytes";
            data.resize(n);
            break;
          }
        case 1:
          {
            const std::size_t k = 1 + r.below(8);
            what                = std::to_string(k) + " bytes flipped";
            for (std::size_t i = 0; i < k && !data.empty(); ++i)
              data[r.below(data.size())] ^= char(1 + r.below(255));
            break;
          }
        case 2:
          {
            const std::size_t at = r.below(data.size()), n = std::min<std::size_t>(64, data.size() - at);
            what                 = "64 bytes zeroed";
            std::fill(data.begin() + at, data.begin() + at + n, '\0');
            break;
          }
        default:
          {
            // Eight bytes (aligned, where doubles lie) replaced by a huge or non-finite double.
            const double values[] = {std::numeric_limits<double>::quiet_NaN(), INFINITY, -INFINITY, 1e308, -0.0,
                                     -1.0, 4.9e-324};
            const double v        = values[r.below(7)];
            what                  = "a double set to " + std::to_string(v);
            if (data.size() >= 8)
              std::memcpy(&data[8 * r.below(data.size() / 8)], &v, 8);
            break;
          }
      }
    return data;
  }

  /** Damage to a prm file. */
  std::string damage_prm(const std::string &text, Random &r, std::string &what)
  {
    auto lines = lines_of(text);
    if (lines.empty())
      return text;
    const std::size_t k = r.below(lines.size());
    switch (r.below(6))
      {
        case 0:
          what = "line " + std::to_string(k + 1) + " removed";
          lines.erase(lines.begin() + k);
          return joined(lines);
        case 1:
          what = "line " + std::to_string(k + 1) + " twice";
          lines.insert(lines.begin() + k, lines[k]);
          return joined(lines);
        case 2:
          {
            // A value replaced (a `set` line chosen at random).
            std::vector<std::size_t> sets;
            for (std::size_t i = 0; i < lines.size(); ++i)
              if (lines[i].find("set ") != std::string::npos && lines[i].find('=') != std::string::npos)
                sets.push_back(i);
            if (sets.empty())
              return text;
            const std::size_t i = sets[r.below(sets.size())];
            const std::string v = bad_numbers[r.below(bad_numbers.size())];
            what                = "value of line " + std::to_string(i + 1) + " set to '" + v + "'";
            lines[i]            = lines[i].substr(0, lines[i].find('=') + 1) + " " + v;
            return joined(lines);
          }
        case 3:
          what = "an 'end' or 'subsection' line removed";
          for (std::size_t i = 0; i < lines.size(); ++i)
            if (const auto &l = lines[(k + i) % lines.size()];
                l.find("end") != std::string::npos || l.find("subsection") != std::string::npos)
              {
                lines.erase(lines.begin() + (k + i) % lines.size());
                break;
              }
          return joined(lines);
        case 4:
          what = "a line of 100000 characters";
          lines.insert(lines.begin() + k, "set " + std::string(100000, 'x') + " = 1");
          return joined(lines);
        default:
          return damage_bytes(text, r, what);
      }
  }

  /** Damage to a CSV file. */
  std::string damage_csv(const std::string &text, Random &r, std::string &what)
  {
    auto lines = lines_of(text);
    if (lines.size() < 2)
      return text;
    const std::size_t row = 1 + r.below(lines.size() - 1);
    auto              fields = [](const std::string &l) {
      std::vector<std::string> f;
      std::stringstream        s(l);
      for (std::string x; std::getline(s, x, ',');)
        f.push_back(x);
      return f;
    };
    auto line_of = [](const std::vector<std::string> &f) {
      std::string l;
      for (std::size_t i = 0; i < f.size(); ++i)
        l += (i ? "," : "") + f[i];
      return l;
    };
    switch (r.below(7))
      {
        case 0:
          {
            auto        f = fields(lines[row]);
            const auto  c = r.below(f.size());
            const auto &v = bad_numbers[r.below(bad_numbers.size())];
            what          = "line " + std::to_string(row + 1) + ", field " + std::to_string(c + 1) + " = '" + v + "'";
            f[c]          = v;
            lines[row]    = line_of(f);
            return joined(lines);
          }
        case 1:
          {
            // A column removed (header and rows).
            const auto c = r.below(fields(lines[0]).size());
            what         = "column " + std::to_string(c + 1) + " removed";
            for (auto &l : lines)
              {
                auto f = fields(l);
                if (c < f.size())
                  f.erase(f.begin() + c);
                l = line_of(f);
              }
            return joined(lines);
          }
        case 2:
          what = "line " + std::to_string(row + 1) + " twice";
          lines.push_back(lines[row]);
          return joined(lines);
        case 3:
          {
            // The row again with its first two fields swapped (a contact j,i after i,j).
            auto f = fields(lines[row]);
            if (f.size() >= 2)
              std::swap(f[0], f[1]);
            what = "line " + std::to_string(row + 1) + " again with its first two fields swapped";
            lines.push_back(line_of(f));
            return joined(lines);
          }
        case 4:
          what = "line " + std::to_string(row + 1) + " removed";
          lines.erase(lines.begin() + row);
          return joined(lines);
        case 5:
          {
            // One field of every row huge or non-finite.
            const auto  c = r.below(fields(lines[0]).size());
            const auto &v = bad_numbers[r.below(6)];
            what          = "column " + std::to_string(c + 1) + " all '" + v + "'";
            for (std::size_t i = 1; i < lines.size(); ++i)
              {
                auto f = fields(lines[i]);
                if (c < f.size())
                  f[c] = v;
                lines[i] = line_of(f);
              }
            return joined(lines);
          }
        default:
          return damage_bytes(text, r, what);
      }
  }

  // ---------------------------------------------------------------------------------------------
  // Damage to HDF5 files through the HDF5 library (fields that go, values that are wrong).

  struct Objects
  {
    std::vector<std::string> datasets;
    std::vector<std::pair<std::string, std::string>> attributes; // object, name
  };

  herr_t collect(hid_t, const char *name, const H5O_info_t *info, void *data)
  {
    auto &o = *static_cast<Objects *>(data);
    if (info->type == H5O_TYPE_DATASET)
      o.datasets.emplace_back(name);
    return 0;
  }

  herr_t collect_attribute(hid_t, const char *name, const H5A_info_t *, void *data)
  {
    static_cast<std::vector<std::string> *>(data)->emplace_back(name);
    return 0;
  }

  Objects objects_of(const hid_t file)
  {
    Objects o;
    H5Ovisit2(file, H5_INDEX_NAME, H5_ITER_INC, collect, &o, H5O_INFO_BASIC);
    std::vector<std::string> groups{"."};
    for (const char *g : {"bodies", "contacts", "history", "soft_nodes"})
      if (H5Lexists(file, g, H5P_DEFAULT) > 0)
        groups.emplace_back(g);
    for (const auto &g : groups)
      {
        std::vector<std::string> names;
        H5Aiterate_by_name(file, g.c_str(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_attribute, &names,
                           H5P_DEFAULT);
        for (const auto &n : names)
          o.attributes.emplace_back(g, n);
      }
    return o;
  }

  /** Semantic damage to an HDF5 file in place; false if the file could not be opened. */
  bool damage_hdf5(const std::string &path, Random &r, std::string &what)
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (file < 0)
      return false;
    const Objects o      = objects_of(file);
    const double  values[] = {std::numeric_limits<double>::quiet_NaN(), INFINITY, -INFINITY, 1e308, -1e308,
                             -0.0, -1.0, 0.0, 4294967295.0, 1e19};
    const double  v        = values[r.below(10)];
    switch (o.datasets.empty() ? 3 : r.below(4))
      {
        case 0:
          {
            const auto &d = o.datasets[r.below(o.datasets.size())];
            what          = "dataset '" + d + "' removed";
            H5Ldelete(file, d.c_str(), H5P_DEFAULT);
            break;
          }
        case 1:
          {
            // One value of a dataset set to v (integers take what converts: HDF5 clips).
            const auto &d   = o.datasets[r.below(o.datasets.size())];
            const hid_t set = H5Dopen2(file, d.c_str(), H5P_DEFAULT), space = H5Dget_space(set);
            const auto  n   = H5Sget_simple_extent_npoints(space);
            if (n > 0)
              {
                std::vector<double> x(n);
                if (H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x.data()) >= 0)
                  {
                    const auto k = r.below(n);
                    x[k]         = v;
                    H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x.data());
                    what = "dataset '" + d + "' [" + std::to_string(k) + "] = " + std::to_string(v);
                  }
              }
            H5Sclose(space);
            H5Dclose(set);
            break;
          }
        case 2:
          {
            // A dataset replaced by one value shorter or longer, of the same type.
            const auto &d   = o.datasets[r.below(o.datasets.size())];
            const hid_t set = H5Dopen2(file, d.c_str(), H5P_DEFAULT), space = H5Dget_space(set);
            const hid_t type = H5Dget_type(set);
            hsize_t     n = H5Sget_simple_extent_npoints(space), size = H5Tget_size(type);
            std::vector<char> bytes(n * size + size);
            H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
            H5Sclose(space);
            H5Dclose(set);
            H5Ldelete(file, d.c_str(), H5P_DEFAULT);
            const hsize_t m = r.below(2) && n > 0 ? n - 1 : n + 1;
            const hid_t   s2 = H5Screate_simple(1, &m, nullptr);
            if (m > 0)
              {
                const hid_t d2 = H5Dcreate2(file, d.c_str(), type, s2, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
                H5Dwrite(d2, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
                H5Dclose(d2);
              }
            H5Sclose(s2);
            H5Tclose(type);
            what = "dataset '" + d + "' of " + std::to_string(m) + " values instead of " + std::to_string(n);
            break;
          }
        default:
          {
            if (o.attributes.empty())
              break;
            const auto &[g, a] = o.attributes[r.below(o.attributes.size())];
            const hid_t object  = H5Oopen(file, g.c_str(), H5P_DEFAULT);
            if (r.below(2))
              {
                what = "attribute '" + g + "/" + a + "' removed";
                H5Adelete(object, a.c_str());
              }
            else
              {
                // Replaced by one number (a string one becomes a number: another type).
                what = "attribute '" + g + "/" + a + "' = " + std::to_string(v);
                H5Adelete(object, a.c_str());
                const hid_t scalar = H5Screate(H5S_SCALAR);
                const hid_t attr   = H5Acreate2(object, a.c_str(), H5T_IEEE_F64LE, scalar, H5P_DEFAULT, H5P_DEFAULT);
                H5Awrite(attr, H5T_NATIVE_DOUBLE, &v);
                H5Aclose(attr);
                H5Sclose(scalar);
              }
            H5Oclose(object);
          }
      }
    H5Fclose(file);
    return true;
  }

  /** A damaged copy of @p seed at @p path: bytes, or (half the time) fields through HDF5. */
  std::string damage_hdf5_file(const std::string &seed, const std::string &path, Random &r)
  {
    std::string what;
    if (r.below(2))
      write(path, damage_bytes(read(seed), r, what));
    else
      {
        fs::copy_file(seed, path, fs::copy_options::overwrite_existing);
        if (!damage_hdf5(path, r, what) || what.empty())
          what = "unchanged";
      }
    return what;
  }

  // ---------------------------------------------------------------------------------------------
  // The inputs the damage starts from.

  std::string small_run_prm(const std::string &dir, const unsigned n, const std::string &extra = "")
  {
    return "include " + std::string(SOURCE_DIR) + "/../../prm/hard_discs.prm\n" + "set Output directory = " + dir +
           "\nsubsection Particles\n  set Number of particles = " + std::to_string(n) +
           "\nend\nsubsection Analysis\n  set Cell analysis = false\nend\n"
           "subsection Output\n  set Testing = true\nend\n" +
           extra;
  }

  // Resumed runs: one checkpoint at step 100000, the end at 130000 (12 discs jam after about
  // 223000 steps): a run killed after its checkpoint resumes for 30000 steps (about 0.05 s).
  const std::string resume_extra = "subsection Time integration\n  set Maximum number of steps = 130000\nend\n"
                                   "subsection Checkpoint\n  set Step interval = 100000\n  set Interval = 0\n"
                                   "  set Resume = auto\nend\n";

  /** A run killed after its checkpoint: directory @p dir holds what it left. */
  bool killed_run(const std::string &dir)
  {
    for (int attempt = 0; attempt < 5; ++attempt)
      {
        fs::remove_all(dir);
        write("killed.prm", small_run_prm(dir, 12, resume_extra));
        std::fflush(nullptr);
        const pid_t pid = fork();
        if (pid == 0)
          {
            const int null = open("/dev/null", O_WRONLY);
            dup2(null, 1);
            dup2(null, 2);
            std::exit(softpack::main_command({"run", "killed.prm"}));
          }
        int  status = 0;
        bool caught = false;
        while (waitpid(pid, &status, WNOHANG) == 0)
          {
            if (fs::exists(dir + "/checkpoint.h5"))
              {
                kill(pid, SIGKILL);
                waitpid(pid, &status, 0);
                caught = true;
                break;
              }
            std::this_thread::sleep_for(std::chrono::microseconds(200));
          }
        if (caught && fs::exists(dir + "/checkpoint.h5"))
          {
            fs::remove(dir + "/checkpoint.h5.tmp");
            return true;
          }
      }
    return false;
  }

  void copy_directory(const std::string &from, const std::string &to)
  {
    fs::remove_all(to);
    fs::copy(from, to, fs::copy_options::recursive);
  }

  /** A deliberate case: prints what softpack said (one line) and its exit status. */
  void show(const std::string &what, const std::vector<std::string> &args)
  {
    const Outcome o = run_case(args, Mode::in_process);
    std::string   err = read("case.stderr");
    if (!err.empty() && err.back() == '\n')
      err.pop_back();
    std::printf("# %s\nexit %d%s\n%s\n", what.c_str(), o.code, o.failure ? " (FAILURE)" : "", err.c_str());
    n_failures_total += o.failure || o.code != 2;
  }
} // namespace

int main()
{
  fs::remove_all("failures");

  // The seeds: a small run's final.h5 and its network as CSV; a run killed after its checkpoint.
  write("seed.prm", small_run_prm("seed_run", 30));
  const Outcome seed_run = run_case({"run", "seed.prm"}, Mode::in_process);
  const Outcome seed_csv = run_case({"export", "seed_run/final.h5", "seed_csv"}, Mode::in_process);
  const bool    killed   = killed_run("seed_checkpoint");
  std::printf("seed run (30 discs): exit %d; export: exit %d; run killed after its checkpoint: %s\n",
              seed_run.code, seed_csv.code, killed ? "yes" : "NO");
  if (seed_run.code != 0 || seed_csv.code != 0 || !killed)
    return 1;

  lap("seeds");
  std::vector<std::string> prm_seeds;
  for (const auto &dir : {std::string(SOURCE_DIR) + "/../../prm", std::string(SOURCE_DIR) + "/../../tutorials"})
    for (const auto &e : fs::recursive_directory_iterator(dir))
      if (e.path().extension() == ".prm")
        prm_seeds.push_back(e.path().string());
  std::sort(prm_seeds.begin(), prm_seeds.end());

  // The undamaged inputs are accepted.
  {
    unsigned n_ok = 0;
    for (const auto &p : prm_seeds)
      n_ok += run_case({"--validate", p}, Mode::in_process).code == 0;
    std::printf("undamaged: %u of %zu parameter files valid\n", n_ok, prm_seeds.size());
    const auto csv = run_case({"analyse", "--particles", "seed_csv/particles.csv", "--contacts",
                               "seed_csv/contacts.csv", "-o", "out", "--no-figures"},
                              Mode::in_process);
    const auto h5  = run_case({"analyse", "seed_run/final.h5", "-o", "out", "--no-figures"}, Mode::in_process);
    copy_directory("seed_checkpoint", "resumed");
    write("resumed.prm", small_run_prm("resumed", 12, resume_extra));
    const auto resumed = run_case({"run", "resumed.prm"}, Mode::executable);
    std::printf("undamaged: CSV analysed: exit %d; snapshot analysed: exit %d; checkpoint resumed: exit %d, %s\n",
                csv.code, h5.code, resumed.code,
                read("case.stdout").find("resuming from resumed/checkpoint.h5 at step 100000") != std::string::npos ?
                  "from step 100000" :
                  "NOT RESUMED");
  }

  lap("undamaged");
  // What the fuzzing found, kept as deliberate cases with their messages.
  {
    const std::string p = read("seed_csv/particles.csv"), c = read("seed_csv/contacts.csv");
    auto lines = lines_of(c);
    fs::create_directories("dup");
    write("dup/particles.csv", p);
    // The same pair twice in the same order, in both orders, and a particle twice with one wall.
    std::string body_row, wall_row;
    for (std::size_t k = 1; k < lines.size(); ++k)
      (lines[k][lines[k].find(',') + 1] == '-' ? wall_row : body_row) = lines[k]; // j < 0: a wall
    auto swapped = [](const std::string &row) {
      const auto a = row.find(','), b = row.find(',', a + 1);
      return row.substr(a + 1, b - a - 1) + "," + row.substr(0, a) + row.substr(b);
    };
    write("dup/same_order.csv", c + body_row + "\n");
    write("dup/both_orders.csv", c + swapped(body_row) + "\n");
    write("dup/wall_twice.csv", c + wall_row + "\n");
    for (const char *f : {"same_order", "both_orders", "wall_twice"})
      show(std::string("a contact listed twice: ") + f,
           {"analyse", "--particles", "dup/particles.csv", "--contacts", std::string("dup/") + f + ".csv", "-o",
            "out", "--no-figures"});
    write("a_file", "not a directory\n");
    show("analyse -o naming an existing file",
         {"analyse", "seed_run/final.h5", "-o", "a_file", "--no-figures"});
    show("analyse -o below an existing file", {"analyse", "seed_run/final.h5", "-o", "a_file/sub", "--no-figures"});
    show("export into an existing file", {"export", "seed_run/final.h5", "a_file"});
    write("output_is_a_file.prm", small_run_prm("a_file", 12));
    show("run with an Output directory that is an existing file", {"run", "output_is_a_file.prm"});
    write("self_include.prm", "include self_include.prm\n");
    show("a parameter file that includes itself", {"--validate", "self_include.prm"});
  }

  lap("deliberate");
  // SOFTPACK_FUZZ_SEED: other damage than the reference output's, to look for more.
  Random random{std::getenv("SOFTPACK_FUZZ_SEED") ? std::strtoull(std::getenv("SOFTPACK_FUZZ_SEED"), nullptr, 10) :
                                                    20261215ull};
  std::vector<Tally> tallies;

  // Parameter files: `softpack --validate`.
  {
    Tally t{"prm --validate"};
    for (int k = 0; k < 121; ++k)
      {
        const auto &seed = prm_seeds[k % prm_seeds.size()];
        std::string what;
        write("case.prm", damage_prm(read(seed), random, what));
        count(t, {"--validate", "case.prm"}, Mode::in_process, fs::path(seed).filename().string() + ": " + what,
              {"case.prm"});
      }
    tallies.push_back(t);
  }

  lap("prm");
  // CSV networks: `softpack analyse --particles --contacts`.
  {
    Tally t{"csv analyse"};
    fs::create_directories("csv");
    for (int k = 0; k < 120; ++k)
      {
        std::string what;
        const bool  particles = k % 2 == 0;
        write("csv/particles.csv", read("seed_csv/particles.csv"));
        write("csv/contacts.csv", read("seed_csv/contacts.csv"));
        const std::string file = particles ? "csv/particles.csv" : "csv/contacts.csv";
        write(file, damage_csv(read(file), random, what));
        count(t, {"analyse", "--particles", "csv/particles.csv", "--contacts", "csv/contacts.csv", "-o", "out",
                  "--no-figures"},
              Mode::in_process, file + ": " + what, {"csv/particles.csv", "csv/contacts.csv"});
      }
    tallies.push_back(t);
  }

  lap("csv");
  // Snapshots: `softpack analyse SNAPSHOT`, and every fourth also `softpack export`.
  {
    Tally t{"h5 analyse, export"};
    for (int k = 0; k < 100; ++k)
      {
        const std::string what = damage_hdf5_file("seed_run/final.h5", "case.h5", random);
        count(t, {"analyse", "case.h5", "-o", "out", "--no-figures"}, Mode::in_process, "analyse: " + what,
              {"case.h5"});
        if (k % 4 == 0)
          count(t, {"export", "case.h5", "exported"}, Mode::in_process, "export: " + what, {"case.h5"});
      }
    tallies.push_back(t);
  }

  lap("h5");
  // The same exit status from the executable as from main_command, for a few of each kind.
  {
    Tally    t{"executable = main_command"};
    Random   again{7};
    unsigned n_differ = 0;
    for (int k = 0; k < 6; ++k)
      {
        std::string              what;
        std::vector<std::string> args;
        if (k % 3 == 0)
          {
            write("case.prm", damage_prm(read(prm_seeds[k]), again, what));
            args = {"--validate", "case.prm"};
          }
        else if (k % 3 == 1)
          {
            write("csv/particles.csv", read("seed_csv/particles.csv"));
            write("csv/contacts.csv", damage_csv(read("seed_csv/contacts.csv"), again, what));
            args = {"analyse", "--particles", "csv/particles.csv", "--contacts", "csv/contacts.csv", "-o", "out",
                    "--no-figures"};
          }
        else
          {
            what = damage_hdf5_file("seed_run/final.h5", "case.h5", again);
            args = {"analyse", "case.h5", "-o", "out", "--no-figures"};
          }
        const Outcome a = run_case(args, Mode::in_process), b = run_case(args, Mode::executable);
        ++t.n;
        if (a.code != b.code)
          {
            ++n_differ;
            ++n_failures_total;
            std::printf("FAILURE: %s: exit %d from main_command, %d from the executable\n", what.c_str(), a.code,
                        b.code);
          }
      }
    std::printf("%-28s %4u cases: %u differ\n", t.name.c_str(), t.n, n_differ);
  }

  lap("exec");
  // Checkpoints: the run resumed from a damaged checkpoint.h5, through the executable.
  {
    Tally t{"checkpoint resume"};
    for (int k = 0; k < 24; ++k)
      {
        copy_directory("seed_checkpoint", "resume");
        write("resume.prm", small_run_prm("resume", 12, resume_extra));
        const std::string what = damage_hdf5_file("seed_checkpoint/checkpoint.h5", "resume/checkpoint.h5", random);
        count(t, {"run", "resume.prm"}, Mode::executable, what, {"resume/checkpoint.h5"}, true);
      }
    tallies.push_back(t);
  }

  lap("checkpoint");
  std::printf("\n");
  unsigned n_cases = 0;
  for (const auto &t : tallies)
    {
      // Resumed runs read a checkpoint whose bytes differ from run to run (its wall-clock time,
      // HDF5's modification times): how each case ended is in cases.log, not in the output.
      print(t, t.name != "checkpoint resume");
      n_cases += t.n;
    }
  std::printf("damaged inputs: %u, failures: %u\n", n_cases, n_failures_total);
  return n_failures_total == 0 ? 0 : 1;
}
