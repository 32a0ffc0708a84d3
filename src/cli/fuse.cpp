// rotkit fuse: orientation from gyroscope + accelerometer (+ magnetometer) logs, by an attitude
// filter (VQF, the default; Madgwick's revised AHRS as in x-io Fusion; Mahony; Madgwick).
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <optional>
#include <utility>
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
#include "core/attitude_filter.hpp"
#include "core/gyro_bias.hpp"
#include "core/timestamp.hpp"
#include "io/errors.hpp"

namespace rotkit::cli {

namespace {

struct FuseOptions {
  CommonOptions common;  ///< input, --columns, --to, --degrees, output and check options
  double rate_hz = 0.0;  ///< > 0: no time field, sample k is at k / rate_hz
  std::string time_unit = "s";
  std::string gyro_unit = "rad/s";
  std::string accel_unit = "m/s2";
  std::string mag_unit;
  std::string bias;
  std::string frame = "nwu";
  std::string initial;
  std::string method = "vqf";
  std::optional<double> gain;
  std::optional<double> kp;
  std::optional<double> ki;
  int every = 1;
  const CLI::Option* time_unit_option = nullptr;
  std::string time_unit_out;       ///< --time-unit-out; empty: times copied
  std::string plot_path;           ///< --plot: the orientation over time (empty: none)
  std::string plot_euler = "ZYX";  ///< --plot-euler: its Euler sequence (degrees unless :rad)
};

/// Standard gravity (CGPM 1901), m/s^2 per g: vqf's accelerometer is in m/s^2.
constexpr double kStandardGravity = 9.80665;

/// |omega| above this (2000 deg/s, the usual gyroscope range) suggests deg/s read as rad/s.
constexpr double kAbsurdRateRadS = 35.0;

const char* const kFuseHelp = R"(
Input: rows with a time, three gyroscope rates and three accelerometer values (IMU), or also
three magnetometer values (MARG): --columns T,GX,GY,GZ,AX,AY,AZ[,MX,MY,MZ] by 1-based index,
range or header name (default: the first 7 fields; 10 fields select MARG), e.g. for the ahrs
package's repoIMU log (time; Vicon quaternion; accelerometer; gyroscope; magnetometer)
--columns 1,9-11,6-8 or, with the magnetometer, --columns 1,9-11,6-8,12-14. A header that
names several fields alike (X, Y, Z under each sensor) is an error: give indices. With --rate
HZ there is no time field (sample k is at k/HZ s) and --columns names 6 or 9 fields. Times as
integrate reads them (exact integers, --time-unit); they must increase.

Conventions: q maps body to world (q_world_body, as integrate). The accelerometer reads the
specific force, +g upward at rest (a sensor at rest, level, reads (0, 0, +9.81)); only the
directions of the accelerometer and the magnetometer are used, so --accel-unit and --mag-unit
only record the units (the results are the same in any unit), except for vqf, whose rest
detection reads the accelerometer in m/s2 (g is converted, 9.80665 m/s2; a first sample whose
norm looks like the other unit is a warning). --frame: the world frame, nwu (default: z up, x
toward magnetic north with MARG, Madgwick's and Fusion's frame), enu or ned; without a
magnetometer, "north" is the initial heading.

Steps: row 0's output is the initial orientation: --initial, else roll and pitch from row 0's
accelerometer (heading from its magnetometer with MARG, else 0). Row k's sample drives the step
from row k-1 to row k with dt = t_k - t_{k-1} (the ahrs package's batch loop; vqf: see below).
A sample with an all-zero accelerometer (free fall) or magnetometer uses the gyroscope alone
(with MARG, an all-zero magnetometer: gyroscope and accelerometer) for that step.

Methods (--method):
  vqf       the default: VQF (Laidig and Seel 2023, "VQF: Highly accurate IMU orientation
            estimation with bias estimation and magnetic disturbance rejection", Information
            Fusion 91, 187-204), step for step as its authors' pyvqf, with their parameters:
            the accelerometer low-passed in an almost-inertial frame (tau_acc 3 s) corrects
            the tilt, the magnetometer only the heading (tau_mag 9 s); gyroscope bias
            estimated at rest (rest: within 2 deg/s and 0.5 m/s2 of the low-passed values for
            1.5 s) and in motion; magnetic disturbances (norm 10% or dip 10 deg off the
            accepted field) rejected. Chosen for robustness: in its authors' evaluation on a
            large collection of public datasets (slow to fast motion, translations, magnetic
            disturbances), with one fixed parametrization, it outperformed all eight
            literature methods compared (2.9 deg average RMSE; theirs 5.3 to 16.7 deg, from
            the paper's abstract). Its coefficients
            and timers are for a fixed sample time: 1/--rate or the first time step t_1 - t_0
            (row 0 is written once row 1 is read); each row's own dt drives the gyroscope's
            integration. Row 0's output is its first update (tilt from row 0's
            accelerometer; MARG: heading from its magnetometer); the 6D world is z up with x
            the initial heading, the MARG world magnetic north. --initial rotates the world
            frame so that row 0 is the given orientation (the filter's state is VQF's own).
            No tuning options.
  fusion    Madgwick's revised AHRS (his 2014 thesis) as x-io Fusion implements
            it, with its authors' recommended settings: --gain 0.5, gyroscope range 2000 deg/s
            (beyond it a soft restart), acceleration and magnetic rejection 10 deg (a sensor
            further off the estimate is ignored, used again after a 5 s recovery timeout), the
            gyroscope offset tracked at rest (3 deg/s for 3 s, 0.02 Hz); a startup phase (gain
            10 down to 0.5 over 3 s) unless --initial. Chosen for robustness: no integral to
            wind up, rejection of linear accelerations and magnetic disturbances. Its counters
            are in seconds (Fusion counts samples at a nominal rate): the same on a uniform log.
  mahony    Mahony's explicit complementary filter with gyroscope bias estimation (Mahony,
            Hamel, Pflimlin 2008, IEEE TAC 53(5), eqs. 32, 48), as ahrs 0.4's Mahony: --kp 1,
            --ki 0.3 (the integral is the bias estimate; it can wind up in fast motion).
  madgwick  Madgwick's gradient-descent filter (Madgwick 2010 report, eqs. 12-13, 25-34,
            45-46), as ahrs 0.4's Madgwick: --gain beta, 0.033 (IMU) / 0.041 (MARG).
Differences from ahrs 0.4: an all-zero gyroscope is a rate like any other (ahrs returns the
previous orientation), and mahony subtracts its bias estimate also when the accelerometer is
zero; ahrs's Mahony MARG puts magnetic north on y (its world is --frame enu).

Output: one row per input row (every N-th with --every N), the time field copied byte for
byte, then the orientation in --to. A rate above 35 rad/s (2000 deg/s) is a warning (deg/s
read as rad/s? --gyro-unit deg/s).

Examples:
  rotkit fuse -i imu.csv
  rotkit fuse --columns 1-10 -i samples/imu_log.csv | rotkit diff --by-time --summary - samples/imu_truth.csv
  rotkit fuse --method fusion --columns 1-10 --frame enu --to euler:ZYX:deg -i marg.csv
  rotkit fuse --method vqf --gyro-unit deg/s --accel-unit g --columns 1-10 -i xio.csv
  rotkit fuse --method madgwick --gyro-unit deg/s --accel-unit g -i imu.csv
  rotkit fuse --columns 1,9-11,6-8 --initial 1,0,0,0 --bias mean:100 --every 10 -i repoIMU.csv)";

/// What the options mean, checked before any input is read.
struct Settings {
  Representation to;
  double units_per_second = 1.0;
  bool time_unit_given = false;
  GyroCorrection correction;   ///< --bias X,Y,Z (zero with mean:N) and --gyro-unit
  size_t bias_mean_count = 0;  ///< --bias mean:N: N
  AttitudeFilterOptions filter;
  std::optional<Quat> q_initial;  ///< --initial, in --frame
  size_t every = 1;
  double rate_hz = 0.0;
  bool accel_in_g = false;
  TimeOutput time_out;  ///< --time-unit-out (--rate: from the times in seconds)
};

AttitudeMethod parse_method(const std::string& name) {
  if (name == "mahony") return AttitudeMethod::mahony;
  if (name == "madgwick") return AttitudeMethod::madgwick;
  if (name == "fusion") return AttitudeMethod::fusion;
  if (name == "vqf") return AttitudeMethod::vqf;
  throw UsageError(
      fmt::format("--method: unknown method '{}' (vqf, fusion, mahony, madgwick)", name));
}

WorldFrame parse_frame(const std::string& name) {
  if (name == "nwu") return WorldFrame::nwu;
  if (name == "enu") return WorldFrame::enu;
  if (name == "ned") return WorldFrame::ned;
  throw UsageError(fmt::format("--frame: unknown frame '{}' (nwu, enu, ned)", name));
}

/// --bias X,Y,Z or mean:N into `s`.
void parse_bias(const std::string& bias, Settings& s) {
  if (bias.starts_with("mean:")) {
    const std::string n = bias.substr(5);
    size_t count = 0;
    const auto [p, ec] = std::from_chars(n.data(), n.data() + n.size(), count);
    if (ec != std::errc() || p != n.data() + n.size() || count == 0)
      throw UsageError(fmt::format("--bias: '{}' is not mean:N with a count N >= 1", bias));
    s.bias_mean_count = count;
  } else if (!bias.empty()) {
    std::vector<double> v;
    std::string bad;
    if (!parse_number_list(bias, v, bad))
      throw UsageError(fmt::format("--bias: '{}' is not a number", bad));
    if (v.size() != 3)
      throw UsageError(
          fmt::format("--bias: expected X,Y,Z (3 numbers) or mean:N, got {} numbers", v.size()));
    s.correction.bias = Vec3(v[0], v[1], v[2]);
  }
}

/// The method's tuning options: --gain for madgwick and fusion, --kp and --ki for mahony, none
/// for vqf (its authors' defaults).
void parse_gains(const FuseOptions& o, Settings& s) {
  const bool mahony = s.filter.method == AttitudeMethod::mahony;
  if (s.filter.method == AttitudeMethod::vqf && (o.gain || o.kp || o.ki))
    throw UsageError(
        fmt::format("--{}: vqf has no gain option (it runs with its authors' "
                    "parameters); --gain is madgwick's and fusion's, --kp and --ki "
                    "mahony's",
                    o.gain ? "gain" : (o.kp ? "kp" : "ki")));
  if (mahony && o.gain)
    throw UsageError(
        "--gain: mahony's gains are --kp and --ki (--gain is madgwick's and fusion's)");
  if (!mahony && (o.kp || o.ki))
    throw UsageError(fmt::format("--{}: only mahony has it ({}'s gain is --gain)",
                                 o.kp ? "kp" : "ki", o.method));
  const std::initializer_list<std::pair<std::optional<double>, const char*>> given = {
      {o.gain, "--gain"}, {o.kp, "--kp"}, {o.ki, "--ki"}};
  for (const auto& [value, name] : given)
    if (value && !(*value >= 0.0 && std::isfinite(*value)))
      throw UsageError(fmt::format("{}: {} is not a finite number >= 0", name, *value));
  s.filter.gain = o.gain;
  if (o.kp) s.filter.kp = *o.kp;
  if (o.ki) s.filter.ki = *o.ki;
}

Settings make_settings(const FuseOptions& o, Context& ctx) {
  Settings s;
  s.to = resolve_representation(o.common.to, o.common.degrees, "--to");
  if (!parse_time_unit(o.time_unit, s.units_per_second))
    throw UsageError(fmt::format("--time-unit: unknown unit '{}' (s, ms, us, ns)", o.time_unit));
  s.time_unit_given = o.time_unit_option && o.time_unit_option->count() > 0;
  if (o.gyro_unit == "deg/s")
    s.correction.rad_s_per_unit = kRadPerDegree;
  else if (o.gyro_unit != "rad/s")
    throw UsageError(fmt::format("--gyro-unit: unknown unit '{}' (rad/s, deg/s)", o.gyro_unit));
  if (o.accel_unit != "m/s2" && o.accel_unit != "g")
    throw UsageError(fmt::format("--accel-unit: unknown unit '{}' (m/s2, g)", o.accel_unit));
  s.accel_in_g = o.accel_unit == "g";
  parse_bias(o.bias, s);
  s.filter.method = parse_method(o.method);
  s.filter.frame = parse_frame(o.frame);
  parse_gains(o, s);
  if (!o.initial.empty()) {
    const Representation quat = resolve_representation("quat", o.common.degrees, "--initial");
    s.q_initial = parse_rotation_literal(o.initial, quat, o.common.degrees, "--initial", ctx.diag,
                                         o.common.strict)
                      .pose.rotation;
  }
  if (o.every < 1) throw UsageError("--every: N must be at least 1");
  s.every = static_cast<size_t>(o.every);
  s.rate_hz = o.rate_hz;
  s.time_out = resolve_time_output(o.time_unit_out, s.rate_hz > 0.0 ? 1.0 : s.units_per_second);
  return s;
}

/// The fields of fuse's rows, decided on the first data row: the time (unless --rate), the
/// gyroscope, the accelerometer and optionally the magnetometer, by --columns or the first 7
/// (6 with --rate) fields.
RowSpec row_spec(const FuseOptions& o, const Settings& s) {
  RowSpec spec;
  spec.rotation = false;
  spec.time = s.rate_hz <= 0.0;
  spec.number_count = 6;
  spec.same_field_count = false;
  spec.json_strings_are_numbers = true;
  const bool has_time = spec.time;
  spec.layout_rule = [columns = o.common.columns, has_time](const LayoutInput& in,
                                                            RowLayout& layout) {
    const int t = has_time ? 1 : 0;
    std::vector<size_t> cols;
    if (columns.empty()) {
      const size_t wanted = static_cast<size_t>(6 + t);
      if (in.effective_count < wanted)
        throw io::ParseError(
            in.input, in.line, "",
            fmt::format("expected {} fields ({}three gyroscope rates, three accelerometer "
                        "values), got {}",
                        wanted, has_time ? "a time, " : "", in.effective_count));
      for (size_t i = 0; i < wanted; ++i)
        cols.push_back(i);
    } else {
      try {
        cols = resolve_columns(without_hash(columns), in.names, in.field_count, {6 + t, 9 + t},
                               "--columns");
      } catch (const ColumnError& e) {
        throw UsageError(fmt::format("{} ({}GX,GY,GZ,AX,AY,AZ[,MX,MY,MZ]: {} or {} fields)",
                                     e.what(), has_time ? "T," : "", 6 + t, 9 + t));
      }
    }
    if (has_time) layout.time_col = cols[0];
    layout.number_cols.assign(cols.begin() + t, cols.end());
  };
  return spec;
}

/// A data row waiting for --bias mean:N, or a comment between such rows.
struct PendingLine {
  bool data = false;
  size_t line = 0;
  std::string text;  ///< data: the time field as read; comment: the whole line
  double t_s = 0.0;
  Vec3 gyro = Vec3::Zero();  ///< in the gyroscope's unit, uncorrected
  Vec3 accel = Vec3::Zero();
  Vec3 mag = Vec3::Zero();
};

}  // namespace

namespace {

/// One run over one input: reads rows, steps the filter, writes each row as it is read (after
/// the first N with --bias mean:N).
class FuseRun {
 public:
  FuseRun(const FuseOptions& o, const Settings& s, Context& ctx)
      : o_(o),
        s_(s),
        ctx_(ctx),
        source_(open_row_input(o.common.input, ctx), o.common, Representation{}, row_spec(o, s),
                ctx),
        sink_(o.common, s.to, ctx),
        rows_(source_, sink_, ctx, s.to, s.rate_hz <= 0.0, s.time_out.active, o.plot_path,
              o.plot_euler),
        axis_(s.units_per_second),
        bias_estimator_(s.bias_mean_count),
        correction_(s.correction),
        nominal_dt_s_(s.rate_hz > 0.0 ? 1.0 / s.rate_hz : 0.0) {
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
          if (sink_.is_open()) sink_.writer().finish();
          throw;
        }
        ctx_.diag.error(e.located());
        status = 1;
      }
    }
    if (!sink_.is_open()) sink_.write_headers(source_, {}, HeaderLines::all);
    if (s_.bias_mean_count > 0 && !bias_estimator_.done() && samples_ > 0)
      throw io::ParseError(source_.input_name(), 0, "",
                           fmt::format("--bias mean:{} needs {} samples, the input has {}",
                                       s_.bias_mean_count, s_.bias_mean_count, samples_));
    if (pending_count_ > 0 && waits_for_nominal_step())
      throw io::ParseError(source_.input_name(), 0, "",
                           "--method vqf needs a second sample (its nominal step is the first "
                           "time step) or --rate");
    sink_.finish();
    rows_.write_orientation_plot(first_time_text_);
    return status;
  }

 private:
  bool has_time() const { return s_.rate_hz <= 0.0; }
  bool marg() const { return source_.layout().number_cols.size() == 9; }
  bool vqf() const { return s_.filter.method == AttitudeMethod::vqf; }
  /// vqf's first sample waits for the second's time: its nominal step is the first time step.
  bool waits_for_nominal_step() const { return vqf() && !(nominal_dt_s_ > 0.0); }

  /// The first data row: decides the fields, writes the held headers (the names line rewritten).
  void start(const Row& row) {
    source_.resolve_layout(row);
    rows_.write_headers();
  }

  void comment(std::string_view text) {
    if (pending_count_ == 0) {
      sink_.write_comment(text);
      return;
    }
    PendingLine& p = push_pending();
    p.data = false;
    p.text.assign(text);
  }

  /// The row's time in seconds since the first sample, checked to increase.
  double row_time(const Row& row, std::string_view& time_text) {
    const size_t index = samples_;
    if (!has_time()) return static_cast<double>(data_rows_) / s_.rate_hz;
    const size_t time_col = source_.layout().time_col;
    if (time_col >= row.fields.size())
      source_.fail(row, time_col,
                   fmt::format("missing time field: the row has {} field{}", row.fields.size(),
                               row.fields.size() == 1 ? "" : "s"));
    time_text = source_.field_text(row, time_col);
    const Timestamp stamp = source_.time(row);
    if (index == 0) {
      axis_.set_origin(stamp);
      first_time_text_.assign(time_text);
      if (!s_.time_unit_given && looks_like_finer_unit(stamp))
        ctx_.diag.note(finer_unit_note(source_.input_name(), row.line, time_text));
      return 0.0;
    }
    const std::optional<double> relative = axis_.relative(stamp);
    if (!relative)
      source_.fail(row, time_col,
                   fmt::format("time {} is too far from the first sample's {}", time_text,
                               first_time_text_));
    return *relative;
  }

  void data_row(Row& row) {
    std::string_view time_text;
    const double t_s = row_time(row, time_text);
    ++data_rows_;         // with --rate, a rejected row keeps its time slot
    source_.decode(row);  // the sensors' numbers, finite
    if (samples_ > 0 && !(t_s > prev_t_s_)) {
      const size_t col = has_time() ? source_.layout().time_col : source_.layout().number_cols[0];
      source_.fail(row, col,
                   fmt::format("time {} is not after the previous sample's time {} (line {})",
                               time_text, prev_time_text_, prev_line_));
    }
    if (samples_ == 1 && vqf()) nominal_dt_s_ = t_s - prev_t_s_;
    prev_t_s_ = t_s;
    prev_line_ = row.line;
    prev_time_text_.assign(time_text);
    ++samples_;
    PendingLine& p = push_pending();
    p.data = true;
    p.line = row.line;
    if (has_time())
      p.text.assign(row.fields[source_.layout().time_col]);
    else
      p.text.clear();
    p.t_s = t_s;
    p.gyro = Vec3(row.number(0), row.number(1), row.number(2));
    p.accel = Vec3(row.number(3), row.number(4), row.number(5));
    if (marg()) p.mag = Vec3(row.number(6), row.number(7), row.number(8));
    if (s_.bias_mean_count > 0 && !bias_estimator_.done()) {
      if (!bias_estimator_.add(p.gyro)) return;
      correction_.bias = bias_estimator_.bias();
    }
    if (waits_for_nominal_step()) return;
    writing_ = true;
    for (size_t i = 0; i < pending_count_; ++i) {
      const PendingLine& q = pending_[i];
      if (q.data)
        sample(q);
      else
        sink_.write_comment(q.text);
    }
    pending_count_ = 0;
    writing_ = false;
  }

  /// The next slot of pending_, reused from row to row (its string keeps its capacity): a long
  /// run allocates nothing per row.
  PendingLine& push_pending() {
    if (pending_count_ == pending_.size()) pending_.emplace_back();
    return pending_[pending_count_++];
  }

  /// Checks of one sample's rates: a rate beyond any gyroscope's range, once.
  void check_rate(const PendingLine& p, const Vec3& omega_rad_s) {
    if (warned_rate_ || !(omega_rad_s.norm() > kAbsurdRateRadS)) return;
    warned_rate_ = true;
    const std::string what = fmt::format(
        "angular rate of {:.6g} rad/s exceeds 35 rad/s (2000 deg/s, the usual gyroscope "
        "range){}",
        omega_rad_s.norm(),
        s_.correction.rad_s_per_unit == 1.0 ? ": are the rates in deg/s? use --gyro-unit deg/s"
                                            : "");
    if (o_.common.strict) throw io::ParseError(source_.input_name(), p.line, "", what);
    ctx_.diag.warn(fmt::format("{}:{}: {}", source_.input_name(), p.line, what),
                   "absurd angular rate");
  }

  /// vqf reads the accelerometer's magnitude (its rest threshold is 0.5 m/s2): a first sample
  /// of about 1 read as m/s2, or of about 9.8 read as g, is a warning (--strict: an error).
  void check_accel_unit(const PendingLine& p) {
    const double norm = p.accel.norm();
    const bool looks_g = norm > 0.5 && norm < 2.0;
    const bool looks_m_s2 = norm > 5.0 && norm < 20.0;
    if (s_.accel_in_g ? !looks_m_s2 : !looks_g) return;
    const std::string what = fmt::format(
        "the first accelerometer sample's norm is {:.6g}: {}; vqf's rest detection reads m/s2",
        norm,
        s_.accel_in_g ? "m/s2 read as g? drop --accel-unit g"
                      : "g read as m/s2? use --accel-unit g");
    if (o_.common.strict) throw io::ParseError(source_.input_name(), p.line, "", what);
    ctx_.diag.warn(fmt::format("{}:{}: {}", source_.input_name(), p.line, what),
                   "accelerometer unit");
  }

  /// The initial orientation, in --frame: --initial, or gravity (and the magnetic field).
  Quat initial_orientation(const PendingLine& p) {
    if (s_.q_initial) return *s_.q_initial;
    const std::optional<Quat> q_nwu_body =
        orientation_from_gravity(p.accel, marg() ? &p.mag : nullptr);
    if (!q_nwu_body)
      throw io::ParseError(
          source_.input_name(), p.line, "",
          p.accel.isZero(0.0)
              ? "the first sample's accelerometer is all zero: no initial orientation from "
                "gravity; give --initial"
              : "the first sample's magnetometer is zero or parallel to gravity: no initial "
                "heading; give --initial");
    return frame_from_nwu(s_.filter.frame) * *q_nwu_body;
  }

  void sample(const PendingLine& p) {
    const Vec3 omega_rad_s = correction_.rad_s(p.gyro);
    if (!filter_) {
      AttitudeFilterOptions options = s_.filter;
      options.magnetometer = marg();
      options.nominal_dt_s = nominal_dt_s_;
      options.accel_m_s2_per_unit = s_.accel_in_g ? kStandardGravity : 1.0;
      filter_.emplace(options, initial_orientation(p), s_.q_initial.has_value());
      if (vqf()) check_accel_unit(p);
      filter_->start(omega_rad_s, p.accel, p.mag);
    } else {
      check_rate(p, omega_rad_s);
      filter_->update(omega_rad_s, p.accel, p.mag, p.t_s - last_t_s_);
    }
    last_t_s_ = p.t_s;
    if (index_++ % s_.every == 0) rows_.write(p.line, p.text, p.t_s, filter_->q_frame_body());
  }

  const FuseOptions& o_;
  const Settings& s_;
  Context& ctx_;
  RowSource source_;
  RowSink sink_;
  OrientationRows rows_;
  std::optional<AttitudeFilter> filter_;
  std::vector<PendingLine> pending_;  ///< the first pending_count_ are waiting
  size_t pending_count_ = 0;
  size_t data_rows_ = 0;
  size_t samples_ = 0;
  size_t index_ = 0;  ///< samples given to the filter
  TimeAxis axis_;
  std::string first_time_text_;
  double prev_t_s_ = 0.0;
  double last_t_s_ = 0.0;
  size_t prev_line_ = 0;
  std::string prev_time_text_;
  StaticBiasEstimator bias_estimator_;
  GyroCorrection correction_;
  bool writing_ = false;
  bool warned_rate_ = false;
  double nominal_dt_s_;  ///< vqf: 1 / --rate, else the first time step (0 until known)
};

int run(const FuseOptions& o, Context& ctx) {
  ctx.diag.set_quiet(o.common.quiet);
  const Settings s = make_settings(o, ctx);
  check_plot_path(o.plot_path, "--plot");
  parse_plot_euler(o.plot_euler);  // a bad sequence fails before the input is read
  configure_output(o.common, ctx);
  FuseRun fuse(o, s, ctx);
  return fuse.run();
}

}  // namespace

Runner setup_fuse(CLI::App& app) {
  auto o = std::make_shared<FuseOptions>();
  o->common.to = "quat";
  add_input_options(app, o->common);
  app.get_option("--columns")
      ->description(
          "Fields T,GX,GY,GZ,AX,AY,AZ[,MX,MY,MZ] (no T with --rate): 1-based indices, ranges or "
          "header names; 7 fields: gyroscope + accelerometer, 10: + magnetometer; default the "
          "first 7 (6)");
  o->time_unit_option =
      add_sample_time_options(app, o->common, o->rate_hz, o->time_unit, o->time_unit_out);
  app.add_option("--gyro-unit", o->gyro_unit, "Unit of the gyroscope rates: rad/s or deg/s")
      ->capture_default_str()
      ->type_name("UNIT")
      ->check(CLI::IsMember({"rad/s", "deg/s"}));
  app.add_option("--accel-unit", o->accel_unit,
                 "Unit of the accelerometer: m/s2 or g (only its direction is used)")
      ->capture_default_str()
      ->type_name("UNIT")
      ->check(CLI::IsMember({"m/s2", "g"}));
  app.add_option("--mag-unit", o->mag_unit,
                 "Unit of the magnetometer, any (uT, nT, gauss: only its direction is used)")
      ->type_name("UNIT");
  app.add_option("--bias", o->bias,
                 "Gyro bias to subtract, X,Y,Z in --gyro-unit, or mean:N for the mean of the "
                 "first N samples (a log that starts at rest), subtracted from every sample")
      ->type_name("X,Y,Z|mean:N");
  app.add_option("--frame", o->frame, "World frame: nwu (z up, x magnetic north), enu or ned")
      ->capture_default_str()
      ->type_name("FRAME")
      ->check(CLI::IsMember({"nwu", "enu", "ned"}));
  app.add_option("--initial", o->initial,
                 "Orientation at the first sample in --frame, a rotation literal REP=NUMBERS "
                 "(bare numbers: a quaternion w x y z); default: from its accelerometer "
                 "(+ magnetometer)")
      ->type_name("ROT");
  app.add_option("--method", o->method, "Filter: vqf, fusion, mahony, madgwick (see below)")
      ->capture_default_str()
      ->type_name("METHOD")
      ->check(CLI::IsMember({"vqf", "fusion", "mahony", "madgwick"}));
  app.add_option("--gain", o->gain,
                 "madgwick's beta (default 0.033, MARG 0.041) or fusion's gain (default 0.5)")
      ->type_name("G");
  app.add_option("--kp", o->kp, "mahony's proportional gain (default 1)")->type_name("KP");
  app.add_option("--ki", o->ki, "mahony's integral gain, the bias estimate's (default 0.3)")
      ->type_name("KI");
  add_plot_option(app, o->plot_path, "the orientation over time as Euler angles");
  app.add_option("--plot-euler", o->plot_euler,
                 "--plot: the Euler sequence drawn, in degrees (ZYX:rad: radians)")
      ->capture_default_str()
      ->type_name("SEQ");
  app.add_option("--every", o->every, "Write every N-th row only (the first is always written)")
      ->type_name("N")
      ->check(positive_number());
  add_output_options(app, o->common);
  app.add_flag("-q,--quiet", o->common.quiet, "No warnings on stderr");
  app.add_flag("--strict", o->common.strict,
               "Warnings are errors (a rate above 35 rad/s, a normalized --initial, gimbal lock "
               "in --to, vqf: an accelerometer in g read as m/s2 or the reverse)");
  app.add_flag("--skip-invalid", o->common.skip_invalid,
               "Report each bad row, leave it out and go on (the exit status is still 1)");
  app.footer(std::string(kFuseHelp) + "\n\n" + kRepresentationHelp);
  return [o](Context& ctx) { return run(*o, ctx); };
}

}  // namespace rotkit::cli
