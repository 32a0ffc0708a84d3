#pragma once
/// What integrate and fuse write: one row per sample written, its time and the orientation
/// q_world_body in --to, after the input's header lines with the names line rewritten; and with
/// --plot the rows written as Euler angles over time.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "cli/common.hpp"
#include "cli/row_sink.hpp"
#include "cli/row_source.hpp"
#include "core/representation.hpp"
#include "core/types.hpp"

namespace rotkit::cli {

class OrientationRows {
 public:
  /// `timed`: the rows have a time field (else --rate: times k/HZ); `time_out_active`:
  /// --time-unit-out converts the times; `plot_path`, `plot_euler`: --plot and --plot-euler
  /// (empty path: no plot).
  OrientationRows(const RowSource& source, RowSink& sink, Context& ctx, Representation to,
                  bool timed, bool time_out_active, std::string plot_path, std::string plot_euler);

  /// The first data row's layout is known: the held header lines, the names line rewritten as
  /// the time's name and --to's fields, when the input's names fit its rows.
  void write_headers();
  /// One row: the time (the field as read, or t_s with --rate) and q. Throws io::ParseError at
  /// `line` when q is not finite (the rates or the step overflow), before writing anything.
  void write(std::size_t line, std::string_view time_text, double t_s, const Quat& q);
  /// --plot after the last row: the rows written, as Euler angles over time from
  /// `first_time_text` (the first sample's time as read). Throws io::ParseError for fewer than
  /// two rows. Does nothing without --plot.
  void write_orientation_plot(const std::string& first_time_text);

 private:
  const RowSource& source_;
  RowSink& sink_;
  Context& ctx_;
  Representation to_;
  bool timed_;
  bool time_out_active_;
  std::string plot_path_, plot_euler_;
  std::vector<double> plot_t_;  ///< --plot: the times (s) and orientations of the rows written
  std::vector<Quat> plot_q_;
};

}  // namespace rotkit::cli
