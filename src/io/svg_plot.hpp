#pragma once
/// rotkit's own SVG plot writer: pure data in, SVG 1.1 text out (no scripts, no external fonts or
/// files). One plot: axes with 1-2-5 ticks and a grid (grey: axes and grid only), axis labels and
/// a title, series polylines (2 px, a fixed palette of saturated colours), horizontal levels
/// (dashed: mean, median, RMSE), start and end markers, one polyline coloured by a value with its
/// colour bar, an equal-aspect mode for trajectories, and a legend placed in the corner (or side)
/// of the plot area that covers the fewest points (outside, to the right, when every corner covers
/// some). Long series are reduced to what the pixels show: min/max per pixel column for a series
/// whose x never decreases, else points closer than a quarter pixel to the last one kept are
/// dropped. Deterministic: the same spec gives the same bytes (coordinates with one decimal, fmt).
///
/// Machine-readable parts, for checks: the plot area is the <rect class="plot-area">, and each
/// series, level and colour-mapped piece is an element of class "series" with its stroke colour.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rotkit::io {

/// One line of data: points (x[i], y[i]); a point with a NaN coordinate breaks the line.
struct PlotSeries {
  std::string name;  ///< the legend's text
  std::vector<double> x, y;
  bool mark_ends = false;  ///< a circle at the first point, a square at the last (trajectories)
  std::string colour;      ///< "#rrggbb"; empty: the palette's next colour
};

/// A horizontal dashed line across the plot at y (ape's mean, median, RMSE).
struct PlotLevel {
  std::string name;
  double y = 0.0;
};

/// One polyline coloured by value[i] on the colour map, with a colour bar named value_label.
struct PlotColoured {
  std::string name;
  std::vector<double> x, y, value;
  std::string value_label;
};

struct PlotSpec {
  std::string title, xlabel, ylabel;
  int width_px = 800;
  int height_px = 500;
  bool equal_aspect = false;  ///< one data unit is as long on both axes (trajectories)
  std::vector<PlotSeries> series;
  std::vector<PlotLevel> levels;
  std::vector<PlotColoured> coloured;  ///< at most one
};

/// The colour of series (then level) number i: a fixed cycle of saturated colours, "#rrggbb".
std::string_view palette_colour(size_t i);

/// Writes `text` to the file `path` (created or truncated). Throws WriteError "cannot write
/// PATH: <reason>".
void write_text_file(const std::string& path, std::string_view text);

/// The SVG of `spec`. Precondition: some series or coloured line has a finite point.
std::string render_svg(const PlotSpec& spec);

/// The 1-2-5 step (1, 2 or 5 times a power of ten) that divides `span` > 0 into at most
/// `max_intervals` intervals, the smallest such step.
double nice_step(double span, int max_intervals);

/// The multiples of `step` in [lo, hi] (within a millionth of a step), each computed as k * step
/// (no accumulated error; -0 is 0).
std::vector<double> tick_values(double lo, double hi, double step);

/// A tick label: `v` with as many decimals as `step` needs (fixed notation; scientific when |v|
/// or step is beyond 1e7 or under 1e-5), "0" for zero. Deterministic (fmt, no locale).
std::string format_tick(double v, double step);

/// The indices of points to keep of a line whose pixel x never decreases: in each pixel column
/// (floor(px)) the first, the lowest, the highest and the last point, in index order; so the
/// drawn shape is the same at this resolution. Precondition: px non-decreasing, same sizes.
std::vector<size_t> reduce_by_column(std::span<const double> px, std::span<const double> py);

/// The indices of points to keep of any line in pixel coordinates: the first and last, and each
/// point at least `tolerance_px` (in x or y) from the last one kept.
std::vector<size_t> reduce_by_distance(std::span<const double> px, std::span<const double> py,
                                       double tolerance_px);

/// `text` for XML character data or an attribute value: & < > " ' as entities, and control
/// characters other than tab and line feed (not allowed in XML 1.0) dropped.
std::string xml_escape(std::string_view text);

}  // namespace rotkit::io
