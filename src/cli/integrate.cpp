// rotkit integrate: gyroscope logs (a time and three angular rates per row) to orientations.
#include <charconv>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "cli/columns.hpp"
#include "cli/commands.hpp"
#include "cli/literal.hpp"
#include "cli/orientation_rows.hpp"
#include "cli/plot_output.hpp"
#include "cli/row_sink.hpp"
#include "cli/row_source.hpp"
#include "cli/timestamp.hpp"
#include "core/gyro_bias.hpp"
#include "core/kinematics.hpp"
#include "core/timestamp.hpp"
#include "io/errors.hpp"

namespace rotkit::cli {

namespace {

struct IntegrateOptions {
  CommonOptions common;  ///< input, --columns, --to, --degrees, output and check options
  double rate_hz = 0.0;  ///< > 0: no time field, sample k is at k / rate_hz
  std::string time_unit = "s";
  std::string gyro_unit = "rad/s";
  std::string bias;
  std::string frame = "body";
  std::string initial;
  int every = 1;
  std::string method = "rk4";
  std::string interp = "cubic";
  double max_gap_s = 0.0;  ///< 0: no check
  const CLI::Option* time_unit_option = nullptr;
  std::string time_unit_out;       ///< --time-unit-out; empty: times copied
  std::string plot_path;           ///< --plot: the orientation over time (empty: none)
  std::string plot_euler = "ZYX";  ///< --plot-euler: its Euler sequence (degrees unless :rad)
};

const char* const kIntegrateHelp = R"(
Input: rows with a time and three angular rates (x y z), by default the first four fields;
--columns T,X,Y,Z picks them by 1-based index or header name, e.g. for EuRoC's imu0/data.csv
--columns timestamp,w_RS_S_x,w_RS_S_y,w_RS_S_z (or #timestamp,...) or --columns 1-4. With
--rate HZ there is no time field (sample k is at k/HZ s, written as the output's time) and
--columns names the three rate fields. Integer timestamps are read exactly (nanoseconds need no
double): times are used relative to the first sample, subtracted in integer arithmetic before
conversion to seconds. Headers, delimiters and formats (CSV, ';', TSV, whitespace, JSON, JSON
Lines) as convert reads them.

Model: q maps body to world (q_world_body); the rates are body-frame (gyroscope) rates,
  dq/dt = 1/2 q (x) [0, w]          (--frame world: dq/dt = 1/2 [0, w] (x) q).
--initial is the orientation at the first sample's time. --bias is subtracted from the rates
before integration, in the --gyro-unit of the input; --bias mean:N subtracts the mean of the
first N samples (for logs that start at rest) from every sample, the first N included: the
output still starts at the first sample, but no row is written before N samples are read.

Output: one row per input sample (every N-th with --every N), the time field copied byte for
byte, then the orientation in --to (field names replace the header's); the first row is the
initial orientation.

Methods (--method); w_k is the sample at t_k, dt = t_k+1 - t_k, f(q, w) = 1/2 q (x) [0, w];
every step ends with a normalization:
  euler     q+ = q + dt f(q, w_k)                                          1st order
  midpoint  q' = q + dt/2 f(q, w_k), q+ = q + dt f(q', w_half)             2nd order
  rk4       classical Runge-Kutta, stage rates w_k, w_half, w_half, w_k+1 4th order with the
            cubic (the default); with --interp linear only 2nd order on sampled data, and
            less accurate than midpoint (larger error constant)
  exp       q+ = q (x) Exp(wbar dt), wbar = (w_k + w_k+1)/2: exact for a constant rate,
            2nd order otherwise
  exp2      exp plus the commutation (coning) term:
            q+ = q (x) (Exp(wbar dt) + dt^2/24 [0, w_k x w_k+1])         2nd order
            (Trawny & Roumeliotis 2005; Sola 2017, section 4.6); halves exp's coning drift
Half-step rate w_half for midpoint and rk4 (--interp): cubic (default) interpolates the four
neighbouring samples on their actual times (one-sided at the two ends), so a row is written
when the next sample arrives (one sample of latency; `tail -f imu.csv | rotkit integrate
--line-buffered` prints as samples arrive); linear is the textbook average (w_k + w_k+1)/2.

Errors name the line and field: a missing field, a rate that is not a number, a time that is
not after the previous one. A step longer than --max-gap S seconds is a warning.

--plot FILE also draws the rows written as an SVG picture (see rotkit plot): the orientation as
Euler angles of --plot-euler SEQ (default ZYX, in degrees; ZYX:rad for radians) over time.

Examples:
  rotkit integrate -i gyro.csv
  rotkit integrate --time-unit ns --columns 1,2,3,4 --to euler:ZYX:deg -i imu0/data.csv
  rotkit integrate --time-unit ns --bias mean:200 --every 10 -i samples/gyro_log.csv
  rotkit integrate --time-unit ns --plot orientation.svg -i samples/gyro_log.csv >orientation.csv
  rotkit integrate --rate 100 --columns 9-11 --gyro-unit deg/s -i log.csv
  rotkit integrate --initial euler:ZYX:deg=90,0,0 --method exp --interp linear -i gyro.tsv
  tail -f imu.csv | rotkit integrate --line-buffered)";

/// What the options mean, checked before any input is read.
struct Settings {
  Representation to;
  double units_per_second = 1.0;
  bool time_unit_given = false;
  GyroCorrection correction;   ///< --bias X,Y,Z (zero with mean:N) and --gyro-unit
  size_t bias_mean_count = 0;  ///< --bias mean:N: N
  IntegratorOptions integrator;
  size_t every = 1;
  double max_gap_s = 0.0;
  double rate_hz = 0.0;
  TimeOutput time_out;  ///< --time-unit-out (--rate: from the times in seconds)
};

IntegrationMethod parse_method(const std::string& name) {
  if (name == "euler") return IntegrationMethod::euler;
  if (name == "midpoint") return IntegrationMethod::midpoint;
  if (name == "rk4") return IntegrationMethod::rk4;
  if (name == "exp") return IntegrationMethod::exp;
  if (name == "exp2") return IntegrationMethod::exp2;
  throw UsageError(
      fmt::format("--method: unknown method '{}' (euler, midpoint, rk4, exp, exp2)", name));
}

Settings make_settings(const IntegrateOptions& o, Context& ctx) {
  Settings s;
  s.to = resolve_representation(o.common.to, o.common.degrees, "--to");
  if (!parse_time_unit(o.time_unit, s.units_per_second))
    throw UsageError(fmt::format("--time-unit: unknown unit '{}' (s, ms, us, ns)", o.time_unit));
  s.time_unit_given = o.time_unit_option && o.time_unit_option->count() > 0;
  if (o.gyro_unit == "deg/s")
    s.correction.rad_s_per_unit = kRadPerDegree;
  else if (o.gyro_unit != "rad/s")
    throw UsageError(fmt::format("--gyro-unit: unknown unit '{}' (rad/s, deg/s)", o.gyro_unit));
  if (o.bias.starts_with("mean:")) {
    const std::string n = o.bias.substr(5);
    size_t count = 0;
    const auto [p, ec] = std::from_chars(n.data(), n.data() + n.size(), count);
    if (ec != std::errc() || p != n.data() + n.size() || count == 0)
      throw UsageError(fmt::format("--bias: '{}' is not mean:N with a count N >= 1", o.bias));
    s.bias_mean_count = count;
  } else if (!o.bias.empty()) {
    std::vector<double> v;
    std::string bad;
    if (!parse_number_list(o.bias, v, bad))
      throw UsageError(fmt::format("--bias: '{}' is not a number", bad));
    if (v.size() != 3)
      throw UsageError(
          fmt::format("--bias: expected X,Y,Z (3 numbers) or mean:N, got {} numbers", v.size()));
    s.correction.bias = Vec3(v[0], v[1], v[2]);
  }
  s.integrator.method = parse_method(o.method);
  if (o.interp == "linear")
    s.integrator.interp = RateInterpolation::linear;
  else if (o.interp != "cubic")
    throw UsageError(fmt::format("--interp: unknown interpolation '{}' (cubic, linear)", o.interp));
  if (o.frame == "world")
    s.integrator.world_frame = true;
  else if (o.frame != "body")
    throw UsageError(fmt::format("--frame: unknown frame '{}' (body, world)", o.frame));
  if (!o.initial.empty()) {
    const Representation quat = resolve_representation("quat", o.common.degrees, "--initial");
    s.integrator.q_initial = parse_rotation_literal(o.initial, quat, o.common.degrees, "--initial",
                                                    ctx.diag, o.common.strict)
                                 .pose.rotation;
  }
  if (o.every < 1) throw UsageError("--every: N must be at least 1");
  s.every = static_cast<size_t>(o.every);
  s.max_gap_s = o.max_gap_s;
  s.rate_hz = o.rate_hz;
  s.time_out = resolve_time_output(o.time_unit_out, s.rate_hz > 0.0 ? 1.0 : s.units_per_second);
  return s;
}

/// An input line that waits for the orientation of a sample: a data row (its time field) or a
/// comment between data rows, kept so that the output keeps the input's order.
struct PendingLine {
  bool data = false;
  size_t line = 0;
  size_t index = 0;  ///< sample index (data)
  std::string text;  ///< data: the time field as read; comment: the whole line
  double t_s = 0.0;
  Vec3 rate = Vec3::Zero();  ///< data, while --bias mean:N waits: the rate in the gyro unit
};

/// FIFO of PendingLine whose slots are reused (their strings keep their capacity), so that a
/// long run allocates nothing per row.
class PendingQueue {
 public:
  bool empty() const { return size_ == 0; }
  size_t size() const { return size_; }
  PendingLine& at(size_t i) { return slots_[(head_ + i) % slots_.size()]; }
  PendingLine& front() { return at(0); }
  PendingLine& push() {
    if (size_ == slots_.size()) grow();
    ++size_;
    return at(size_ - 1);
  }
  void pop() {
    head_ = (head_ + 1) % slots_.size();
    --size_;
  }

 private:
  void grow() {
    std::vector<PendingLine> bigger(std::max<size_t>(4, 2 * slots_.size()));
    for (size_t i = 0; i < size_; ++i)
      bigger[i] = std::move(at(i));
    slots_ = std::move(bigger);
    head_ = 0;
  }

  std::vector<PendingLine> slots_;
  size_t head_ = 0;
  size_t size_ = 0;
};

/// The fields of integrate's rows, decided on the first data row: the time (unless --rate) and
/// the three rates, by --columns T,X,Y,Z (X,Y,Z with --rate) or the first four (three) fields.
RowSpec row_spec(const IntegrateOptions& o, const Settings& s) {
  RowSpec spec;
  spec.rotation = false;
  spec.time = s.rate_hz <= 0.0;
  spec.number_count = 3;
  spec.same_field_count = false;
  spec.json_strings_are_numbers = true;
  const bool has_time = spec.time;
  spec.layout_rule = [columns = o.common.columns, has_time](const LayoutInput& in,
                                                            RowLayout& layout) {
    const size_t wanted = has_time ? 4 : 3;
    std::vector<size_t> cols;
    if (columns.empty()) {
      if (in.effective_count < wanted)
        throw io::ParseError(in.input, in.line, "",
                             fmt::format("expected {} fields ({}three rates), got {}", wanted,
                                         has_time ? "a time and " : "", in.effective_count));
      for (size_t i = 0; i < wanted; ++i)
        cols.push_back(i);
    } else {
      try {
        cols = resolve_columns(without_hash(columns), in.names, in.field_count,
                               {static_cast<int>(wanted)}, "--columns");
      } catch (const ColumnError& e) {
        throw UsageError(fmt::format(
            "{}{}", e.what(),
            has_time ? " (a time and three rates: T,X,Y,Z)" : " (three rates with --rate: X,Y,Z)"));
      }
    }
    if (has_time) layout.time_col = cols[0];
    layout.number_cols.assign(cols.end() - 3, cols.end());
  };
  return spec;
}

/// One run over one input: reads rows, feeds the integrator, writes each row when its
/// orientation is final.
class Integration {
 public:
  Integration(const IntegrateOptions& o, const Settings& s, Context& ctx)
      : o_(o),
        s_(s),
        ctx_(ctx),
        source_(open_row_input(o.common.input, ctx), o.common, Representation{}, row_spec(o, s),
                ctx),
        sink_(o.common, s.to, ctx),
        rows_(source_, sink_, ctx, s.to, s.rate_hz <= 0.0, s.time_out.active, o.plot_path,
              o.plot_euler),
        integrator_(s.integrator),
        axis_(s.units_per_second),
        bias_estimator_(s.bias_mean_count),
        correction_(s.correction) {
    sink_.set_time_output(s.time_out);
  }

  int run() {
    int status = 0;
    Row row;
    while (true) {
      try {
        if (!source_.next(row)) break;
        if (row.kind != Row::Kind::data) {
          comment(row.text);
          continue;
        }
        if (!source_.has_layout()) start(row);
        data_row(row);
      } catch (const io::ParseError& e) {
        if (!o_.common.skip_invalid || writing_) {
          // Every row before the bad one gets its orientation (the stream ends there), and the
          // output ends without the closing note.
          if (sink_.is_open() && !writing_) end_of_input(false);
          if (sink_.is_open()) sink_.writer().finish();
          throw;
        }
        ctx_.diag.error(e.located());
        status = 1;
      }
    }
    // No data row: the held lines as read.
    if (!sink_.is_open()) sink_.write_headers(source_, {}, HeaderLines::all);
    end_of_input(true);
    sink_.finish();
    rows_.write_orientation_plot(first_time_text_);
    return status;
  }

 private:
  bool has_time() const { return s_.rate_hz <= 0.0; }

  /// The first data row: decides the fields, writes the held headers (the names line rewritten).
  void start(const Row& row) {
    source_.resolve_layout(row);
    rows_.write_headers();
  }

  void comment(std::string_view text) {
    if (pending_.empty()) {
      sink_.write_comment(text);
      return;
    }
    PendingLine& p = pending_.push();
    p.data = false;
    p.line = 0;
    p.text.assign(text);
  }

  void data_row(Row& row) {
    const size_t index_of_row = data_rows_++;
    const size_t index = samples_;
    double t_s = 0.0;
    Timestamp stamp;
    std::string_view time_text;
    const size_t time_col = source_.layout().time_col;
    if (has_time()) {
      if (time_col >= row.fields.size())
        source_.fail(row, time_col,
                     fmt::format("missing time field: the row has {} field{}", row.fields.size(),
                                 row.fields.size() == 1 ? "" : "s"));
      time_text = source_.field_text(row, time_col);
      stamp = source_.time(row);
      const std::optional<double> relative = index == 0 ? 0.0 : axis_.relative(stamp);
      if (!relative)
        source_.fail(row, time_col,
                     fmt::format("time {} is too far from the first sample's {}", time_text,
                                 first_time_text_));
      t_s = *relative;
    } else {
      t_s = static_cast<double>(index_of_row) / s_.rate_hz;
    }
    source_.decode(row);  // the three rates
    const Vec3 rate(row.number(0), row.number(1), row.number(2));
    if (index > 0) {
      // Errors about the step name the time field (with --rate: the first rate's).
      const size_t step_col = has_time() ? time_col : source_.layout().number_cols[0];
      if (!(t_s > prev_t_s_))
        source_.fail(row, step_col,
                     fmt::format("time {} is not after the previous sample's time {} (line {})",
                                 time_text, prev_time_text_, prev_line_));
      const double dt_s = t_s - prev_t_s_;
      if (s_.max_gap_s > 0.0 && dt_s > s_.max_gap_s) {
        const std::string what =
            fmt::format("step of {:.7g} s since line {} exceeds --max-gap {:.7g} s", dt_s,
                        prev_line_, s_.max_gap_s);
        if (o_.common.strict) source_.fail(row, step_col, what);
        ctx_.diag.warn(fmt::format("{}:{}: {}", source_.input_name(), row.line, what),
                       fmt::format("{}: step exceeds --max-gap", source_.input_name()));
      }
    } else if (has_time()) {
      axis_.set_origin(stamp);
      first_time_text_.assign(time_text);
      if (!s_.time_unit_given && looks_like_finer_unit(stamp))
        ctx_.diag.note(finer_unit_note(source_.input_name(), row.line, time_text));
    }
    prev_t_s_ = t_s;
    prev_line_ = row.line;
    prev_time_text_.assign(time_text);
    PendingLine& p = pending_.push();
    p.data = true;
    p.line = row.line;
    p.index = index;
    if (has_time())
      p.text.assign(row.fields[time_col]);
    else
      p.text.clear();
    p.t_s = t_s;
    p.rate = rate;
    ++samples_;
    if (s_.bias_mean_count > 0 && !bias_estimator_.done()) {
      if (!bias_estimator_.add(rate)) return;
      correction_.bias = bias_estimator_.bias();
      for (size_t i = 0; i < pending_.size(); ++i) {
        const PendingLine& q = pending_.at(i);
        if (q.data) push_sample(q.t_s, q.rate);
      }
    } else {
      push_sample(t_s, rate);
    }
    drain();
  }

  void push_sample(double t_s, const Vec3& rate) {
    integrator_.push(t_s, correction_.rad_s(rate), ready_);
  }

  /// Writes the rows whose orientations are ready, with the comments before them.
  void drain() {
    writing_ = true;
    for (const auto& out : ready_) {
      while (!pending_.front().data) {
        sink_.write_comment(pending_.front().text);
        pending_.pop();
      }
      const PendingLine& p = pending_.front();
      if (p.index % s_.every == 0) rows_.write(p.line, p.text, p.t_s, out.q_world_body);
      pending_.pop();
    }
    ready_.clear();
    while (!pending_.empty() && !pending_.front().data) {
      sink_.write_comment(pending_.front().text);
      pending_.pop();
    }
    writing_ = false;
  }

  /// The end of the stream (or of its valid part, before an error): the rows still waiting.
  void end_of_input(bool at_end) {
    if (s_.bias_mean_count > 0 && !bias_estimator_.done()) {
      if (at_end && samples_ > 0)
        throw io::ParseError(source_.input_name(), 0, "",
                             fmt::format("--bias mean:{} needs {} samples, the input has {}",
                                         s_.bias_mean_count, s_.bias_mean_count, samples_));
      return;
    }
    integrator_.finish(ready_);
    drain();
  }

  const IntegrateOptions& o_;
  const Settings& s_;
  Context& ctx_;
  RowSource source_;
  RowSink sink_;
  OrientationRows rows_;
  StreamingIntegrator integrator_;
  PendingQueue pending_;
  std::vector<StreamingIntegrator::Output> ready_;
  size_t data_rows_ = 0;
  size_t samples_ = 0;
  TimeAxis axis_;  ///< the first sample's time is the origin
  std::string first_time_text_;
  double prev_t_s_ = 0.0;
  size_t prev_line_ = 0;
  std::string prev_time_text_;
  StaticBiasEstimator bias_estimator_;  ///< --bias mean:N
  GyroCorrection correction_;           ///< the bias estimate replaces --bias once known
  bool writing_ = false;
};

int run(const IntegrateOptions& o, Context& ctx) {
  ctx.diag.set_quiet(o.common.quiet);
  const Settings s = make_settings(o, ctx);
  check_plot_path(o.plot_path, "--plot");
  parse_plot_euler(o.plot_euler);  // a bad sequence fails before the input is read
  configure_output(o.common, ctx);
  Integration integration(o, s, ctx);
  return integration.run();
}

}  // namespace

Runner setup_integrate(CLI::App& app) {
  auto o = std::make_shared<IntegrateOptions>();
  o->common.to = "quat";
  add_input_options(app, o->common);
  app.get_option("--columns")
      ->description(
          "Fields T,X,Y,Z (time and three rates; X,Y,Z with --rate): 1-based indices, a range "
          "or header names; default: the first four (three) fields");
  o->time_unit_option =
      add_sample_time_options(app, o->common, o->rate_hz, o->time_unit, o->time_unit_out);
  app.add_option("--gyro-unit", o->gyro_unit, "Unit of the rates: rad/s or deg/s")
      ->capture_default_str()
      ->type_name("UNIT")
      ->check(CLI::IsMember({"rad/s", "deg/s"}));
  app.add_option("--bias", o->bias,
                 "Gyro bias to subtract, X,Y,Z in --gyro-unit, or mean:N for the mean of the "
                 "first N samples (a log that starts at rest), subtracted from every sample")
      ->type_name("X,Y,Z|mean:N");
  app.add_option("--frame", o->frame,
                 "Frame of the rates: body (gyroscope, q' = q w/2) or world (q' = w q/2)")
      ->capture_default_str()
      ->type_name("FRAME")
      ->check(CLI::IsMember({"body", "world"}));
  app.add_option("--initial", o->initial,
                 "Orientation at the first sample, a rotation literal REP=NUMBERS (bare numbers: "
                 "a quaternion w x y z); default identity")
      ->type_name("ROT");
  app.add_option("--method", o->method, "Integration method: euler, midpoint, rk4, exp, exp2")
      ->capture_default_str()
      ->type_name("METHOD")
      ->check(CLI::IsMember({"euler", "midpoint", "rk4", "exp", "exp2"}));
  app.add_option("--interp", o->interp,
                 "Half-step rate for midpoint and rk4: cubic (4th-order rk4, one sample of "
                 "latency) or linear (the textbook average; rk4 drops to 2nd order)")
      ->capture_default_str()
      ->type_name("INTERP")
      ->check(CLI::IsMember({"cubic", "linear"}));
  app.add_option("--every", o->every, "Write every N-th row only (the first is always written)")
      ->type_name("N")
      ->check(positive_number());
  app.add_option("--max-gap", o->max_gap_s, "Warn about a step longer than S seconds")
      ->type_name("S")
      ->check(positive_number());
  add_plot_option(app, o->plot_path, "the orientation over time as Euler angles");
  app.add_option("--plot-euler", o->plot_euler,
                 "--plot: the Euler sequence drawn, in degrees (ZYX:rad: radians)")
      ->capture_default_str()
      ->type_name("SEQ");
  add_output_options(app, o->common);
  app.add_flag("-q,--quiet", o->common.quiet, "No warnings on stderr");
  app.add_flag("--strict", o->common.strict,
               "Warnings are errors (--max-gap, a normalized --initial, gimbal lock in --to)");
  app.add_flag("--skip-invalid", o->common.skip_invalid,
               "Report each bad row, leave it out and go on (the exit status is still 1)");
  app.footer(std::string(kIntegrateHelp) + "\n\n" + kRepresentationHelp);
  return [o](Context& ctx) { return run(*o, ctx); };
}

}  // namespace rotkit::cli
