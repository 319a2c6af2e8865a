#pragma once

#include <string>
#include <utility>

namespace softpack
{
  struct ContactNetwork;
  class LoadingRun;

  /**
   * The mean cell order n̄ and the co-axiality S of the cell analysis (SPEC §3–§5) of @p network,
   * force-bearing contacts above @p relative_force_threshold × the mean force; NaN where the
   * analysis cannot be made (too few contacts). For the rows of a protocol's time series.
   */
  std::pair<double, double> cell_order_and_coaxiality(const ContactNetwork &network, double relative_force_threshold);

  /**
   * The state of @p run now as OUTPUT/@p name.h5 (the layout of final.h5) and, with
   * Analysis/Cell analysis = true, its cell analysis in OUTPUT/@p name/ (no figures): a
   * protocol's snapshot at one of its Snapshot strains.
   */
  void write_analysed_snapshot(const LoadingRun &run, const std::string &name);
} // namespace softpack
