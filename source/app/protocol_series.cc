// A loading protocol's own time series, written and kept (app/protocol_series.h).
#include <softpack/app/protocol_series.h>
#include <softpack/base/state_archive.h>
#include <softpack/io/csv_writer.h>

#include <algorithm>
#include <stdexcept>

namespace softpack
{
  ProtocolSeries::ProtocolSeries(std::vector<std::string> columns, std::string checkpoint_prefix)
    : names(std::move(columns))
    , prefix(std::move(checkpoint_prefix))
    , rows(names.size())
  {}

  ProtocolSeries::~ProtocolSeries() = default;

  void ProtocolSeries::open(const std::string &path, const bool continued, const double last_kept)
  {
    file = continued ? std::make_unique<CsvWriter>(path, names, last_kept) : std::make_unique<CsvWriter>(path, names);
  }

  void ProtocolSeries::row(const std::vector<double> &values)
  {
    if (values.size() != names.size())
      throw std::logic_error("ProtocolSeries::row: " + std::to_string(values.size()) + " values for " +
                             std::to_string(names.size()) + " columns");
    if (file)
      file->row(values);
    for (std::size_t k = 0; k < values.size(); ++k)
      rows[k].push_back(values[k]);
  }

  const std::vector<double> &ProtocolSeries::column(const std::string &name) const
  {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end())
      throw std::logic_error("ProtocolSeries: no column '" + name + "'");
    return rows[it - names.begin()];
  }

  void ProtocolSeries::save(StateArchive &archive) const
  {
    for (std::size_t k = 0; k < names.size(); ++k)
      archive.put(prefix + names[k], rows[k]);
  }

  void ProtocolSeries::load(const StateArchive &archive)
  {
    for (std::size_t k = 0; k < names.size(); ++k)
      {
        const std::string key = prefix + names[k];
        rows[k]               = archive.has(key) ? archive.get_reals(key) : std::vector<double>();
      }
  }
} // namespace softpack
