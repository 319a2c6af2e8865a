#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace softpack
{
  /**
   * @brief A flat JSON object written in insertion order.
   *
   * Written by hand because Debian bookworm's Boost (1.74) has no Boost.JSON and
   * property_tree writes every number as a string; the outputs need only flat objects of
   * numbers, booleans, strings and null.
   */
  class JsonObject
  {
  public:
    void add(const std::string &key, double value);
    void add(const std::string &key, long value);
    void add(const std::string &key, unsigned long value) { add(key, static_cast<long>(value)); }
    void add(const std::string &key, int value) { add(key, static_cast<long>(value)); }
    void add(const std::string &key, unsigned int value) { add(key, static_cast<long>(value)); }
    void add(const std::string &key, bool value);
    void add(const std::string &key, const std::string &value);
    void add(const std::string &key, const char *value) { add(key, std::string(value)); }
    void add(const std::string &key, std::optional<double> value);
    void add_raw(const std::string &key, const std::string &json);

    std::string str() const;

    /** Writes to a temporary file and renames it, so a reader never sees half a file. */
    void write_atomically(const std::string &path) const;

  private:
    std::vector<std::pair<std::string, std::string>> entries;
  };
} // namespace softpack
