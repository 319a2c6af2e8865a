// A checkpoint's per-rank parts (parallel/rank_archives.h): each rank's part travels to rank 0
// as bytes (names, then arrays), one MPI_Gatherv, so that one file holds the whole run.
#include <softpack/base/input_error.h>
#include <softpack/base/mpi.h>
#include <softpack/parallel/rank_archives.h>

#include <mpi.h>

#include <cstdint>
#include <cstring>

namespace softpack
{
  namespace
  {
    void put_bytes(std::vector<char> &out, const void *data, const std::size_t n)
    {
      const char *c = static_cast<const char *>(data);
      out.insert(out.end(), c, c + n);
    }

    void put_size(std::vector<char> &out, const std::uint64_t n) { put_bytes(out, &n, sizeof n); }

    // The entries of @p a whose names start with @p prefix, the prefix cut, as bytes: for each kind
    // (reals, integers, texts) a count, then per entry its name and its values.
    std::vector<char> pack(const StateArchive &a, const std::string &prefix)
    {
      std::vector<char> out;
      auto              each = [&](const auto &arrays, auto &&put_values) {
        std::uint64_t n = 0;
        for (const auto &[name, v] : arrays)
          n += name.rfind(prefix, 0) == 0;
        put_size(out, n);
        for (const auto &[name, v] : arrays)
          if (name.rfind(prefix, 0) == 0)
            {
              const std::string cut = name.substr(prefix.size());
              put_size(out, cut.size());
              put_bytes(out, cut.data(), cut.size());
              put_values(v);
            }
      };
      each(a.real_arrays(), [&](const std::vector<double> &v) {
        put_size(out, v.size());
        put_bytes(out, v.data(), v.size() * sizeof(double));
      });
      each(a.integer_arrays(), [&](const std::vector<std::int64_t> &v) {
        put_size(out, v.size());
        put_bytes(out, v.data(), v.size() * sizeof(std::int64_t));
      });
      each(a.text_arrays(), [&](const std::string &t) {
        put_size(out, t.size());
        put_bytes(out, t.data(), t.size());
      });
      return out;
    }

    // pack()'s bytes into @p a, each name after @p prefix.
    void unpack(const char *at, const char *end, StateArchive &a, const std::string &prefix)
    {
      auto get_size = [&]() {
        std::uint64_t n = 0;
        if (end - at < std::ptrdiff_t(sizeof n))
          throw std::runtime_error("a rank's checkpoint part is cut short");
        std::memcpy(&n, at, sizeof n);
        at += sizeof n;
        return n;
      };
      auto get_string = [&](const std::uint64_t n) {
        if (std::uint64_t(end - at) < n)
          throw std::runtime_error("a rank's checkpoint part is cut short");
        std::string s(at, n);
        at += n;
        return s;
      };
      for (int kind = 0; kind < 3; ++kind)
        for (std::uint64_t n = get_size(), k = 0; k < n; ++k)
          {
            const std::string name  = prefix + get_string(get_size());
            const std::uint64_t len = get_size();
            if (kind == 2)
              {
                a.put_text(name, get_string(len));
                continue;
              }
            const std::string bytes = get_string(len * 8);
            if (kind == 0)
              {
                std::vector<double> v(len);
                std::memcpy(v.data(), bytes.data(), bytes.size());
                a.put(name, v);
              }
            else
              {
                std::vector<std::int64_t> v(len);
                std::memcpy(v.data(), bytes.data(), bytes.size());
                a.put_integers(name, v);
              }
          }
    }

    // @p a without the entries whose names start with @p prefix (and, with @p keep, the entries
    // under @p keep renamed to @p as).
    StateArchive without(const StateArchive &a, const std::string &prefix, const std::string &keep = "",
                         const std::string &as = "")
    {
      StateArchive out(a.origin());
      auto         name_of = [&](const std::string &name) -> std::string {
        if (!keep.empty() && name.rfind(keep, 0) == 0)
          return as + name.substr(keep.size());
        return name.rfind(prefix, 0) == 0 ? std::string() : name;
      };
      for (const auto &[name, v] : a.real_arrays())
        if (const auto n = name_of(name); !n.empty())
          out.put(n, v);
      for (const auto &[name, v] : a.integer_arrays())
        if (const auto n = name_of(name); !n.empty())
          out.put_integers(n, v);
      for (const auto &[name, t] : a.text_arrays())
        if (const auto n = name_of(name); !n.empty())
          out.put_text(n, t);
      return out;
    }
  } // namespace

  void gather_rank_archives(StateArchive &archive)
  {
    const std::vector<char> mine = pack(archive, rank_archive_local);
    archive                      = without(archive, rank_archive_local);
    const unsigned int n_ranks = mpi::n_ranks(), rank = mpi::rank();
    archive.put_integer("mpi/n_ranks", n_ranks);
    if (n_ranks == 1) // without MPI (mpi::n_ranks() is 1 then) or on one rank: no message
      {
        unpack(mine.data(), mine.data() + mine.size(), archive, "mpi/rank0/");
        return;
      }
    long long              n = mine.size();
    std::vector<long long> sizes(rank == 0 ? n_ranks : 0);
    MPI_Gather(&n, 1, MPI_LONG_LONG, sizes.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    std::vector<int>  counts(sizes.size()), offsets(sizes.size(), 0);
    std::vector<char> all;
    if (rank == 0)
      {
        for (unsigned int r = 0; r < n_ranks; ++r)
          {
            counts[r] = int(sizes[r]);
            if (r > 0)
              offsets[r] = offsets[r - 1] + counts[r - 1];
          }
        all.resize(std::size_t(offsets.back()) + counts.back());
      }
    MPI_Gatherv(mine.data(), int(n), MPI_CHAR, all.data(), counts.data(), offsets.data(), MPI_CHAR, 0,
                MPI_COMM_WORLD);
    if (rank == 0)
      for (unsigned int r = 0; r < n_ranks; ++r)
        unpack(all.data() + offsets[r], all.data() + offsets[r] + counts[r], archive,
               "mpi/rank" + std::to_string(r) + "/");
  }

  unsigned int n_ranks_of(const StateArchive &archive)
  {
    return archive.has("mpi/n_ranks") ? unsigned(archive.get_integer("mpi/n_ranks")) : 1u;
  }

  std::string rank_count_mismatch(const StateArchive &archive)
  {
    const unsigned int written = n_ranks_of(archive), here = mpi::n_ranks();
    if (written == here)
      return "";
    return "the checkpoint was written by a run on " + std::to_string(written) + " MPI rank(s) and this run has " +
           std::to_string(here) + ": resume it on " + std::to_string(written) + " rank(s)" +
           (written == 1 ? " (without mpirun)" : " (mpirun -np " + std::to_string(written) + ")");
  }

  void take_rank_archive(StateArchive &archive)
  {
    if (const std::string why = rank_count_mismatch(archive); !why.empty())
      throw InputError(why);
    if (!archive.has("mpi/n_ranks")) // a run without MPI wrote it: nothing to pick
      return;
    archive = without(archive, "mpi/rank", "mpi/rank" + std::to_string(mpi::rank()) + "/", rank_archive_local);
  }
} // namespace softpack
