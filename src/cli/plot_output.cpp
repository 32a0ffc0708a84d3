#include "cli/plot_output.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "cli/text.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"

namespace rotkit::cli {

namespace {

// A header name without its leading '#' and the blanks around it.
std::string_view trimmed_label(std::string_view s) {
  return trim_chars(s, "# \t", " \t");
}

/// The name without its unit, and the unit ("" for none).
std::pair<std::string, std::string> split_unit(std::string_view name) {
  name = trimmed_label(name);
  for (const auto& [open, close] : std::array<std::pair<char, char>, 2>{{{'[', ']'}, {'(', ')'}}}) {
    const size_t at = name.rfind(open);
    if (!name.empty() && name.back() == close && at != std::string_view::npos && at > 0) {
      const std::string_view unit = name.substr(at + 1, name.size() - at - 2);
      return {std::string(trimmed_label(name.substr(0, at))), std::string(trimmed_label(unit))};
    }
  }
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 10> suffixes = {{
      {"_rad_s", "rad/s"},
      {"_m_s", "m/s"},
      {"_deg", "deg"},
      {"_rad", "rad"},
      {"_ms", "ms"},
      {"_us", "us"},
      {"_ns", "ns"},
      {"_m", "m"},
      {"_s", "s"},
      {"_pct", "%"},
  }};
  for (const auto& [suffix, unit] : suffixes)
    if (name.size() > suffix.size() && name.substr(name.size() - suffix.size()) == suffix)
      return {std::string(name.substr(0, name.size() - suffix.size())), std::string(unit)};
  return {std::string(name), ""};
}

}  // namespace

void add_plot_option(CLI::App& app, std::string& path, const std::string& what,
                     const std::string& name) {
  app.add_option(name, path, "Also draw " + what + " as an SVG file (a picture any browser opens)")
      ->type_name("FILE");
}

void write_plot(const std::string& path, const io::PlotSpec& spec, Context& ctx) {
  const std::string svg = io::render_svg(spec);
  if (path == "-") {
    ctx.out.buffer().append(svg.data(), svg.data() + svg.size());
    ctx.out.flush();
    return;
  }
  io::write_text_file(path, svg);
}

void check_plot_path(const std::string& path, const std::string& option) {
  if (path == "-")
    throw UsageError(option + " -: standard output holds the rows; give a file (" + option +
                     " out.svg)");
}

std::string name_unit(std::string_view name) {
  return split_unit(name).second;
}

std::string axis_label(std::string_view name) {
  const auto [base, unit] = split_unit(name);
  return unit.empty() ? base : fmt::format("{} [{}]", base, unit);
}

PlotTimes relative_time(std::vector<double> t, std::string label, std::string_view first_text) {
  PlotTimes axis{std::move(t), std::move(label)};
  double lo = INFINITY, hi = -INFINITY;
  for (const double v : axis.x)
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!(hi >= lo) || axis.x.empty() || !std::isfinite(axis.x.front())) return axis;
  const double span = hi - lo;
  const double first = axis.x.front();
  if (std::abs(first) <= 1e4 * std::max(span, 1e-300) && std::abs(first) < 1e6) return axis;
  for (double& v : axis.x)
    v -= first;
  axis.label += fmt::format(" since {}", first_text);
  return axis;
}

Plane parse_plane(const std::string& text) {
  if (text == "xy") return Plane{0, 1, "x", "y"};
  if (text == "xz") return Plane{0, 2, "x", "z"};
  if (text == "yz") return Plane{1, 2, "y", "z"};
  throw UsageError(fmt::format("--plane: '{}' is not xy, xz or yz", io::printable(text)));
}

io::PlotSeries trajectory_series(const std::vector<Pose>& poses, const Plane& plane,
                                 std::string name) {
  io::PlotSeries s;
  s.name = std::move(name);
  s.mark_ends = true;
  s.x.reserve(poses.size());
  s.y.reserve(poses.size());
  for (const Pose& p : poses) {
    s.x.push_back(p.translation[plane.u]);
    s.y.push_back(p.translation[plane.v]);
  }
  return s;
}

io::PlotSpec time_series_plot(std::vector<double> t_s, std::string_view first_text,
                              std::vector<io::PlotSeries> series, std::string ylabel,
                              std::string title) {
  const PlotTimes axis = relative_time(std::move(t_s), "t [s]", first_text);
  io::PlotSpec spec;
  for (io::PlotSeries& s : series) {
    s.x = axis.x;
    spec.series.push_back(std::move(s));
  }
  spec.xlabel = axis.label;
  spec.ylabel = std::move(ylabel);
  spec.title = std::move(title);
  return spec;
}

PlotEuler parse_plot_euler(const std::string& text) {
  std::string_view seq = text;
  PlotEuler e;
  if (seq.ends_with(":rad") || seq.ends_with(":deg")) {
    e.degrees = seq.ends_with(":deg");
    seq.remove_suffix(4);
  }
  const std::optional<EulerSequence> parsed = parse_euler_sequence(seq);
  if (!parsed || parsed->count != 3)
    throw UsageError(fmt::format(
        "--plot-euler: '{}' is not an Euler sequence of three axes (ZYX, XYZ, zyx, ZXZ, ...; :rad "
        "for radians)",
        io::printable(text)));
  e.seq = *parsed;
  return e;
}

io::PlotSpec euler_plot(std::vector<double> t_s, const std::vector<Quat>& q_world_body,
                        const PlotEuler& e, std::string title) {
  const std::string unit = e.degrees ? "deg" : "rad";
  const double scale = e.degrees ? 180.0 / std::numbers::pi : 1.0;
  const std::string name = e.seq.name();
  std::vector<io::PlotSeries> series(3);
  for (size_t i = 0; i < 3; ++i) {
    series[i].name = fmt::format("{}{} [{}]", name[i], i + 1, unit);
    series[i].y.reserve(q_world_body.size());
  }
  for (const Quat& q : q_world_body) {
    const Vec3 angles = euler_from_quat(e.seq, q).angles_rad * scale;
    for (size_t i = 0; i < 3; ++i)
      series[i].y.push_back(angles[static_cast<int>(i)]);
  }
  return time_series_plot(std::move(t_s), "", std::move(series),
                          fmt::format("{} Euler angles [{}]", name, unit), std::move(title));
}

std::string legend_number(double v) {
  return fmt::format("{:.4g}", v);
}

std::string short_name(std::string_view path) {
  const size_t slash = path.rfind('/');
  return std::string(
      slash == std::string_view::npos || slash + 1 == path.size() ? path : path.substr(slash + 1));
}

void parse_plot_size(const std::string& text, io::PlotSpec& spec) {
  const size_t x = text.find('x');
  double w = 0, h = 0;
  if (x == std::string::npos || !io::parse_double(std::string_view(text).substr(0, x), w) ||
      !io::parse_double(std::string_view(text).substr(x + 1), h) || !(w >= 200 && w <= 10000) ||
      !(h >= 150 && h <= 10000) || w != std::floor(w) || h != std::floor(h))
    throw UsageError(fmt::format(
        "--size: '{}' is not WxH in pixels (width 200 to 10000, height 150 to 10000, e.g. 800x500)",
        io::printable(text)));
  spec.width_px = static_cast<int>(w);
  spec.height_px = static_cast<int>(h);
}

}  // namespace rotkit::cli
