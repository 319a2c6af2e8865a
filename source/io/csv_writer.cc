#include <softpack/base/input_error.h>
#include <softpack/io/csv_writer.h>

#include <algorithm>
#include <cassert>
#include <iomanip>

namespace softpack
{
  CsvWriter::CsvWriter(const std::string &path, const std::vector<std::string> &columns)
    : out(path)
    , n_columns(columns.size())
  {
    if (!out)
      throw InputError("cannot write '" + path + "'");
    for (std::size_t k = 0; k < columns.size(); ++k)
      out << (k ? "," : "") << columns[k];
    out << '\n' << std::setprecision(10);
  }

  CsvWriter::CsvWriter(const std::string &path, const std::vector<std::string> &columns, const double last_kept)
    : n_columns(columns.size())
  {
    std::vector<std::string> kept;
    {
      std::ifstream in(path);
      std::string   line;
      if (std::getline(in, line))
        while (std::getline(in, line))
          {
            // A row cut short by a kill has fewer fields than the header: drop it too.
            const std::size_t n_fields = 1 + std::count(line.begin(), line.end(), ',');
            if (n_fields == n_columns && std::stod(line) <= last_kept)
              kept.push_back(line);
          }
    }
    out.open(path, std::ios::trunc);
    if (!out)
      throw InputError("cannot write '" + path + "'");
    for (std::size_t k = 0; k < columns.size(); ++k)
      out << (k ? "," : "") << columns[k];
    out << '\n';
    for (const auto &line : kept)
      out << line << '\n';
    out << std::setprecision(10);
    out.flush();
  }

  void CsvWriter::row(const std::vector<double> &values)
  {
    assert(values.size() == n_columns);
    bool first = true;
    for (const double v : values)
      {
        out << (first ? "" : ",") << v;
        first = false;
      }
    out << '\n';
    out.flush();
  }
} // namespace softpack
