// rotkit fuse: orientation from gyroscope + accelerometer (+ magnetometer) logs, by an attitude
// filter (VQF, the default; Madgwick's revised AHRS as in x-io Fusion; Mahony; Madgwick; the
// ahrs package's EKF).
#include <cmath>
#include <initializer_list>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/literal.hpp"
#include "cli/orientation_rows.hpp"
#include "cli/row_sink.hpp"
#include "cli/row_source.hpp"
#include "core/attitude_filter.hpp"
#include "core/gyro_bias.hpp"
#include "io/errors.hpp"

namespace rotkit::cli {

namespace {

struct FuseOptions : SampleOptions {
  std::string accel_unit = "m/s2";
  std::string mag_unit;
  std::string frame = "nwu";
  std::string method = "vqf";
  std::optional<double> gain;
  std::optional<double> kp;
  std::optional<double> ki;
  std::optional<std::string> variances;  ///< ekf: G,A[,M]
};

/// Standard gravity (CGPM 1901), m/s^2 per g: vqf's accelerometer is in m/s^2.
constexpr double kStandardGravity = 9.80665;

/// |omega| above this (2000 deg/s, the usual gyroscope range) suggests deg/s read as rad/s.
constexpr double kAbsurdRateRadS = 35.0;

const char* const kFuseHelp = R"(
Input: rows with a time, three gyroscope rates and three accelerometer values (IMU), or also
three magnetometer values (MARG): --columns T,GX,GY,GZ,AX,AY,AZ[,MX,MY,MZ] by 1-based index,
range or header name (default: the first 7 fields, an error when the header names a pose's
fields there, tx or qx; 10 fields select MARG), e.g. for the ahrs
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
  ekf       the quaternion extended Kalman filter of ahrs 0.4's EKF (Sabatini 2006, IEEE
            Trans. Biomed. Eng. 53(7)): the gyroscope drives the prediction, the directions of
            the accelerometer and the magnetometer correct it against their references,
            gravity up and the field as row 0's magnetometer sees it at the initial
            orientation, its horizontal part on north (ahrs's EKF with a_ref (0, 0, 1) and
            that magnetic_ref). --variances G,A,M: the noise variances, 0.09,0.25,0.64.
Differences from ahrs 0.4: an all-zero gyroscope is a rate like any other (ahrs returns the
previous orientation), mahony subtracts its bias estimate also when the accelerometer is
zero, and ekf then predicts from the gyroscope (ahrs keeps the orientation); ahrs's Mahony
MARG puts magnetic north on y (its world is --frame enu).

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
struct FuseSettings : SampleSettings {  ///< q_initial: in --frame
  AttitudeFilterOptions filter;
  bool accel_in_g = false;
};

AttitudeMethod parse_attitude_method(const std::string& name) {
  if (name == "mahony") return AttitudeMethod::mahony;
  if (name == "madgwick") return AttitudeMethod::madgwick;
  if (name == "fusion") return AttitudeMethod::fusion;
  if (name == "vqf") return AttitudeMethod::vqf;
  if (name == "ekf") return AttitudeMethod::ekf;
  throw UsageError(
      fmt::format("--method: unknown method '{}' (vqf, fusion, mahony, madgwick, ekf)", name));
}

WorldFrame parse_frame(const std::string& name) {
  if (name == "nwu") return WorldFrame::nwu;
  if (name == "enu") return WorldFrame::enu;
  if (name == "ned") return WorldFrame::ned;
  throw UsageError(fmt::format("--frame: unknown frame '{}' (nwu, enu, ned)", name));
}

/// ekf's --variances G,A[,M]: the gyroscope's, the accelerometer's and the magnetometer's noise
/// variances, each > 0.
EkfVariances parse_variances(const std::string& text) {
  std::vector<double> v;
  std::string bad;
  if (!parse_number_list(text, v, bad))
    throw UsageError(fmt::format("--variances: '{}' is not a number", io::printable(bad)));
  if (v.size() != 2 && v.size() != 3)
    throw UsageError(fmt::format(
        "--variances: give 2 or 3 numbers, the gyroscope's, the accelerometer's and the "
        "magnetometer's noise variances (G,A or G,A,M), not {}",
        v.size()));
  for (double x : v)
    if (!(x > 0.0 && std::isfinite(x)))
      throw UsageError(fmt::format("--variances: {} is not a finite number > 0", x));
  EkfVariances out;
  out.gyro = v[0];
  out.accel = v[1];
  if (v.size() == 3) out.mag = v[2];
  return out;
}

/// The method's tuning options: --gain for madgwick and fusion, --kp and --ki for mahony,
/// --variances for ekf, none for vqf (its authors' defaults).
void parse_gains(const FuseOptions& o, FuseSettings& s) {
  const bool mahony = s.filter.method == AttitudeMethod::mahony;
  const bool ekf = s.filter.method == AttitudeMethod::ekf;
  if (ekf && (o.gain || o.kp || o.ki))
    throw UsageError(
        fmt::format("--{}: ekf's tuning is --variances (--gain is madgwick's and fusion's, "
                    "--kp and --ki mahony's)",
                    o.gain ? "gain" : (o.kp ? "kp" : "ki")));
  if (!ekf && o.variances)
    throw UsageError(fmt::format("--variances: only ekf has it (not {})", o.method));
  if (ekf && o.variances) s.filter.variances = parse_variances(*o.variances);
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

FuseSettings make_settings(const FuseOptions& o, Context& ctx) {
  FuseSettings s;
  resolve_sample_settings(o, ctx, s);
  if (o.accel_unit != "m/s2" && o.accel_unit != "g")
    throw UsageError(fmt::format("--accel-unit: unknown unit '{}' (m/s2, g)", o.accel_unit));
  s.accel_in_g = o.accel_unit == "g";
  s.filter.method = parse_attitude_method(o.method);
  s.filter.frame = parse_frame(o.frame);
  parse_gains(o, s);
  return s;
}

/// The fields of fuse's rows: the time (unless --rate), the gyroscope, the accelerometer and
/// optionally the magnetometer, by --columns or the first 7 (6 with --rate) fields.
RowSpec row_spec(const FuseOptions& o, const FuseSettings& s) {
  const bool timed = s.rate_hz <= 0.0;
  const int t = timed ? 1 : 0;
  return sample_row_spec(
      o.common.columns, timed, {6 + t, 9 + t},
      fmt::format("{}three gyroscope rates, three accelerometer values", timed ? "a time, " : ""),
      fmt::format(" ({}GX,GY,GZ,AX,AY,AZ[,MX,MY,MZ]: {} or {} fields)", timed ? "T," : "", 6 + t,
                  9 + t));
}

/// A data row waiting for --bias mean:N, or a comment between such rows.
struct FuseLine {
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
class FuseRun : public SampleRun {
 public:
  FuseRun(const FuseOptions& o, const FuseSettings& s, Context& ctx)
      : SampleRun(o, s, row_spec(o, s), ctx),
        o_(o),
        s_(s),
        bias_estimator_(s.bias_mean_count),
        correction_(s.correction),
        nominal_dt_s_(s.rate_hz > 0.0 ? 1.0 / s.rate_hz : 0.0) {}

  int run() {
    const int status = read_rows();
    if (s_.bias_mean_count > 0 && !bias_estimator_.done() && clock_.samples() > 0)
      throw io::ParseError(source_.input_name(), 0, "",
                           fmt::format("--bias mean:{} needs {} samples, the input has {}",
                                       s_.bias_mean_count, s_.bias_mean_count, clock_.samples()));
    if (pending_count_ > 0 && waits_for_nominal_step())
      throw io::ParseError(source_.input_name(), 0, "",
                           "--method vqf needs a second sample (its nominal step is the first "
                           "time step) or --rate");
    sink_.finish();
    rows_.write_orientation_plot(clock_.first_time_text());
    return status;
  }

 private:
  bool marg() const { return source_.layout().number_cols.size() == 9; }
  bool vqf() const { return s_.filter.method == AttitudeMethod::vqf; }
  /// vqf's first sample waits for the second's time: its nominal step is the first time step.
  bool waits_for_nominal_step() const { return vqf() && !(nominal_dt_s_ > 0.0); }

  void comment(std::string_view text) override {
    if (pending_count_ == 0) {
      sink_.write_comment(text);
      return;
    }
    FuseLine& p = push_pending();
    p.data = false;
    p.text.assign(text);
  }

  void data_row(Row& row) override {
    const double t_s = clock_.time(row);
    source_.decode(row);  // the sensors' numbers, finite
    const double dt_s = clock_.accept(row);
    if (clock_.samples() == 2 && vqf()) nominal_dt_s_ = dt_s;
    FuseLine& p = push_pending();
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
      const FuseLine& q = pending_[i];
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
  FuseLine& push_pending() {
    if (pending_count_ == pending_.size()) pending_.emplace_back();
    return pending_[pending_count_++];
  }

  /// Checks of one sample's rates: a rate beyond any gyroscope's range, once.
  void check_rate(const FuseLine& p, const Vec3& omega_rad_s) {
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
  void check_accel_unit(const FuseLine& p) {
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
  Quat initial_orientation(const FuseLine& p) {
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

  void sample(const FuseLine& p) {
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
  const FuseSettings& s_;
  std::optional<AttitudeFilter> filter_;
  std::vector<FuseLine> pending_;  ///< the first pending_count_ are waiting
  size_t pending_count_ = 0;
  size_t index_ = 0;  ///< samples given to the filter
  double last_t_s_ = 0.0;
  StaticBiasEstimator bias_estimator_;
  GyroCorrection correction_;
  bool warned_rate_ = false;
  double nominal_dt_s_;  ///< vqf: 1 / --rate, else the first time step (0 until known)
};

}  // namespace

Runner setup_fuse(CLI::App& app) {
  auto o = std::make_shared<FuseOptions>();
  add_sample_input_options(
      app, *o,
      "Fields T,GX,GY,GZ,AX,AY,AZ[,MX,MY,MZ] (no T with --rate): 1-based indices, ranges or "
      "header names; 7 fields: gyroscope + accelerometer, 10: + magnetometer; default the "
      "first 7 (6)");
  app.add_option("--accel-unit", o->accel_unit,
                 "Unit of the accelerometer: m/s2 or g (only its direction is used)")
      ->capture_default_str()
      ->type_name("UNIT")
      ->check(CLI::IsMember({"m/s2", "g"}));
  app.add_option("--mag-unit", o->mag_unit,
                 "Unit of the magnetometer, any (uT, nT, gauss: only its direction is used)")
      ->type_name("UNIT");
  app.add_option("--frame", o->frame, "World frame: nwu (z up, x magnetic north), enu or ned")
      ->capture_default_str()
      ->type_name("FRAME")
      ->check(CLI::IsMember({"nwu", "enu", "ned"}));
  app.add_option("--initial", o->initial,
                 "Orientation at the first sample in --frame, a rotation literal REP=NUMBERS "
                 "(bare numbers: a quaternion w x y z); default: from its accelerometer "
                 "(+ magnetometer)")
      ->type_name("ROT");
  app.add_option("--method", o->method, "Filter: vqf, fusion, mahony, madgwick, ekf (see below)")
      ->capture_default_str()
      ->type_name("METHOD")
      ->check(CLI::IsMember({"vqf", "fusion", "mahony", "madgwick", "ekf"}));
  app.add_option("--gain", o->gain,
                 "madgwick's beta (default 0.033, MARG 0.041) or fusion's gain (default 0.5)")
      ->type_name("G");
  app.add_option("--kp", o->kp, "mahony's proportional gain (default 1)")->type_name("KP");
  app.add_option("--ki", o->ki, "mahony's integral gain, the bias estimate's (default 0.3)")
      ->type_name("KI");
  app.add_option("--variances", o->variances,
                 "ekf's noise variances of the gyroscope, the accelerometer and the "
                 "magnetometer (of their unit directions): G,A or G,A,M (default "
                 "0.09,0.25,0.64, ahrs's 0.3^2, 0.5^2, 0.8^2)")
      ->type_name("G,A[,M]");
  add_sample_output_options(app, *o,
                            "Warnings are errors (a rate above 35 rad/s, a normalized --initial, "
                            "gimbal lock in --to, vqf: an accelerometer in g read as m/s2 or the "
                            "reverse)");
  app.footer(std::string(kFuseHelp) + "\n\n" + kRepresentationHelp);
  return [o](Context& ctx) {
    const FuseSettings s = make_settings(*o, ctx);
    return FuseRun(*o, s, ctx).run();
  };
}

}  // namespace rotkit::cli
