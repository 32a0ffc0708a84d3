// io: the SVG plot writer (io/svg_plot.hpp): its tick algorithm, point reduction, escaping and
// determinism, and the parts of the SVG that checks read (plot area, series colours, legend).
#include <cmath>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "io/svg_plot.hpp"
#include "support/output_rows.hpp"

using namespace rotkit::io;

using rotkit::testing::count_of;

namespace {

/// A number attribute of the first element that `element` starts (its last tag, when it names
/// several: "<g class=\"legend\">\n<rect" is the legend's box).
double attribute(const std::string& svg, const std::string& element, const std::string& name) {
  const size_t found = svg.find(element);
  REQUIRE(found != std::string::npos);
  const size_t at = found + element.rfind('<');  // the last element of the marker
  const size_t end = svg.find('>', at);
  const std::string tag = svg.substr(at, end - at);
  std::smatch m;
  REQUIRE(std::regex_search(tag, m, std::regex(" " + name + "=\"([-0-9.]+)\"")));
  return std::stod(m[1]);
}

PlotSpec sine_spec(size_t n) {
  PlotSpec spec;
  spec.title = "sine";
  spec.xlabel = "t [s]";
  spec.ylabel = "y [m]";
  PlotSeries s;
  s.name = "y";
  for (size_t i = 0; i < n; ++i) {
    s.x.push_back(static_cast<double>(i) / static_cast<double>(n));
    s.y.push_back(std::sin(6.0 * static_cast<double>(i) / static_cast<double>(n)));
  }
  spec.series.push_back(s);
  return spec;
}

}  // namespace

TEST_CASE("svg: nice_step is the smallest 1-2-5 step within the interval count", "[svg]") {
  CHECK(nice_step(10.0, 5) == 2.0);
  CHECK(nice_step(10.0, 10) == 1.0);
  CHECK(nice_step(10.0, 4) == 5.0);
  CHECK(nice_step(10.0, 2) == 5.0);
  CHECK(nice_step(10.0, 1) == 10.0);
  CHECK(nice_step(0.037, 5) == Approx(0.01).epsilon(1e-15));
  CHECK(nice_step(3.2e9, 8) == Approx(5e8).epsilon(1e-15));
  CHECK(nice_step(7.0, 7) == 1.0);  // exactly 7 intervals of 1 fit
  // Every step is 1, 2 or 5 times a power of ten, and no more than max intervals result.
  for (double span : {0.0013, 0.7, 3.0, 17.0, 99.0, 123456.0}) {
    for (int n = 2; n < 12; ++n) {
      const double step = nice_step(span, n);
      const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
      CHECK((std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
             std::abs(mantissa - 5) < 1e-9));
      CHECK(span / step <= n * (1 + 1e-9));
    }
  }
}

TEST_CASE("svg: ticks are the multiples of the step inside the range, computed as k * step",
          "[svg]") {
  CHECK(tick_values(-0.05, 0.35, 0.1) == std::vector<double>{0.0, 0.1, 0.2, 0.30000000000000004});
  CHECK(tick_values(0.0, 1.0, 0.5) == std::vector<double>{0.0, 0.5, 1.0});
  const std::vector<double> t = tick_values(-1.0, 1.0, 0.5);
  CHECK(t == std::vector<double>{-1.0, -0.5, 0.0, 0.5, 1.0});
  CHECK_FALSE(std::signbit(t[2]));  // 0, not -0
  CHECK(tick_values(1.0, 0.0, 0.5).empty());
}

TEST_CASE("svg: tick labels have the step's decimals, scientific beyond 1e7", "[svg]") {
  CHECK(format_tick(0.30000000000000004, 0.1) == "0.3");
  CHECK(format_tick(-0.5, 0.5) == "-0.5");
  CHECK(format_tick(150.0, 50.0) == "150");
  CHECK(format_tick(0.025, 0.005) == "0.025");
  CHECK(format_tick(1e-17, 0.1) == "0");  // a tick near 0 is 0
  CHECK(format_tick(-0.0, 1.0) == "0");
  CHECK(format_tick(3e9, 5e8) == "3.0e+09");
  CHECK(format_tick(2e-6, 1e-6) == "2e-06");
}

TEST_CASE("svg: min/max per pixel column keeps each column's extrema in order", "[svg]") {
  // Column 0 holds 0.1..0.9 with the lowest y at index 3 and the highest at index 1.
  const std::vector<double> px = {0.1, 0.2, 0.3, 0.4, 0.9, 1.5, 2.2, 2.3};
  const std::vector<double> py = {5.0, 9.0, 4.0, 1.0, 6.0, 3.0, 7.0, 7.5};
  CHECK(reduce_by_column(px, py) == std::vector<size_t>{0, 1, 3, 4, 5, 6, 7});
  // A spike of one sample among a million stays.
  std::vector<double> x(1000000), y(1000000, 0.0);
  for (size_t i = 0; i < x.size(); ++i)
    x[i] = static_cast<double>(i) * 700.0 / static_cast<double>(x.size());
  y[654321] = -50.0;
  y[123456] = 80.0;
  const std::vector<size_t> keep = reduce_by_column(x, y);
  CHECK(keep.size() <= 4 * 700);
  CHECK(std::find(keep.begin(), keep.end(), 654321) != keep.end());
  CHECK(std::find(keep.begin(), keep.end(), 123456) != keep.end());
  CHECK(keep.front() == 0);
  CHECK(keep.back() == x.size() - 1);
  CHECK(std::is_sorted(keep.begin(), keep.end()));
}

TEST_CASE("svg: reduction by distance drops only points within the tolerance", "[svg]") {
  const std::vector<double> px = {0.0, 0.1, 0.2, 1.0, 1.05, 1.1, 5.0};
  const std::vector<double> py = {0.0, 0.1, 0.0, 1.0, 1.0, 1.0, 0.0};
  CHECK(reduce_by_distance(px, py, 0.25) == std::vector<size_t>{0, 3, 6});
  CHECK(reduce_by_distance(px, py, 0.0).size() == px.size());
}

TEST_CASE("svg: labels are escaped and control characters dropped", "[svg]") {
  CHECK(xml_escape("a<b & \"c\" 'd'>") == "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
  CHECK(xml_escape(std::string("x\x01y\x1f\tz", 7)) == "xy\tz");
  PlotSpec spec = sine_spec(10);
  spec.title = "</text><script>alert(1)</script>";
  spec.series[0].name = "a&b";
  const std::string svg = render_svg(spec);
  CHECK(svg.find("<script>") == std::string::npos);
  CHECK(svg.find("&lt;/text&gt;&lt;script&gt;") != std::string::npos);
  CHECK(svg.find(">a&amp;b</text>") != std::string::npos);
}

TEST_CASE("svg: the same spec gives the same bytes; a long series is reduced", "[svg]") {
  const PlotSpec spec = sine_spec(200000);
  const std::string a = render_svg(spec);
  CHECK(a == render_svg(spec));
  CHECK(a.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg "));
  CHECK(a.ends_with("</svg>\n"));
  CHECK(a.size() < 120000);  // 200k points, at most 4 per pixel column of ~740
  CHECK(count_of(a, "class=\"series\"") == 1);
  CHECK(count_of(a, "class=\"plot-area\"") == 1);
  CHECK(a.find("stroke=\"#1f77b4\"") != std::string::npos);
  CHECK(a.find(">sine</text>") != std::string::npos);
  CHECK(a.find(">t [s]</text>") != std::string::npos);
}

TEST_CASE("svg: series take distinct saturated palette colours, levels are dashed", "[svg]") {
  PlotSpec spec = sine_spec(50);
  spec.series.push_back(spec.series[0]);
  for (double& y : spec.series[1].y)
    y = -y;
  spec.levels = {{"mean", 0.1}, {"RMSE", 0.7}};
  const std::string svg = render_svg(spec);
  CHECK(count_of(svg, "class=\"series\"") == 4);
  for (size_t i = 0; i < 4; ++i)
    CHECK(svg.find(std::string("stroke=\"") + std::string(palette_colour(i)) + "\"") !=
          std::string::npos);
  CHECK(count_of(svg, "stroke-dasharray") == 4);  // two levels, two legend samples
  for (size_t i = 0; i < 9; ++i)
    for (size_t j = i + 1; j < 9; ++j)
      CHECK(palette_colour(i) != palette_colour(j));
}

TEST_CASE("svg: the legend avoids the data where it can", "[svg]") {
  // A line along the top and one crossing the upper half: the legend goes to a bottom corner.
  PlotSpec spec;
  PlotSeries s;
  s.name = "top";
  s.x = {0.0, 100.0};
  s.y = {10.0, 10.0};
  spec.series.push_back(s);
  PlotSeries cross;
  cross.name = "cross";
  cross.x = {0.0, 100.0};
  cross.y = {6.0, 9.0};
  spec.series.push_back(cross);
  PlotSeries low;  // pins the bottom of the range
  low.name = "low";
  low.x = {50.0};
  low.y = {0.0};
  spec.series.push_back(low);
  const std::string svg = render_svg(spec);
  const double top = attribute(svg, "<rect class=\"plot-area\"", "y");
  const double height = attribute(svg, "<rect class=\"plot-area\"", "height");
  const double legend_y = attribute(svg, "<g class=\"legend\">\n<rect", "y");
  CHECK(legend_y > top + height / 2);
  CHECK(legend_y < top + height);
  // Data everywhere: the legend goes outside, right of the plot area.
  PlotSpec full;
  PlotSeries zig;
  zig.name = "zigzag";
  for (int i = 0; i <= 400; ++i) {
    zig.x.push_back(i);
    zig.y.push_back(i % 2);
  }
  full.series.push_back(zig);
  const std::string svg2 = render_svg(full);
  const double left = attribute(svg2, "<rect class=\"plot-area\"", "x");
  const double width = attribute(svg2, "<rect class=\"plot-area\"", "width");
  CHECK(attribute(svg2, "<g class=\"legend\">\n<rect", "x") > left + width);
}

TEST_CASE("svg: equal aspect gives both axes one scale", "[svg]") {
  PlotSpec spec;
  spec.equal_aspect = true;
  PlotSeries s;
  s.name = "ellipse";
  s.mark_ends = true;
  for (int i = 0; i < 100; ++i) {
    s.x.push_back(4.0 * std::cos(i * 0.06));
    s.y.push_back(1.0 * std::sin(i * 0.06));
  }
  spec.series.push_back(s);
  const std::string svg = render_svg(spec);
  // Pixels per unit along x and y, from two grid lines of each axis.
  std::smatch m;
  std::vector<double> xs, ys;
  const std::regex vertical("<line x1=\"([-0-9.]+)\" y1=\"[-0-9.]+\" x2=\"\\1\"");
  const std::regex horizontal("<line x1=\"[-0-9.]+\" y1=\"([-0-9.]+)\" x2=\"[-0-9.]+\" y2=\"\\1\"");
  const std::string grid = svg.substr(0, svg.find("</g>"));  // the grid group comes first
  for (auto it = std::sregex_iterator(grid.begin(), grid.end(), vertical);
       it != std::sregex_iterator(); ++it)
    xs.push_back(std::stod((*it)[1]));
  for (auto it = std::sregex_iterator(grid.begin(), grid.end(), horizontal);
       it != std::sregex_iterator(); ++it)
    ys.push_back(std::stod((*it)[1]));
  REQUIRE(xs.size() >= 2);
  REQUIRE(ys.size() >= 2);
  // One tick step on both axes (asserted by the equal spacing in pixels).
  CHECK(xs[1] - xs[0] == Approx(std::abs(ys[1] - ys[0])).margin(0.15));
  CHECK(count_of(svg, "<circle") == 2);  // the start, and the legend's sample
}

TEST_CASE("svg: a colour-mapped line spans the colour map, with its colour bar", "[svg]") {
  PlotSpec spec;
  spec.equal_aspect = true;
  PlotColoured c;
  c.name = "est";
  c.value_label = "APE [m]";
  for (int i = 0; i < 500; ++i) {
    c.x.push_back(std::cos(i * 0.01));
    c.y.push_back(std::sin(i * 0.01));
    c.value.push_back(i * 0.001);
  }
  spec.coloured.push_back(c);
  const std::string svg = render_svg(spec);
  CHECK(count_of(svg, "class=\"mapped\"") > 10);
  CHECK(count_of(svg, "class=\"colour-bar\"") == 1);
  CHECK(svg.find(">APE [m]</text>") != std::string::npos);
  CHECK(svg.find("stroke=\"#30123b\"") == std::string::npos);  // level 0 is the map's 1/128
}

TEST_CASE("svg: NaN breaks a line; a lone point is a dot", "[svg]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PlotSpec spec;
  PlotSeries s;
  s.name = "gappy";
  s.x = {0, 1, 2, 3, 4, 5};
  s.y = {0, 1, nan, 3, nan, 5};
  spec.series.push_back(s);
  const std::string svg = render_svg(spec);
  CHECK(count_of(svg, "class=\"series\"") == 3);
}
