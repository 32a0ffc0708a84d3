#include "cli/orientation_rows.hpp"

#include <utility>

#include <fmt/format.h>

#include "cli/plot_output.hpp"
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
    names.push_back(timed_ ? sink_.time_name(source_.field_names()[source_.layout().time_col])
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

}  // namespace rotkit::cli
