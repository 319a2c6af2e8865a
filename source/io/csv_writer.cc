#include <softpack/base/input_error.h>
#include <softpack/io/csv_writer.h>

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

  void CsvWriter::row(const std::initializer_list<double> values)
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
