#include "io/svg_plot.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <limits>

#include <fmt/format.h>

#include "io/errors.hpp"

namespace rotkit::io {

namespace {

constexpr double kFontPx = 12.0;
constexpr double kCharPx = 0.58 * kFontPx;  ///< DejaVu Sans' average advance, a little over
constexpr double kLinePx = 2.0;             ///< series lines: at least 1.5 px, as issue 17 asks
constexpr const char* kFont = "DejaVu Sans,Arial,Helvetica,sans-serif";
constexpr const char* kAxisGrey = "#444444";
constexpr const char* kGridGrey = "#dddddd";
constexpr int kColourLevels = 64;

/// Tableau's 10 colours without its grey: saturated, told apart by most colour-blind readers.
constexpr std::array<const char*, 9> kPalette = {"#1f77b4", "#d62728", "#2ca02c",
                                                 "#ff7f0e", "#9467bd", "#17becf",
                                                 "#e377c2", "#8c564b", "#bcbd22"};

double text_width(std::string_view s) {
  size_t chars = 0;
  for (const char c : s)
    chars += (static_cast<unsigned char>(c) & 0xC0) != 0x80;  // UTF-8 lead bytes
  return static_cast<double>(chars) * kCharPx;
}

/// "12.3": one decimal, no "-0.0".
std::string px(double v) {
  const double r = std::round(v * 10.0) / 10.0;
  return fmt::format("{:.1f}", r == 0.0 ? 0.0 : r);
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
  double span() const { return hi - lo; }
};

/// A zero span widened to one the ticks can divide.
Range widened(Range r) {
  if (r.empty()) return Range{0.0, 1.0};
  if (r.span() > 0.0) return r;
  const double half = r.lo == 0.0 ? 1.0 : std::abs(r.lo) * 0.05;
  return Range{r.lo - half, r.hi + half};
}

Range padded(Range r, double fraction) {
  const double pad = r.span() * fraction;
  return Range{r.lo - pad, r.hi + pad};
}

struct Axis {
  Range range;
  double step = 1.0;
  std::vector<double> ticks;
  std::vector<std::string> labels;
  double label_width = 0.0;  ///< the widest label, px
};

Axis make_axis(Range range, double step) {
  Axis a{range, step, tick_values(range.lo, range.hi, step), {}, 0.0};
  for (const double t : a.ticks) {
    a.labels.push_back(format_tick(t, step));
    a.label_width = std::max(a.label_width, text_width(a.labels.back()));
  }
  return a;
}

/// The finest 1-2-5 ticks of `range` whose labels fit along `length_px` (horizontal: side by
/// side with 16 px between; vertical: 40 px apart).
Axis fit_axis(Range range, double length_px, bool horizontal) {
  const int most = std::max(2, static_cast<int>(length_px / (horizontal ? 50.0 : 40.0)));
  for (int n = most; n > 2; --n) {
    Axis a = make_axis(range, nice_step(range.span(), n));
    if (!horizontal || (a.label_width + 16.0) * static_cast<double>(a.ticks.size()) <= length_px)
      return a;
  }
  return make_axis(range, nice_step(range.span(), 2));
}

struct Frame {
  double left = 0, top = 0, width = 0, height = 0;  ///< the plot area, px
  Axis x, y;
  double to_px(double v) const { return left + (v - x.range.lo) / x.range.span() * width; }
  double to_py(double v) const { return top + (y.range.hi - v) / y.range.span() * height; }
};

struct Bounds {
  Range x, y, value;
};

Bounds data_bounds(const PlotSpec& spec) {
  Bounds b;
  const auto add_points = [&](const std::vector<double>& xs, const std::vector<double>& ys) {
    for (size_t i = 0; i < xs.size() && i < ys.size(); ++i)
      if (std::isfinite(xs[i]) && std::isfinite(ys[i])) {
        b.x.add(xs[i]);
        b.y.add(ys[i]);
      }
  };
  for (const PlotSeries& s : spec.series)
    add_points(s.x, s.y);
  for (const PlotColoured& c : spec.coloured) {
    add_points(c.x, c.y);
    for (const double v : c.value)
      b.value.add(v);
  }
  for (const PlotLevel& l : spec.levels)
    b.y.add(l.y);
  return b;
}

/// The plot area and its axes: margins for the title, the labels and the tick labels, and
/// `right_px` to its right (legend, colour bar). Equal aspect: both ranges widened about their
/// centres to one scale, with one tick step.
Frame make_frame(const PlotSpec& spec, const Bounds& b, double right_px) {
  Frame f;
  f.top = spec.title.empty() ? 16.0 : 40.0;
  const double bottom = spec.xlabel.empty() ? 30.0 : 50.0;
  f.height = std::max(40.0, spec.height_px - f.top - bottom);
  Range xr = widened(b.x), yr = padded(widened(b.y), 0.05);
  if (spec.equal_aspect) xr = padded(xr, 0.05);
  double left = 0.0;
  for (int pass = 0; pass < 2; ++pass) {  // the tick labels' width sets the left margin
    f.y = fit_axis(yr, f.height, false);
    left = f.y.label_width + (spec.ylabel.empty() ? 14.0 : 34.0);
    f.width = std::max(40.0, spec.width_px - left - 16.0 - right_px);
    if (!spec.equal_aspect) break;
    const double scale = std::min(f.width / xr.span(), f.height / yr.span());
    const double xc = (xr.lo + xr.hi) / 2.0, yc = (yr.lo + yr.hi) / 2.0;
    const double xh = f.width / scale / 2.0, yh = f.height / scale / 2.0;
    const Range ex{xc - xh, xc + xh}, ey{yc - yh, yc + yh};
    const double step =
        std::max(fit_axis(ex, f.width, true).step, fit_axis(ey, f.height, false).step);
    f.x = make_axis(ex, step);
    f.y = make_axis(ey, step);
    if (pass == 0) yr = ey;
  }
  f.left = left;
  if (!spec.equal_aspect) f.x = fit_axis(xr, f.width, true);
  return f;
}

/// A line in pixels, reduced; pieces split at points that are not finite.
struct PixelLine {
  std::vector<double> px, py;
  std::vector<size_t> index;  ///< each point's index in the data
};

/// A point of a line kept by a reducer: its index in the data and its pixel coordinates.
struct Kept {
  size_t index;
  double px, py;
};

/// Min/max per pixel column, streamed (reduce_by_column): in each column floor(px) the first,
/// lowest, highest and last point, in index order. Precondition: px non-decreasing.
class ColumnReducer {
 public:
  void add(const Kept& p, std::vector<Kept>& out) {
    if (has_ && std::floor(p.px) == column_) {
      if (p.py < low_.py) low_ = p;
      if (p.py > high_.py) high_ = p;
      last_ = p;
      return;
    }
    finish(out);
    has_ = true;
    column_ = std::floor(p.px);
    first_ = low_ = high_ = last_ = p;
  }
  void finish(std::vector<Kept>& out) {
    if (!has_) return;
    const bool low_first = low_.index < high_.index;
    for (const Kept& k : {first_, low_first ? low_ : high_, low_first ? high_ : low_, last_})
      if (out.empty() || out.back().index != k.index) out.push_back(k);
    has_ = false;
  }

 private:
  bool has_ = false;
  double column_ = 0.0;
  Kept first_{}, low_{}, high_{}, last_{};
};

/// Points at least `tolerance` px (in x or y) from the last one kept, streamed
/// (reduce_by_distance); the first and the last are always kept.
class DistanceReducer {
 public:
  explicit DistanceReducer(double tolerance) : tolerance_(tolerance) {}
  void add(const Kept& p, std::vector<Kept>& out) {
    last_ = p;
    has_last_ = true;
    if (started_ && std::abs(p.px - out.back().px) < tolerance_ &&
        std::abs(p.py - out.back().py) < tolerance_)
      return;
    out.push_back(p);
    started_ = true;
  }
  void finish(std::vector<Kept>& out) {
    if (has_last_ && (out.empty() || out.back().index != last_.index)) out.push_back(last_);
    has_last_ = started_ = false;
  }

 private:
  double tolerance_;
  bool has_last_ = false, started_ = false;
  Kept last_{};
};

void push_piece(std::vector<Kept>& kept, std::vector<PixelLine>& out) {
  if (kept.empty()) return;
  PixelLine line;
  for (const Kept& k : kept) {
    line.px.push_back(k.px);
    line.py.push_back(k.py);
    line.index.push_back(k.index);
  }
  out.push_back(std::move(line));
  kept.clear();
}

/// The line in pixels, reduced as it is read (nothing the size of the data is allocated):
/// by column when its finite x never decrease, else by a quarter pixel's distance.
std::vector<PixelLine> project(const Frame& f, const std::vector<double>& xs,
                               const std::vector<double>& ys) {
  const size_t n = std::min(xs.size(), ys.size());
  bool monotonic = true;
  double prev = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n && monotonic; ++i)
    if (std::isfinite(xs[i]) && std::isfinite(ys[i])) {
      monotonic = xs[i] >= prev;
      prev = xs[i];
    }
  std::vector<PixelLine> out;
  std::vector<Kept> kept;
  ColumnReducer by_column;
  DistanceReducer by_distance(0.25);
  const auto end_piece = [&] {
    monotonic ? by_column.finish(kept) : by_distance.finish(kept);
    push_piece(kept, out);
  };
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(xs[i]) || !std::isfinite(ys[i])) {
      end_piece();
      continue;
    }
    const Kept p{i, f.to_px(xs[i]), f.to_py(ys[i])};
    monotonic ? by_column.add(p, kept) : by_distance.add(p, kept);
  }
  end_piece();
  return out;
}

/// The colour map (value 0..1 to colour): Google's Turbo, sampled at 9 points.
std::string map_colour(double t) {
  static constexpr std::array<std::array<double, 3>, 9> stops = {{{48, 18, 59},
                                                                  {70, 107, 227},
                                                                  {40, 187, 236},
                                                                  {50, 241, 153},
                                                                  {164, 252, 60},
                                                                  {237, 208, 58},
                                                                  {250, 130, 36},
                                                                  {218, 56, 8},
                                                                  {122, 4, 3}}};
  t = std::clamp(t, 0.0, 1.0) * (stops.size() - 1);
  const size_t k = std::min(static_cast<size_t>(t), stops.size() - 2);
  const double w = t - static_cast<double>(k);
  std::array<int, 3> rgb{};
  for (size_t c = 0; c < 3; ++c)
    rgb[c] = static_cast<int>(std::lround(stops[k][c] * (1 - w) + stops[k + 1][c] * w));
  return fmt::format("#{:02x}{:02x}{:02x}", rgb[0], rgb[1], rgb[2]);
}

int colour_level(double v, const Range& r) {
  if (!(r.span() > 0.0)) return kColourLevels / 2;
  const int k = static_cast<int>((v - r.lo) / r.span() * kColourLevels);
  return std::clamp(k, 0, kColourLevels - 1);
}

std::string level_colour(int k) {
  return map_colour((k + 0.5) / kColourLevels);
}

/// Series i's colour: its own, or the palette's i-th.
std::string series_colour(const PlotSpec& spec, size_t i) {
  const std::string& own = spec.series[i].colour;
  return own.empty() ? std::string(palette_colour(i)) : own;
}

struct LegendEntry {
  std::string colour;
  std::string name;
  enum class Mark { line, dashed, circle, square } mark = Mark::line;
};

struct Legend {
  std::vector<LegendEntry> entries;
  double width = 0, height = 0;
  double x = 0, y = 0;
};

Legend make_legend(const PlotSpec& spec) {
  Legend g;
  size_t colour = 0;
  bool ends = false;
  for (size_t i = 0; i < spec.series.size(); ++i) {
    const PlotSeries& s = spec.series[i];
    g.entries.push_back({series_colour(spec, i), s.name, LegendEntry::Mark::line});
    ++colour;
    ends = ends || s.mark_ends;
  }
  for (const PlotLevel& l : spec.levels)
    g.entries.push_back({std::string(palette_colour(colour++)), l.name, LegendEntry::Mark::dashed});
  for (const PlotColoured& c : spec.coloured)
    g.entries.push_back({level_colour(kColourLevels - 1), c.name, LegendEntry::Mark::line});
  if (ends) {
    g.entries.push_back({"#000000", "start", LegendEntry::Mark::circle});
    g.entries.push_back({"#000000", "end", LegendEntry::Mark::square});
  }
  double widest = 0.0;
  for (const LegendEntry& e : g.entries)
    widest = std::max(widest, text_width(e.name));
  g.width = 40.0 + widest;
  g.height = 8.0 + 18.0 * static_cast<double>(g.entries.size());
  return g;
}

/// Where the legend goes: the corner (or the middle of a side) of the plot area whose box covers
/// the fewest points (levels count as covering); `inside` false when each covers some.
struct Placement {
  bool inside = true;
  double x = 0, y = 0;
};

/// Whether the segment (x0, y0)-(x1, y1) meets the box [bx0, bx1] x [by0, by1] (Liang-Barsky
/// clipping).
bool segment_hits(double x0, double y0, double x1, double y1, double bx0, double by0, double bx1,
                  double by1) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = x1 - x0, dy = y1 - y0;
  const std::array<double, 4> p = {-dx, dx, -dy, dy};
  const std::array<double, 4> q = {x0 - bx0, bx1 - x0, y0 - by0, by1 - y0};
  for (size_t i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

/// How much of the drawing a box at (x, y) would cover: segments (and lone points) that meet it,
/// a level line through it counting as many.
size_t covered(const std::vector<std::vector<PixelLine>>& lines,
               const std::vector<double>& level_py, double x, double y, double w, double h) {
  size_t n = 0;
  const double m = 4.0;  // a line's half width and some air
  const double bx0 = x - m, by0 = y - m, bx1 = x + w + m, by1 = y + h + m;
  for (const auto& pieces : lines)
    for (const PixelLine& p : pieces) {
      if (p.px.size() == 1)
        n += segment_hits(p.px[0], p.py[0], p.px[0], p.py[0], bx0, by0, bx1, by1);
      for (size_t i = 1; i < p.px.size(); ++i)
        n += segment_hits(p.px[i - 1], p.py[i - 1], p.px[i], p.py[i], bx0, by0, bx1, by1);
    }
  for (const double py : level_py)
    n += (py > by0 && py < by1) ? 1000 : 0;
  return n;
}

Placement place_legend(const Frame& f, const Legend& g,
                       const std::vector<std::vector<PixelLine>>& lines,
                       const std::vector<double>& level_py) {
  const double inset = 8.0;
  const double xl = f.left + inset, xr = f.left + f.width - inset - g.width;
  const double yt = f.top + inset, yb = f.top + f.height - inset - g.height;
  const double xm = (xl + xr) / 2, ym = (yt + yb) / 2;
  // The corners first (on a tie the first wins), then the middles of the sides.
  const std::array<std::array<double, 2>, 8> corners = {
      {{xr, yt}, {xl, yt}, {xr, yb}, {xl, yb}, {xr, ym}, {xl, ym}, {xm, yt}, {xm, yb}}};
  Placement best{false, 0, 0};
  size_t fewest = std::numeric_limits<size_t>::max();
  if (g.width > f.width - 2 * inset || g.height > f.height - 2 * inset) return best;
  for (const auto& c : corners) {
    const size_t n = covered(lines, level_py, c[0], c[1], g.width, g.height);
    if (n < fewest) {
      fewest = n;
      best = Placement{true, c[0], c[1]};
    }
  }
  if (fewest > 0) best.inside = false;
  return best;
}

void write_header(fmt::memory_buffer& out, const PlotSpec& spec) {
  fmt::format_to(std::back_inserter(out),
                 "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                 "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0}\" "
                 "height=\"{1}\" viewBox=\"0 0 {0} {1}\" font-family=\"{2}\" font-size=\"{3}\">\n",
                 spec.width_px, spec.height_px, kFont, kFontPx);
  if (!spec.title.empty())
    fmt::format_to(std::back_inserter(out), "<title>{}</title>\n", xml_escape(spec.title));
  fmt::format_to(std::back_inserter(out), "<rect width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n",
                 spec.width_px, spec.height_px);
}

void write_text(fmt::memory_buffer& out, double x, double y, std::string_view anchor,
                std::string_view text, std::string_view extra = {}) {
  fmt::format_to(std::back_inserter(out),
                 "<text x=\"{}\" y=\"{}\" text-anchor=\"{}\"{}>{}</text>\n", px(x), px(y), anchor,
                 extra, xml_escape(text));
}

void write_axes(fmt::memory_buffer& out, const PlotSpec& spec, const Frame& f) {
  auto o = std::back_inserter(out);
  const double bottom = f.top + f.height, right = f.left + f.width;
  fmt::format_to(o, "<g stroke=\"{}\" stroke-width=\"1\">\n", kGridGrey);
  for (const double t : f.x.ticks)
    fmt::format_to(o, "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\"/>\n", px(f.to_px(t)),
                   px(f.top), px(bottom));
  for (const double t : f.y.ticks)
    fmt::format_to(o, "<line x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\"/>\n", px(f.to_py(t)),
                   px(f.left), px(right));
  fmt::format_to(o, "</g>\n<g stroke=\"{}\" stroke-width=\"1\">\n", kAxisGrey);
  for (const double t : f.x.ticks)
    fmt::format_to(o, "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\"/>\n", px(f.to_px(t)),
                   px(bottom), px(bottom + 5));
  for (const double t : f.y.ticks)
    fmt::format_to(o, "<line x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\"/>\n", px(f.to_py(t)),
                   px(f.left - 5), px(f.left));
  fmt::format_to(o, "</g>\n<g fill=\"#222222\">\n");
  for (size_t i = 0; i < f.x.ticks.size(); ++i)
    write_text(out, f.to_px(f.x.ticks[i]), bottom + 18, "middle", f.x.labels[i]);
  for (size_t i = 0; i < f.y.ticks.size(); ++i)
    write_text(out, f.left - 8, f.to_py(f.y.ticks[i]) + 4, "end", f.y.labels[i]);
  if (!spec.xlabel.empty())
    write_text(out, f.left + f.width / 2, bottom + 38, "middle", spec.xlabel);
  if (!spec.ylabel.empty()) {
    const double cx = 14, cy = f.top + f.height / 2;
    write_text(out, cx, cy, "middle", spec.ylabel,
               fmt::format(" transform=\"rotate(-90 {} {})\"", px(cx), px(cy)));
  }
  if (!spec.title.empty()) {  // 15 px bold, smaller (down to 9 px) for a long title to fit
    const double fit = (spec.width_px - 16.0) / (text_width(spec.title) * 15.0 / kFontPx * 1.08);
    const double size = std::clamp(std::floor(15.0 * std::min(1.0, fit)), 9.0, 15.0);
    write_text(out, spec.width_px / 2.0, 24, "middle", spec.title,
               fmt::format(" font-size=\"{}\" font-weight=\"bold\"", size));
  }
  fmt::format_to(o, "</g>\n");
}

void write_points(fmt::memory_buffer& out, const PixelLine& p, size_t begin, size_t end) {
  auto o = std::back_inserter(out);
  for (size_t i = begin; i < end; ++i) {
    if (i > begin) out.push_back(' ');
    fmt::format_to(o, "{},{}", px(p.px[i]), px(p.py[i]));
  }
}

void write_line(fmt::memory_buffer& out, const PixelLine& p, std::string_view colour,
                std::string_view cls, size_t begin, size_t end) {
  if (end - begin < 1) return;
  fmt::format_to(std::back_inserter(out),
                 "<polyline class=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" "
                 "stroke-linejoin=\"round\" stroke-linecap=\"round\" points=\"",
                 cls, colour, kLinePx);
  write_points(out, p, begin, end);
  if (end - begin == 1) {  // one point alone: a dot
    out.push_back(' ');
    write_points(out, p, begin, end);
  }
  fmt::format_to(std::back_inserter(out), "\"/>\n");
}

/// The colour-mapped line: each segment in the colour of the largest value it spans (so a
/// spike between kept points keeps its colour); runs of one colour are one polyline.
void write_coloured(fmt::memory_buffer& out, const std::vector<PixelLine>& pieces,
                    const std::vector<double>& value, const Range& r) {
  for (const PixelLine& p : pieces) {
    if (p.px.size() < 2) {
      if (!p.px.empty())
        write_line(out, p, level_colour(colour_level(value[p.index[0]], r)), "mapped", 0, 1);
      continue;
    }
    const auto segment_level = [&](size_t k) {
      double most = -std::numeric_limits<double>::infinity();
      for (size_t i = p.index[k] + 1; i <= p.index[k + 1]; ++i)
        if (std::isfinite(value[i])) most = std::max(most, value[i]);
      return colour_level(std::isfinite(most) ? most : value[p.index[k + 1]], r);
    };
    size_t begin = 0;
    int level = segment_level(0);
    for (size_t k = 1; k + 1 <= p.px.size(); ++k) {
      const int next = k + 1 < p.px.size() ? segment_level(k) : -1;
      if (next == level) continue;
      write_line(out, p, level_colour(level), "mapped", begin, k + 1);
      begin = k;
      level = next;
    }
  }
}

void write_marks(fmt::memory_buffer& out, const std::vector<PixelLine>& pieces,
                 std::string_view colour) {
  if (pieces.empty()) return;
  const PixelLine& first = pieces.front();
  const PixelLine& last = pieces.back();
  const double sx = first.px.front(), sy = first.py.front();
  const double ex = last.px.back(), ey = last.py.back();
  fmt::format_to(std::back_inserter(out),
                 "<circle cx=\"{}\" cy=\"{}\" r=\"5\" fill=\"{}\" stroke=\"#000000\" "
                 "stroke-width=\"1.5\"/>\n"
                 "<rect x=\"{}\" y=\"{}\" width=\"9\" height=\"9\" fill=\"{}\" stroke=\"#000000\" "
                 "stroke-width=\"1.5\"/>\n",
                 px(sx), px(sy), colour, px(ex - 4.5), px(ey - 4.5), colour);
}

void write_legend(fmt::memory_buffer& out, const Legend& g) {
  auto o = std::back_inserter(out);
  fmt::format_to(o,
                 "<g class=\"legend\">\n<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" "
                 "fill=\"#ffffff\" fill-opacity=\"0.9\" stroke=\"{}\" stroke-width=\"1\"/>\n",
                 px(g.x), px(g.y), px(g.width), px(g.height), kAxisGrey);
  for (size_t i = 0; i < g.entries.size(); ++i) {
    const LegendEntry& e = g.entries[i];
    const double y = g.y + 4.0 + 18.0 * static_cast<double>(i) + 9.0;
    const double x = g.x + 6.0;
    using Mark = LegendEntry::Mark;
    if (e.mark == Mark::circle)
      fmt::format_to(o,
                     "<circle cx=\"{}\" cy=\"{}\" r=\"5\" fill=\"#ffffff\" stroke=\"{}\" "
                     "stroke-width=\"1.5\"/>\n",
                     px(x + 11), px(y), e.colour);
    else if (e.mark == Mark::square)
      fmt::format_to(o,
                     "<rect x=\"{}\" y=\"{}\" width=\"9\" height=\"9\" fill=\"#ffffff\" "
                     "stroke=\"{}\" stroke-width=\"1.5\"/>\n",
                     px(x + 6.5), px(y - 4.5), e.colour);
    else
      fmt::format_to(o,
                     "<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"{3}\" "
                     "stroke-width=\"{4}\"{5}/>\n",
                     px(x), px(x + 22), px(y), e.colour, kLinePx,
                     e.mark == Mark::dashed ? " stroke-dasharray=\"6 4\"" : "");
    write_text(out, x + 28, y + 4, "start", e.name);
  }
  fmt::format_to(o, "</g>\n");
}

constexpr double kBarPx = 14.0;

double colour_bar_width(const Range& r, double height, const std::string& label) {
  const Axis a = fit_axis(widened(r), height, false);
  return 16.0 + kBarPx + 6.0 + a.label_width + (label.empty() ? 8.0 : 24.0);
}

void write_colour_bar(fmt::memory_buffer& out, const Frame& f, double x, const Range& value,
                      const std::string& label) {
  auto o = std::back_inserter(out);
  const Range r = widened(value);
  const Axis a = fit_axis(r, f.height, false);
  fmt::format_to(o, "<g class=\"colour-bar\">\n");
  const double h = f.height / kColourLevels;
  for (int k = 0; k < kColourLevels; ++k)
    fmt::format_to(o, "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>\n", px(x),
                   px(f.top + f.height - (k + 1) * h), px(kBarPx), px(h + 0.4), level_colour(k));
  fmt::format_to(o,
                 "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" "
                 "stroke=\"{}\" stroke-width=\"1\"/>\n",
                 px(x), px(f.top), px(kBarPx), px(f.height), kAxisGrey);
  for (size_t i = 0; i < a.ticks.size(); ++i) {
    const double y = f.top + (r.hi - a.ticks[i]) / r.span() * f.height;
    fmt::format_to(o, "<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"{3}\"/>\n",
                   px(x + kBarPx), px(x + kBarPx + 4), px(y), kAxisGrey);
    write_text(out, x + kBarPx + 6, y + 4, "start", a.labels[i]);
  }
  if (!label.empty()) {
    const double cx = x + kBarPx + 6 + a.label_width + 16, cy = f.top + f.height / 2;
    write_text(out, cx, cy, "middle", label,
               fmt::format(" transform=\"rotate(-90 {} {})\"", px(cx), px(cy)));
  }
  fmt::format_to(o, "</g>\n");
}

struct Drawn {
  std::vector<std::vector<PixelLine>> series;
  std::vector<PixelLine> coloured;
  std::vector<double> level_py;
};

Drawn project_all(const PlotSpec& spec, const Frame& f) {
  Drawn d;
  for (const PlotSeries& s : spec.series)
    d.series.push_back(project(f, s.x, s.y));
  if (!spec.coloured.empty()) d.coloured = project(f, spec.coloured[0].x, spec.coloured[0].y);
  for (const PlotLevel& l : spec.levels)
    d.level_py.push_back(f.to_py(l.y));
  return d;
}

void write_data(fmt::memory_buffer& out, const PlotSpec& spec, const Frame& f, const Drawn& d,
                const Bounds& b) {
  fmt::format_to(std::back_inserter(out),
                 "<clipPath id=\"plot-clip\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/>"
                 "</clipPath>\n<g clip-path=\"url(#plot-clip)\">\n",
                 px(f.left - 6), px(f.top - 6), px(f.width + 12), px(f.height + 12));
  size_t colour = spec.series.size();
  for (size_t i = 0; i < spec.levels.size(); ++i)
    fmt::format_to(
        std::back_inserter(out),
        "<line class=\"series\" x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"{3}\" "
        "stroke-width=\"{4}\" stroke-dasharray=\"6 4\"/>\n",
        px(f.left), px(f.left + f.width), px(d.level_py[i]), palette_colour(colour++), kLinePx);
  for (size_t i = 0; i < spec.series.size(); ++i)
    for (const PixelLine& p : d.series[i])
      write_line(out, p, series_colour(spec, i), "series", 0, p.px.size());
  if (!spec.coloured.empty()) write_coloured(out, d.coloured, spec.coloured[0].value, b.value);
  for (size_t i = 0; i < spec.series.size(); ++i)
    if (spec.series[i].mark_ends) write_marks(out, d.series[i], series_colour(spec, i));
  fmt::format_to(std::back_inserter(out), "</g>\n");
}

}  // namespace

std::string_view palette_colour(size_t i) {
  return kPalette[i % kPalette.size()];
}

double nice_step(double span, int max_intervals) {
  if (!(span > 0.0) || !std::isfinite(span) || max_intervals < 1) return 1.0;
  const double raw = span / max_intervals;
  double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (int guard = 0; guard < 3; ++guard) {
    for (const double m : {1.0, 2.0, 5.0})
      if (m * magnitude >= raw * (1 - 1e-12)) return m * magnitude;
    magnitude *= 10.0;
  }
  return 10.0 * magnitude;
}

std::vector<double> tick_values(double lo, double hi, double step) {
  std::vector<double> out;
  if (!(step > 0.0) || !(hi >= lo)) return out;
  const double first = std::ceil(lo / step - 1e-6), last = std::floor(hi / step + 1e-6);
  for (double k = first; k <= last && out.size() < 1000; k += 1.0) {
    const double v = k * step;
    out.push_back(v == 0.0 ? 0.0 : v);
  }
  return out;
}

std::string format_tick(double v, double step) {
  if (v == 0.0 || std::abs(v) < step * 1e-6) return "0";
  const double a = std::abs(v);
  if (a >= 1e7 || step < 1e-5) {
    const int digits = std::max(0, static_cast<int>(std::floor(std::log10(a) + 1e-9)) -
                                       static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    return fmt::format("{:.{}e}", v, std::min(digits, 15));
  }
  const int decimals = std::clamp(-static_cast<int>(std::floor(std::log10(step) + 1e-9)), 0, 15);
  return fmt::format("{:.{}f}", v, decimals);
}

namespace {

/// The indices `reducer` keeps of the points (px, py).
template <class Reducer>
std::vector<size_t> reduce(std::span<const double> px, std::span<const double> py,
                           Reducer reducer) {
  std::vector<Kept> kept;
  for (size_t i = 0; i < std::min(px.size(), py.size()); ++i)
    reducer.add(Kept{i, px[i], py[i]}, kept);
  reducer.finish(kept);
  std::vector<size_t> out;
  for (const Kept& k : kept)
    out.push_back(k.index);
  return out;
}

}  // namespace

std::vector<size_t> reduce_by_column(std::span<const double> px, std::span<const double> py) {
  return reduce(px, py, ColumnReducer());
}

std::vector<size_t> reduce_by_distance(std::span<const double> px, std::span<const double> py,
                                       double tolerance_px) {
  return reduce(px, py, DistanceReducer(tolerance_px));
}

void write_text_file(const std::string& path, std::string_view text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr)
    throw WriteError(fmt::format("cannot write {}: {}", path, std::strerror(errno)));
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int saved = errno;
  if (std::fclose(f) != 0 || !written)
    throw WriteError(
        fmt::format("cannot write {}: {}", path, std::strerror(written ? errno : saved)));
}

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') break;
        out += c;
    }
  }
  return out;
}

std::string render_svg(const PlotSpec& spec) {
  const Bounds b = data_bounds(spec);
  Legend g = make_legend(spec);
  double bar = 0.0;
  if (!spec.coloured.empty()) {
    const double top = spec.title.empty() ? 16.0 : 40.0;
    const double bottom = spec.xlabel.empty() ? 30.0 : 50.0;
    bar = colour_bar_width(b.value, spec.height_px - top - bottom, spec.coloured[0].value_label);
  }
  Frame f = make_frame(spec, b, bar);
  Drawn d = project_all(spec, f);
  std::vector<std::vector<PixelLine>> drawn = d.series;
  drawn.push_back(d.coloured);
  Placement at = place_legend(f, g, drawn, d.level_py);
  if (!at.inside) {  // every corner covers data: the legend goes to the right of the plot
    f = make_frame(spec, b, bar + g.width + 16.0);
    d = project_all(spec, f);
    at = Placement{false, f.left + f.width + 12.0, f.top};
  }
  g.x = at.x;
  g.y = at.y;
  fmt::memory_buffer out;
  write_header(out, spec);
  write_axes(out, spec, f);
  write_data(out, spec, f, d, b);
  fmt::format_to(std::back_inserter(out),
                 "<rect class=\"plot-area\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" "
                 "fill=\"none\" stroke=\"{}\" stroke-width=\"1\"/>\n",
                 px(f.left), px(f.top), px(f.width), px(f.height), kAxisGrey);
  if (!g.entries.empty()) write_legend(out, g);
  if (!spec.coloured.empty())
    write_colour_bar(out, f, spec.width_px - bar + 16.0, b.value, spec.coloured[0].value_label);
  fmt::format_to(std::back_inserter(out), "</svg>\n");
  return fmt::to_string(out);
}

}  // namespace rotkit::io
