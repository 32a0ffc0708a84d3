// rotkit show: one rotation in every representation at once, aligned for a person to read, or
// as one JSON object for a script.
#include <algorithm>
#include <array>
#include <memory>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/literal.hpp"
#include "io/number.hpp"

namespace rotkit::cli {

namespace {

struct ShowOptions {
  std::string from = "quat";
  bool degrees = false;
  std::string format = "text";
  int precision = -1;
  bool quiet = false;
  bool strict = false;
  std::vector<std::string> values;
};

const char* const kShowExamples = R"(
Every line is labelled with the representation that --to takes to print it, and ends with the
names of its numbers. Quaternions appear in both orders and both conventions (Hamilton, JPL),
rotation vector and axis-angle in radians and degrees, the 24 Euler conventions in degrees.
Euler lines at gimbal lock say so (the third angle is then set to 0).

Examples:
  rotkit show euler:ZYX:deg=90,0,0
  rotkit show --from quat:xyzw 0 0 0.7071067811865476 0.7071067811865476
  rotkit show -p 4 rotvec=0,0,1.5707963267948966
  rotkit show --format json matrix=0,-1,0,1,0,0,0,0,1)";

/// One labelled line of the display.
struct ShowRow {
  std::string label;  ///< the representation's spelling (what --to takes)
  std::vector<double> values;
  std::vector<std::string> names;
  bool gimbal_lock = false;
};

std::vector<std::string> show_labels(bool with_translation) {
  std::vector<std::string> labels = {"quat",          "quat:xyzw",  "quat:jpl",
                                     "quat:jpl:wxyz", "matrix",     "rotvec",
                                     "rotvec:deg",    "axis-angle", "axis-angle:deg"};
  for (const auto& seq : all_euler_sequences())
    labels.push_back(fmt::format("euler:{}:deg", seq.name()));
  labels.push_back("mrp");
  if (with_translation) labels.push_back("pose");
  return labels;
}

std::vector<ShowRow> show_rows(const Pose& pose, bool with_translation) {
  std::vector<ShowRow> rows;
  for (const auto& label : show_labels(with_translation)) {
    const auto parsed = parse_representation(label);
    std::array<double, 16> out;
    const EncodeResult e = encode(*parsed.rep, pose, out.data());
    rows.push_back(ShowRow{label, std::vector<double>(out.begin(), out.begin() + e.count),
                           field_names(*parsed.rep), e.gimbal_lock});
  }
  return rows;
}

std::string number_text(double x, int precision) {
  fmt::memory_buffer b;
  io::append_number(b, x, precision);
  return fmt::to_string(b);
}

/// The text layout: label column, then the numbers in columns aligned on the decimal point (at
/// most four a line), then their names.
void write_text(const std::vector<ShowRow>& rows, int precision, io::OutputSink& out) {
  struct Line {
    std::string label;
    std::vector<std::string> numbers;
    std::string note;
  };
  std::vector<Line> lines;
  for (const auto& r : rows) {
    // A matrix on its three rows, a pose as translation then quaternion.
    std::vector<size_t> chunks = {r.values.size()};
    if (r.label == "matrix") chunks = {3, 3, 3};
    if (r.label == "pose") chunks = {3, 4};
    size_t start = 0;
    for (const size_t n : chunks) {
      Line l;
      l.label = start == 0 ? r.label : "";
      std::vector<std::string> names;
      for (size_t k = start; k < start + n; ++k) {
        l.numbers.push_back(number_text(r.values[k], precision));
        names.push_back(r.names[k]);
      }
      l.note = fmt::format("{}", fmt::join(names, " "));
      if (r.gimbal_lock && start == 0) l.note += "  (gimbal lock: third angle set to 0)";
      lines.push_back(std::move(l));
      start += n;
    }
  }
  size_t label_width = 0, columns = 0;
  for (const auto& l : lines) {
    label_width = std::max(label_width, l.label.size());
    columns = std::max(columns, l.numbers.size());
  }
  // Per column: the widest part before the decimal point and the widest from it on.
  std::vector<size_t> int_width(columns, 0), frac_width(columns, 0);
  const auto split = [](const std::string& s) { return std::min(s.find('.'), s.size()); };
  for (const auto& l : lines)
    for (size_t c = 0; c < l.numbers.size(); ++c) {
      const size_t p = split(l.numbers[c]);
      int_width[c] = std::max(int_width[c], p);
      frac_width[c] = std::max(frac_width[c], l.numbers[c].size() - p);
    }
  auto& b = out.buffer();
  for (const auto& l : lines) {
    fmt::format_to(std::back_inserter(b), "{:<{}}", l.label, label_width);
    for (size_t c = 0; c < columns; ++c) {
      const std::string s = c < l.numbers.size() ? l.numbers[c] : "";
      const size_t p = split(s);
      fmt::format_to(std::back_inserter(b), "  {:>{}}{:<{}}", s.substr(0, p), int_width[c],
                     s.substr(p), frac_width[c]);
    }
    fmt::format_to(std::back_inserter(b), "  {}\n", l.note);
    out.row_done();
  }
}

/// One JSON object: each label maps to its numbers, as `rotkit convert --to LABEL` prints them;
/// "gimbal_lock" lists the Euler labels at gimbal lock.
void write_json(const std::vector<ShowRow>& rows, int precision, io::OutputSink& out) {
  auto& b = out.buffer();
  b.push_back('{');
  std::vector<std::string> locked;
  for (size_t i = 0; i < rows.size(); ++i) {
    fmt::format_to(std::back_inserter(b), "{}\n  \"{}\": [", i == 0 ? "" : ",", rows[i].label);
    for (size_t k = 0; k < rows[i].values.size(); ++k) {
      if (k > 0) b.push_back(',');
      io::append_number(b, rows[i].values[k], precision);
    }
    b.push_back(']');
    if (rows[i].gimbal_lock) locked.push_back(fmt::format("\"{}\"", rows[i].label));
  }
  fmt::format_to(std::back_inserter(b), ",\n  \"gimbal_lock\": [{}]\n}}\n", fmt::join(locked, ","));
  out.row_done();
}

int run(const ShowOptions& o, Context& ctx) {
  ctx.diag.set_quiet(o.quiet);
  const Representation from = resolve_representation(o.from, o.degrees, "--from");
  std::string joined;
  for (const auto& v : o.values) {
    if (!joined.empty()) joined += ',';
    joined += v;
  }
  const RotationLiteral lit =
      parse_rotation_literal(joined, from, o.degrees, "ROT", ctx.diag, o.strict);
  const auto rows = show_rows(lit.pose, lit.rep.has_translation());
  if (o.format == "json")
    write_json(rows, o.precision, ctx.out);
  else
    write_text(rows, o.precision, ctx.out);
  return 0;
}

}  // namespace

Runner setup_show(CLI::App& app) {
  auto o = std::make_shared<ShowOptions>();
  app.add_option("-f,--from", o->from,
                 "Representation of ROT when it has no REP= prefix (see convert --help)")
      ->capture_default_str()
      ->type_name("REP");
  app.add_flag("-d,--degrees", o->degrees,
               "Angles of ROT in degrees (unless its representation says :rad)");
  app.add_option("-F,--format", o->format, "Output: text (aligned, for a person) or json")
      ->capture_default_str()
      ->type_name("FMT")
      ->check(CLI::IsMember({"text", "json"}));
  add_precision_option(app, o->precision);
  app.add_flag("-q,--quiet", o->quiet, "No warnings on stderr");
  app.add_flag("--strict", o->strict, "A quaternion or matrix that needs normalizing is an error");
  app.add_option("ROT", o->values,
                 "The rotation: REP=NUMBERS (e.g. euler:ZYX:deg=90,0,0), or numbers (commas or "
                 "spaces) read with --from")
      ->type_name("ROT")
      ->required();
  return finish_setup(app, kShowExamples, o, run);
}

}  // namespace rotkit::cli
