#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace softpack
{
  /** @brief Prints a progress line at most every few seconds of wall time; silent when testing. */
  class Progress
  {
  public:
    Progress(std::ostream &out, double interval_seconds, bool enabled);

    /** Whether a line is due now. */
    bool due() const;

    /** Prints @p line with the elapsed time and the ETA (negative eta: unknown). */
    void print(const std::string &line, double eta_seconds);

    double elapsed() const;

  private:
    std::ostream &out;
    double        interval;
    bool          enabled;
    std::chrono::steady_clock::time_point start, last;
  };
} // namespace softpack
