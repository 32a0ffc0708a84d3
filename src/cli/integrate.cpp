// rotkit integrate: gyroscope logs (a time and three angular rates per row) to orientations.
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/orientation_rows.hpp"
#include "cli/row_sink.hpp"
#include "cli/row_source.hpp"
#include "core/gyro_bias.hpp"
#include "core/kinematics.hpp"
#include "io/errors.hpp"

namespace rotkit::cli {

namespace {

struct IntegrateOptions : SampleOptions {
  std::string frame = "body";
  std::string method = "rk4";
  std::string interp = "cubic";
  double max_gap_s = 0.0;  ///< 0: no check
};

const char* const kIntegrateHelp = R"(
Input: rows with a time and three angular rates (x y z), by default the first four fields (a
header naming a pose's fields there, tx or qx, is an error: a trajectory, not a gyroscope log);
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
struct IntegrateSettings : SampleSettings {
  IntegratorOptions integrator;
};

IntegrationMethod parse_integration_method(const std::string& name) {
  if (name == "euler") return IntegrationMethod::euler;
  if (name == "midpoint") return IntegrationMethod::midpoint;
  if (name == "rk4") return IntegrationMethod::rk4;
  if (name == "exp") return IntegrationMethod::exp;
  if (name == "exp2") return IntegrationMethod::exp2;
  throw UsageError(
      fmt::format("--method: unknown method '{}' (euler, midpoint, rk4, exp, exp2)", name));
}

IntegrateSettings make_settings(const IntegrateOptions& o, Context& ctx) {
  IntegrateSettings s;
  resolve_sample_settings(o, ctx, s);
  s.integrator.method = parse_integration_method(o.method);
  if (o.interp == "linear")
    s.integrator.interp = RateInterpolation::linear;
  else if (o.interp != "cubic")
    throw UsageError(fmt::format("--interp: unknown interpolation '{}' (cubic, linear)", o.interp));
  if (o.frame == "world")
    s.integrator.world_frame = true;
  else if (o.frame != "body")
    throw UsageError(fmt::format("--frame: unknown frame '{}' (body, world)", o.frame));
  if (s.q_initial) s.integrator.q_initial = *s.q_initial;
  return s;
}

/// An input line that waits for the orientation of a sample: a data row (its time field) or a
/// comment between data rows, kept so that the output keeps the input's order.
struct IntegrateLine {
  bool data = false;
  size_t line = 0;
  size_t index = 0;  ///< sample index (data)
  std::string text;  ///< data: the time field as read; comment: the whole line
  double t_s = 0.0;
  Vec3 rate = Vec3::Zero();  ///< data, while --bias mean:N waits: the rate in the gyro unit
};

/// FIFO of IntegrateLine whose slots are reused (their strings keep their capacity), so that a
/// long run allocates nothing per row.
class PendingQueue {
 public:
  bool empty() const { return size_ == 0; }
  size_t size() const { return size_; }
  IntegrateLine& at(size_t i) { return slots_[(head_ + i) % slots_.size()]; }
  IntegrateLine& front() { return at(0); }
  IntegrateLine& push() {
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
    std::vector<IntegrateLine> bigger(std::max<size_t>(4, 2 * slots_.size()));
    for (size_t i = 0; i < size_; ++i)
      bigger[i] = std::move(at(i));
    slots_ = std::move(bigger);
    head_ = 0;
  }

  std::vector<IntegrateLine> slots_;
  size_t head_ = 0;
  size_t size_ = 0;
};

/// The fields of integrate's rows: the time (unless --rate) and the three rates, by --columns
/// T,X,Y,Z (X,Y,Z with --rate) or the first four (three) fields.
RowSpec row_spec(const IntegrateOptions& o, const IntegrateSettings& s) {
  const bool timed = s.rate_hz <= 0.0;
  return sample_row_spec(
      o.common.columns, timed, {timed ? 4 : 3}, timed ? "a time and three rates" : "three rates",
      timed ? " (a time and three rates: T,X,Y,Z)" : " (three rates with --rate: X,Y,Z)");
}

/// One run over one input: reads rows, feeds the integrator, writes each row when its
/// orientation is final.
class Integration : public SampleRun {
 public:
  Integration(const IntegrateOptions& o, const IntegrateSettings& s, Context& ctx)
      : SampleRun(o, s, row_spec(o, s), ctx, o.max_gap_s),
        s_(s),
        integrator_(s.integrator),
        bias_estimator_(s.bias_mean_count),
        correction_(s.correction) {}

  int run() {
    const int status = read_rows();
    end_of_input(true);
    sink_.finish();
    rows_.write_orientation_plot(clock_.first_time_text());
    return status;
  }

 private:
  void before_error() override { end_of_input(false); }

  void comment(std::string_view text) override {
    if (pending_.empty()) {
      sink_.write_comment(text);
      return;
    }
    IntegrateLine& p = pending_.push();
    p.data = false;
    p.line = 0;
    p.text.assign(text);
  }

  void data_row(Row& row) override {
    const size_t index = clock_.samples();
    const double t_s = clock_.time(row);
    source_.decode(row);  // the three rates
    const Vec3 rate(row.number(0), row.number(1), row.number(2));
    clock_.accept(row);
    IntegrateLine& p = pending_.push();
    p.data = true;
    p.line = row.line;
    p.index = index;
    if (has_time())
      p.text.assign(row.fields[source_.layout().time_col]);
    else
      p.text.clear();
    p.t_s = t_s;
    p.rate = rate;
    if (s_.bias_mean_count > 0 && !bias_estimator_.done()) {
      if (!bias_estimator_.add(rate)) return;
      correction_.bias = bias_estimator_.bias();
      for (size_t i = 0; i < pending_.size(); ++i) {
        const IntegrateLine& q = pending_.at(i);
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
      const IntegrateLine& p = pending_.front();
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
      if (at_end && clock_.samples() > 0)
        throw io::ParseError(source_.input_name(), 0, "",
                             fmt::format("--bias mean:{} needs {} samples, the input has {}",
                                         s_.bias_mean_count, s_.bias_mean_count, clock_.samples()));
      return;
    }
    integrator_.finish(ready_);
    drain();
  }

  const IntegrateSettings& s_;
  StreamingIntegrator integrator_;
  PendingQueue pending_;
  std::vector<StreamingIntegrator::Output> ready_;
  StaticBiasEstimator bias_estimator_;  ///< --bias mean:N
  GyroCorrection correction_;           ///< the bias estimate replaces --bias once known
};

}  // namespace

Runner setup_integrate(CLI::App& app) {
  auto o = std::make_shared<IntegrateOptions>();
  add_sample_input_options(
      app, *o,
      "Fields T,X,Y,Z (time and three rates; X,Y,Z with --rate): 1-based indices, a range "
      "or header names; default: the first four (three) fields");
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
  app.add_option("--max-gap", o->max_gap_s, "Warn about a step longer than S seconds")
      ->type_name("S")
      ->check(positive_number());
  add_sample_output_options(
      app, *o, "Warnings are errors (--max-gap, a normalized --initial, gimbal lock in --to)");
  app.footer(std::string(kIntegrateHelp) + "\n\n" + kRepresentationHelp);
  return [o](Context& ctx) {
    const IntegrateSettings s = make_settings(*o, ctx);
    return Integration(*o, s, ctx).run();
  };
}

}  // namespace rotkit::cli
