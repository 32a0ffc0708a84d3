#include "cli/orientation_rows.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/angle_unit.hpp"
#include "cli/columns.hpp"
#include "cli/parallel.hpp"
#include "cli/plot_output.hpp"
#include "cli/row_prefetch.hpp"
#include "cli/text.hpp"
#include "cli/timestamp.hpp"
#include "io/errors.hpp"

namespace rotkit::cli {

OrientationRows::OrientationRows(const RowSource& source, RowSink& sink, Context& ctx,
                                 Representation to, bool timed, bool time_out_active,
                                 std::string plot_path, std::string plot_euler)
    : source_(source),
      sink_(sink),
      ctx_(ctx),
      to_(std::move(to)),
      timed_(timed),
      time_out_active_(time_out_active),
      plot_path_(std::move(plot_path)),
      plot_euler_(std::move(plot_euler)) {}

void OrientationRows::write_headers() {
  std::vector<std::string> names;
  if (source_.layout().names_fit) {
    names.push_back(timed_ ? sink_.time_name(source_.field_title(source_.layout().time_col))
                           : std::string("t"));
    for (auto& n : field_names(to_))
      names.push_back(std::move(n));
  }
  sink_.write_headers(source_, names, HeaderLines::names_and_comments);
}

void OrientationRows::write(std::size_t line, std::string_view time_text, double t_s,
                            const Quat& q) {
  if (!q.coeffs().allFinite())  // rates times the step beyond the range of a double
    throw io::ParseError(source_.input_name(), line, "",
                         "the orientation is not finite: the rates or the time step are too "
                         "large (it overflows the range of a double)");
  Pose pose;
  pose.rotation = q;
  sink_.encode(pose, source_.input_name(), line);  // before the row: no half row on an error
  sink_.begin_row();
  if (timed_)
    sink_.time_field(time_text, source_.is_json());
  else if (time_out_active_)  // k / rate in seconds, its shortest digits converted exactly
    sink_.time_field(fmt::format("{}", t_s), false);
  else
    sink_.number_field(t_s);
  sink_.rotation_fields();
  sink_.end_row();
  if (!plot_path_.empty()) {
    plot_t_.push_back(t_s);
    plot_q_.push_back(q.normalized());
  }
}

void OrientationRows::write_orientation_plot(const std::string& first_time_text) {
  if (plot_path_.empty()) return;
  if (plot_q_.size() < 2)
    throw io::ParseError(source_.input_name(), 0, "",
                         fmt::format("--plot: {} row{} written: a plot needs at least two",
                                     plot_q_.size(), plot_q_.size() == 1 ? "" : "s"));
  io::PlotSpec spec = euler_plot(std::move(plot_t_), plot_q_, parse_plot_euler(plot_euler_),
                                 "orientation of " + short_name(source_.input_name()));
  if (timed_) spec.xlabel = fmt::format("t [s] since {}", first_time_text);
  write_plot(plot_path_, spec, ctx_);
}

SampleClock::SampleClock(const RowSource& source, Context& ctx, const SampleSettings& s,
                         double max_gap_s)
    : source_(source),
      ctx_(ctx),
      rate_hz_(s.rate_hz),
      time_unit_given_(s.time_unit_given),
      max_gap_s_(max_gap_s),
      strict_(source.options().strict),
      axis_(s.units_per_second) {}

double SampleClock::time(const Row& row) {
  const std::size_t index_of_row = data_rows_++;  // with --rate, a rejected row keeps its slot
  if (rate_hz_ > 0.0) {
    time_text_ = {};
    return t_s_ = static_cast<double>(index_of_row) / rate_hz_;
  }
  const std::size_t col = source_.layout().time_col;
  if (col >= row.fields.size())
    source_.fail(row, col,
                 fmt::format("missing time field: the row has {} field{}", row.fields.size(),
                             row.fields.size() == 1 ? "" : "s"));
  time_text_ = source_.field_text(row, col);
  stamp_ = source_.time(row);
  if (samples_ == 0) return t_s_ = 0.0;
  const std::optional<double> relative = axis_.relative(stamp_);
  if (!relative)
    source_.fail(
        row, col,
        fmt::format("time {} is too far from the first sample's {}", time_text_, first_time_text_));
  return t_s_ = *relative;
}

double SampleClock::accept(const Row& row) {
  double dt_s = 0.0;
  if (samples_ > 0) {
    // Errors about the step name the time field (with --rate: the first number's).
    const std::size_t col =
        rate_hz_ > 0.0 ? source_.layout().number_cols[0] : source_.layout().time_col;
    if (!(t_s_ > prev_t_s_))
      source_.fail(row, col,
                   fmt::format("time {} is not after the previous sample's time {} (line {})",
                               time_text_, prev_time_text_, prev_line_));
    dt_s = t_s_ - prev_t_s_;
    if (max_gap_s_ > 0.0 && dt_s > max_gap_s_) {
      const std::string what =
          fmt::format("step of {:.7g} s since line {} exceeds --max-gap {:.7g} s", dt_s, prev_line_,
                      max_gap_s_);
      if (strict_) source_.fail(row, col, what);
      ctx_.diag.warn(fmt::format("{}:{}: {}", source_.input_name(), row.line, what),
                     fmt::format("{}: step exceeds --max-gap", source_.input_name()));
    }
  } else if (rate_hz_ <= 0.0) {
    axis_.set_origin(stamp_);
    first_time_text_.assign(time_text_);
    if (!time_unit_given_ && !source_.time_unit_warned() && looks_like_finer_unit(stamp_))
      ctx_.diag.note(finer_unit_note(source_.input_name(), row.line, time_text_));
  }
  prev_t_s_ = t_s_;
  prev_line_ = row.line;
  prev_time_text_.assign(time_text_);
  ++samples_;
  return dt_s;
}

namespace {

// `spec` with the unit its time field (if any) is read in, for the header's check.
RowSpec timed_in(RowSpec spec, double units_per_second) {
  if (spec.time) spec.time_units_per_second = units_per_second;
  return spec;
}

}  // namespace

SampleRun::SampleRun(const SampleOptions& o, const SampleSettings& s, RowSpec spec, Context& ctx,
                     double max_gap_s)
    : ctx_(ctx),
      source_(open_row_input(o.common.input, ctx), o.common, Representation{},
              timed_in(std::move(spec), s.units_per_second), ctx),
      sink_(o.common, s.to, ctx),
      rows_(source_, sink_, ctx, s.to, s.rate_hz <= 0.0, s.time_out.active, o.plot_path,
            o.plot_euler),
      clock_(source_, ctx, s, max_gap_s),
      skip_invalid_(o.common.skip_invalid),
      gyro_degrees_(s.correction.rad_s_per_unit != 1.0),
      rate_hz_(s.rate_hz) {
  sink_.set_time_output(s.time_out);
}

void SampleRun::check_gyro_unit(const Row& row) const {
  const std::vector<std::size_t>& cols = source_.layout().number_cols;  // GX GY GZ first
  const auto& names = source_.field_names();
  const NamedUnit read = gyro_degrees_ ? NamedUnit::degrees : NamedUnit::radians;
  std::vector<std::string> other;
  for (std::size_t k = 0; k < 3 && k < cols.size(); ++k) {
    const NamedUnit named =
        cols[k] < names.size() ? rate_unit_of_name(names[cols[k]]) : NamedUnit::none;
    if (named != NamedUnit::none && named != read)
      other.push_back(std::string(trim_blanks(names[cols[k]])));
  }
  if (other.empty()) return;
  const char* const unit = read == NamedUnit::degrees ? "rad/s" : "deg/s";
  const std::string what = fmt::format(
      "the {} the gyroscope's fields {} in {} but --gyro-unit is {}: use --gyro-unit {}",
      source_.is_json() ? "JSON keys give" : "header gives", fmt::join(other, ","), unit,
      read == NamedUnit::degrees ? "deg/s" : "rad/s", unit);
  source_.header_warning(row, what);
}

SampleRun::~SampleRun() = default;

int SampleRun::read_rows() {
  int status = 0;
  Row row;
  bool prefetch_decided = false;
  while (true) {
    try {
      // After the first data row (the layout known), a worker may read ahead.
      if (!prefetch_decided && source_.has_layout()) {
        prefetch_decided = true;
        if (prefetch_ok(source_)) {
          // Two busy threads on two cores: the worker reads, this one steps, formats and
          // writes (a third, formatting thread would only take turns with them).
          if (resolve_threads(source_.options().threads) <= 2) ctx_.out.set_async(false);
          prefetch_ = std::make_unique<RowPrefetch>(source_);
        }
      }
      if (!(prefetch_ ? prefetch_->next(row) : source_.next(row))) break;
      if (row.kind != Row::Kind::data) {
        comment(row.text);
        continue;
      }
      if (!source_.has_layout()) {
        // The first data row decides the fields; the held headers are written (names rewritten).
        source_.resolve_layout(row);
        check_gyro_unit(row);
        rows_.write_headers();
      }
      data_row(row);
    } catch (const io::ParseError& e) {
      if (!skip_invalid_ || writing_) {
        // The rows before the bad one are written (the stream ends there), and the output ends
        // without the closing note.
        if (sink_.is_open() && !writing_) before_error();
        if (sink_.is_open()) sink_.writer().finish();
        throw;
      }
      ctx_.diag.error(e.located());
      status = 1;
    }
  }
  if (!sink_.is_open()) sink_.write_headers(source_, {}, HeaderLines::all);  // no data row
  return status;
}

namespace {

/// A header name of a pose's field: a quaternion component with its prefix (qx, q_RS_w, not a
/// bare x), or a position (tx, px, EuRoC's p_RS_R_x).
bool names_pose_field(std::string_view name) {
  const std::string hashless = without_hash(std::string(name));
  std::string lower(trim_chars(hashless, " ", " "));
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower.size() > 1 && quaternion_component(lower) != 0) return true;
  for (const char* p : {"tx", "ty", "tz", "px", "py", "pz"})
    if (lower == p) return true;
  return lower.rfind("p_rs_r_", 0) == 0;
}

}  // namespace

RowSpec sample_row_spec(const std::string& columns, bool timed, const std::vector<int>& counts,
                        const std::string& default_fields, const std::string& columns_hint) {
  RowSpec spec;
  spec.rotation = false;
  spec.time = timed;
  const std::size_t t = timed ? 1 : 0;
  spec.number_count = counts[0] - static_cast<int>(t);
  spec.same_field_count = false;
  spec.json_strings_are_numbers = true;
  spec.layout_rule = [=](const LayoutInput& in, RowLayout& layout) {
    std::vector<std::size_t> cols;
    if (columns.empty()) {
      const std::size_t wanted = static_cast<std::size_t>(counts[0]);
      if (in.effective_count < wanted)
        throw io::ParseError(in.input, in.line, "",
                             fmt::format("expected {} fields ({}), got {}", wanted, default_fields,
                                         in.effective_count));
      for (std::size_t i = 0; i < wanted; ++i)
        cols.push_back(i);
      // A trajectory (TUM's timestamp tx ty tz qx qy qz qw) read as sensor readings would give
      // orientations that look like any others: its header says what its fields are.
      std::vector<std::string> pose_names;
      if (in.names.size() == in.field_count)
        for (std::size_t i = t; i < wanted; ++i)
          if (names_pose_field(in.names[i])) pose_names.push_back(in.names[i]);
      if (!pose_names.empty())
        throw UsageError(fmt::format(
            "{}: the first {} fields ({}) are named {}: {} name{} a pose's fields (a trajectory, "
            "not sensor readings); give --columns{}",
            in.input, wanted, default_fields,
            fmt::join(in.names.begin(), in.names.begin() + static_cast<std::ptrdiff_t>(wanted),
                      ", "),
            fmt::join(pose_names, ", "), pose_names.size() == 1 ? "s" : "", columns_hint));
    } else {
      try {
        cols =
            resolve_columns(without_hash(columns), in.names, in.field_count, counts, "--columns");
      } catch (const ColumnError& e) {
        throw UsageError(fmt::format("{}{}", e.what(), columns_hint));
      }
    }
    if (timed) layout.time_col = cols[0];
    layout.number_cols.assign(cols.begin() + static_cast<std::ptrdiff_t>(t), cols.end());
  };
  return spec;
}

}  // namespace rotkit::cli
