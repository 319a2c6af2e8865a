#include <softpack/io/json_writer.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace softpack
{
  namespace
  {
    std::string quote(const std::string &s)
    {
      std::string q = "\"";
      for (const char c : s)
        {
          if (c == '"' || c == '\\')
            q += '\\';
          q += c;
        }
      return q + "\"";
    }
  } // namespace

  void JsonObject::add(const std::string &key, const double value)
  {
    if (!std::isfinite(value))
      {
        entries.emplace_back(key, "null");
        return;
      }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", value);
    entries.emplace_back(key, buffer);
  }

  void JsonObject::add(const std::string &key, const long value)
  {
    entries.emplace_back(key, std::to_string(value));
  }

  void JsonObject::add(const std::string &key, const bool value)
  {
    entries.emplace_back(key, value ? "true" : "false");
  }

  void JsonObject::add(const std::string &key, const std::string &value)
  {
    entries.emplace_back(key, quote(value));
  }

  void JsonObject::add(const std::string &key, const std::optional<double> value)
  {
    if (value)
      add(key, *value);
    else
      entries.emplace_back(key, "null");
  }

  void JsonObject::add_raw(const std::string &key, const std::string &json)
  {
    entries.emplace_back(key, json);
  }

  std::string JsonObject::str() const
  {
    std::ostringstream s;
    s << "{\n";
    for (std::size_t k = 0; k < entries.size(); ++k)
      s << "  " << quote(entries[k].first) << ": " << entries[k].second
        << (k + 1 < entries.size() ? ",\n" : "\n");
    s << "}\n";
    return s.str();
  }

  void JsonObject::write_atomically(const std::string &path) const
  {
    const std::string tmp = path + ".tmp";
    {
      std::ofstream out(tmp);
      out << str();
    }
    std::filesystem::rename(tmp, path);
  }
} // namespace softpack
