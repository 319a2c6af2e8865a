#pragma once

#include <memory>
#include <string>
#include <vector>

namespace softpack
{
  class CsvWriter;
  class StateArchive;

  /**
   * @brief A loading protocol's own time series (shear.csv, biaxial.csv): a CSV file whose rows
   * are also kept, for the means and extremes of summary.json, and checkpointed with the
   * protocol's state, so that a resumed run ends with the same file and the same summary.
   */
  class ProtocolSeries
  {
  public:
    /** The columns by name; the rows go into checkpoints under @p checkpoint_prefix + a column's name. */
    ProtocolSeries(std::vector<std::string> columns, std::string checkpoint_prefix);
    ~ProtocolSeries();

    /**
     * The file at @p path: started anew, or, if @p continued (a run resumed in the stage that
     * writes it), kept up to the rows whose first value (the step) is at most @p last_kept.
     */
    void open(const std::string &path, bool continued, double last_kept);

    /** A row, in the order of the columns: written to the file (once open) and kept. */
    void row(const std::vector<double> &values);

    const std::vector<std::string> &columns() const { return names; }
    /** The kept values of the column @p name (which must be one of columns()). */
    const std::vector<double> &column(const std::string &name) const;
    std::size_t                size() const { return rows.empty() ? 0 : rows.front().size(); }

    void save(StateArchive &archive) const;
    /** The rows a checkpoint holds; none where it has none (a checkpoint of an earlier stage). */
    void load(const StateArchive &archive);

  private:
    std::vector<std::string>         names;
    std::string                      prefix;
    std::vector<std::vector<double>> rows;
    std::unique_ptr<CsvWriter>       file;
  };
} // namespace softpack
