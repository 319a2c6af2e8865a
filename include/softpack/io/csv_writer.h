#pragma once

#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

namespace softpack
{
  /** @brief A CSV file with one header line; numbers at 10 significant digits. */
  class CsvWriter
  {
  public:
    CsvWriter(const std::string &path, const std::vector<std::string> &columns);

    void row(std::initializer_list<double> values);

  private:
    std::ofstream out;
    std::size_t   n_columns;
  };
} // namespace softpack
