#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace softpack
{
  /** @brief A CSV file with one header line; numbers at 10 significant digits. */
  class CsvWriter
  {
  public:
    CsvWriter(const std::string &path, const std::vector<std::string> &columns);

    /**
     * Continues an existing file (a resumed run): keeps its header and the rows whose first
     * value is at most @p last_kept (rows written after the checkpoint go), then appends.
     * A missing file is started anew.
     */
    CsvWriter(const std::string &path, const std::vector<std::string> &columns, double last_kept);

    void row(const std::vector<double> &values);

  private:
    std::ofstream out;
    std::size_t   n_columns;
  };
} // namespace softpack
