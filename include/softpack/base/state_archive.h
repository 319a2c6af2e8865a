#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace softpack
{
  /**
   * @brief The complete state of a run at one step, as named arrays (reals, integers, texts).
   *
   * Each part of a run (bodies, solver, neighbour lists, run loop) puts its own arrays under a
   * prefix ("discs/x", "mixture/nfx", ...) and takes them back on resume. The archive knows no
   * file format: io/checkpoint.h writes it to HDF5 and reads it back, so the solvers that fill it
   * never touch a file.
   */
  class StateArchive
  {
  public:
    /** @p origin names where the archive came from (a file), for error messages. */
    explicit StateArchive(std::string origin = "(in memory)")
      : source(std::move(origin))
    {}

    void put(const std::string &name, const std::vector<double> &values) { reals[name] = values; }
    void put(const std::string &name, double value) { reals[name] = {value}; }
    void put_text(const std::string &name, const std::string &text) { texts[name] = text; }

    /** Any integer vector (stored as int64). */
    template <typename Int>
    void put_integers(const std::string &name, const std::vector<Int> &values)
    {
      integers[name].assign(values.begin(), values.end());
    }
    void put_integer(const std::string &name, std::int64_t value) { integers[name] = {value}; }

    /** The array @p name; throws InputError naming the origin if it is missing. */
    const std::vector<double> &get_reals(const std::string &name) const;
    double                     get_real(const std::string &name) const;
    const std::string &        get_text(const std::string &name) const;
    template <typename Int>
    std::vector<Int> get_integers(const std::string &name) const
    {
      const auto &v = integer_array(name);
      return std::vector<Int>(v.begin(), v.end());
    }
    std::int64_t get_integer(const std::string &name) const;

    bool has(const std::string &name) const;

    /** Total bytes of the arrays (what a file holds, metadata aside). */
    std::size_t n_bytes() const;

    const std::string &origin() const { return source; }

    /** Every array by kind, in name order (for a writer). */
    const std::map<std::string, std::vector<double>> &      real_arrays() const { return reals; }
    const std::map<std::string, std::vector<std::int64_t>> &integer_arrays() const { return integers; }
    const std::map<std::string, std::string> &              text_arrays() const { return texts; }

  private:
    const std::vector<std::int64_t> &integer_array(const std::string &name) const;

    std::string                                      source;
    std::map<std::string, std::vector<double>>       reals;
    std::map<std::string, std::vector<std::int64_t>> integers;
    std::map<std::string, std::string>               texts;
  };
} // namespace softpack
