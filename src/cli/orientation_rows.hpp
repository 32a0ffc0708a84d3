#pragma once
/// What integrate and fuse share: the times of their samples (SampleClock), their loop over the
/// rows (SampleRun), and what they write (OrientationRows): one row per sample written, its time
/// and the orientation q_world_body in --to, after the input's header lines with the names line
/// rewritten; and with --plot the rows written as Euler angles over time.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cli/common.hpp"
#include "cli/options.hpp"
#include "cli/row_sink.hpp"
#include "cli/row_source.hpp"
#include "core/representation.hpp"
#include "core/timestamp.hpp"
#include "core/types.hpp"

namespace rotkit::cli {

class RowPrefetch;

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

/// The times of the samples: the time field, exact, in seconds since the first sample's (or
/// k/HZ with --rate, k counting every data row, a rejected one included), each after the
/// previous sample's.
class SampleClock {
 public:
  /// `max_gap_s` > 0: a longer step is a warning (with `strict` an error).
  SampleClock(const RowSource& source, Context& ctx, const SampleSettings& s,
              double max_gap_s = 0.0);

  /// The data row's time in seconds since the first sample, before its numbers are decoded.
  /// Throws io::ParseError for a missing time field or one too far from the first.
  double time(const Row& row);
  /// The row whose time() was read is a sample (its numbers decoded): throws io::ParseError
  /// unless its time is after the previous sample's (at the time field; with --rate at the first
  /// number's); the first sets the time origin (and notes a time that looks like ns read as s).
  /// Returns the step since the previous sample (0 for the first).
  double accept(const Row& row);

  std::size_t samples() const { return samples_; }
  /// The current row's time field as read (empty with --rate); valid until the next row.
  std::string_view time_text() const { return time_text_; }
  /// The first sample's time as read.
  const std::string& first_time_text() const { return first_time_text_; }

 private:
  const RowSource& source_;
  Context& ctx_;
  double rate_hz_;
  bool time_unit_given_;
  double max_gap_s_;
  bool strict_;
  TimeAxis axis_;
  std::size_t data_rows_ = 0;
  std::size_t samples_ = 0;
  Timestamp stamp_;
  double t_s_ = 0.0;
  std::string_view time_text_;
  std::string first_time_text_;
  double prev_t_s_ = 0.0;
  std::size_t prev_line_ = 0;
  std::string prev_time_text_;
};

/// integrate's and fuse's run over their input: reads the rows, hands comments and data rows to
/// the subcommand, which writes through rows_. A bad row (io::ParseError) ends the run, after
/// before_error() (the rows before it get their orientations), unless --skip-invalid, which
/// reports it and goes on; the rows being written (writing_) always end it. After the first
/// data row, the rows are read ahead on a second thread when prefetch_ok (cli/row_prefetch).
class SampleRun {
 public:
  virtual ~SampleRun();

 protected:
  SampleRun(const SampleOptions& o, const SampleSettings& s, RowSpec spec, Context& ctx,
            double max_gap_s = 0.0);

  /// Every row of the input; returns the exit status (1 after a skipped bad row), or throws the
  /// error that ended the run. Without any data row, the held lines are written as read.
  int read_rows();
  bool has_time() const { return rate_hz_ <= 0.0; }

  virtual void comment(std::string_view text) = 0;
  virtual void data_row(Row& row) = 0;
  /// A bad row ends the stream: write what waits for the rows before it (the sink is open).
  virtual void before_error() {}
  /// The header's names of the gyroscope's fields (the first three numbers) give the other
  /// unit than --gyro-unit ("Gyroscope X (deg/s)" read as rad/s: every angle 57 times too
  /// large): a warning naming them and the fix (RowSource::header_warning).
  void check_gyro_unit(const Row& row) const;

  Context& ctx_;
  RowSource source_;
  RowSink sink_;
  OrientationRows rows_;
  SampleClock clock_;
  bool writing_ = false;  ///< rows are being written: an error now ends the run

 private:
  bool skip_invalid_;
  bool gyro_degrees_;  ///< --gyro-unit deg/s
  double rate_hz_;
  std::unique_ptr<RowPrefetch> prefetch_;  ///< declared last: stopped first
};

/// integrate's and fuse's rows, decided on the first data row: the time (unless --rate: `timed`
/// false), then the sensors' numbers, by --columns (`columns`: indices, ranges or header names;
/// `counts` the numbers of fields it may name, the time's included) or else the first counts[0]
/// fields. Messages: a row with too few fields says "expected N fields (`default_fields`), got
/// M"; a bad --columns is a UsageError ending in `columns_hint`.
RowSpec sample_row_spec(const std::string& columns, bool timed, const std::vector<int>& counts,
                        const std::string& default_fields, const std::string& columns_hint);

}  // namespace rotkit::cli
