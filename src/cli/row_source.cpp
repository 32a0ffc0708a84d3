#include "cli/row_source.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/angle_unit.hpp"
#include "cli/columns.hpp"
#include "cli/fields.hpp"
#include "cli/parallel.hpp"
#include "cli/row_prefetch.hpp"
#include "cli/text.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"
#include "io/record_reader.hpp"

namespace rotkit::cli {

namespace {

// "1 number", "4 numbers", "16 or 12 numbers".
std::string numbers_phrase(const std::string& count) {
  return count + (count == "1" ? " number" : " numbers");
}
std::string numbers_phrase(size_t count) {
  return numbers_phrase(std::to_string(count));
}

// A warning of the core without its row's detail: the text of the summary of repeats.
const char* repeated_warning(DecodeStatus c) {
  switch (c) {
    case DecodeStatus::quat_normalized:
      return "quaternion norm is not 1 (normalized)";
    case DecodeStatus::matrix_projected:
      return "matrix is not orthonormal (projected to the nearest rotation)";
    case DecodeStatus::axis_normalized:
      return "axis length is not 1 (normalized)";
    case DecodeStatus::angle_beyond_turn:
      return "angle read in radians is more than a turn (degrees?)";
    default:
      return "invalid rotation";
  }
}

// The numbers of fields --from's rotation can take: a transform with automatic rows 16 or 12.
std::vector<int> rotation_counts(const Representation& from) {
  if (from.kind == RepKind::transform && from.transform_rows == TransformRows::automatic)
    return {16, 12};
  return {number_count(from)};
}

std::string label_of(const LayoutInput& in, size_t col) {
  if (in.json_objects && col < in.names.size()) return in.names[col];
  return std::to_string(col + 1);
}

std::string columns_hint(const RowSpec& spec, const LayoutInput& in, int count);

// The extra numbers' fields of the default rules.
void resolve_numbers(const RowSpec& spec, const LayoutInput& in, RowLayout& layout) {
  try {
    if (spec.number_columns.empty() && !spec.rotation)
      layout.number_cols = resolve_columns("", in.names, in.effective_count, {spec.number_count},
                                           spec.number_option);
    else
      layout.number_cols = resolve_columns(spec.number_columns, in.names, in.field_count,
                                           {spec.number_count}, spec.number_option);
  } catch (const ColumnError& e) {
    throw UsageError(e.what());
  }
  if (layout.number_cols.empty())
    throw io::ParseError(
        in.input, in.line, "",
        fmt::format("expected {}, got {}", numbers_phrase(spec.number_count), in.effective_count));
}

// The rotation's fields of the default rules, with the time (when any) and the numbers known.
void resolve_rotation(const RowSpec& spec, const LayoutInput& in, RowLayout& layout) {
  const std::vector<int> counts = rotation_counts(in.from);
  const bool has_time = layout.time_col != RowLayout::npos;
  if (spec.rotation_columns.empty() && has_time) {
    // Exactly the fields after the time.
    const size_t t = layout.time_col;
    const size_t after = in.effective_count > t + 1 ? in.effective_count - t - 1 : 0;
    if (std::find(counts.begin(), counts.end(), static_cast<int>(after)) == counts.end())
      throw io::ParseError(in.input, in.line, "",
                           fmt::format("expected a time and {} for {}, got {} fields{}",
                                       numbers_phrase(counts.back()), to_string(in.from),
                                       in.effective_count, columns_hint(spec, in, counts.back())));
    for (size_t i = t + 1; i < in.effective_count; ++i)
      layout.rotation_cols.push_back(i);
    return;
  }
  try {
    if (spec.rotation_columns.empty() && !layout.number_cols.empty()) {
      // The last fields that are not extra numbers.
      std::vector<size_t> free;
      for (size_t i = 0; i < in.effective_count; ++i)
        if (std::find(layout.number_cols.begin(), layout.number_cols.end(), i) ==
            layout.number_cols.end())
          free.push_back(i);
      for (int c : counts) {
        if (static_cast<size_t>(c) <= free.size()) {
          layout.rotation_cols.assign(free.end() - c, free.end());
          break;
        }
      }
    } else {
      layout.rotation_cols =
          resolve_columns(spec.rotation_columns, in.names,
                          spec.rotation_columns.empty() ? in.effective_count : in.field_count,
                          counts, spec.rotation_option);
    }
  } catch (const ColumnError& e) {
    throw UsageError(e.what());
  }
  if (layout.rotation_cols.empty())
    throw io::ParseError(
        in.input, in.line, "",
        fmt::format("expected {} for {}, got {}{}", numbers_phrase(counts.back()),
                    to_string(in.from), in.effective_count - layout.number_cols.size(),
                    columns_hint(spec, in, counts.back())));
}

// A quaternion prefix (quaternion_component): one of its parts is q, quat, quaternion or
// orientation.
bool is_quaternion_prefix(std::string_view prefix) {
  size_t start = 0;
  for (size_t i = 0; i <= prefix.size(); ++i) {
    if (i < prefix.size() && std::string_view("_.- ").find(prefix[i]) == std::string_view::npos)
      continue;
    const std::string_view part = prefix.substr(start, i - start);
    if (part == "q" || part == "quat" || part == "quaternion" || part == "orientation") return true;
    start = i + 1;
  }
  return false;
}

// The components of a quaternion order, as a message writes them ("x y z w").
std::string spelled(std::string_view order) {
  std::string s;
  for (char c : order) {
    if (!s.empty()) s += ' ';
    s += c;
  }
  return s;
}

}  // namespace

namespace {

// A header name as quaternion_component reads it: blanks, leading '#' and a trailing unit off,
// lower case.
std::string component_text(std::string_view name) {
  name = trim_blanks(name);
  while (!name.empty() && name.front() == '#')
    name.remove_prefix(1);
  name = trim_blanks(name);
  // A trailing unit: "q_RS_w []", "qw(1)".
  for (const auto& [open, close] : {std::pair{'[', ']'}, std::pair{'(', ')'}}) {
    if (!name.empty() && name.back() == close) {
      const size_t at = name.rfind(open);
      if (at != std::string_view::npos) name = trim_blanks(name.substr(0, at));
    }
  }
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower;
}

// The fields (w, x, y, z) that `names` name as the four components of one quaternion, each
// once: among the names with a quaternion prefix (qw, q_RS_w) when those name all four, else
// among all (bare letters too), else four fields in a row naming the four components when only
// one such run exists (ahrs' "W;X;Y;Z" before three sensors' "X;Y;Z"). nullopt otherwise.
std::optional<std::array<size_t, 4>> named_quaternion(const std::vector<std::string>& names) {
  for (const bool prefixed_only : {true, false}) {
    std::array<size_t, 4> field;
    field.fill(RowLayout::npos);
    bool once = true;
    for (size_t i = 0; i < names.size(); ++i) {
      const char c = quaternion_component(names[i]);
      if (c == 0 || (prefixed_only && component_text(names[i]).size() == 1)) continue;
      size_t& f = field[std::string_view("wxyz").find(c)];
      once = once && f == RowLayout::npos;
      f = i;
    }
    if (once && std::find(field.begin(), field.end(), RowLayout::npos) == field.end()) return field;
  }
  std::optional<std::array<size_t, 4>> run;
  for (size_t i = 0; i + 4 <= names.size(); ++i) {
    std::array<size_t, 4> field;
    field.fill(RowLayout::npos);
    for (size_t k = i; k < i + 4; ++k) {
      const char c = quaternion_component(names[k]);
      if (c != 0) field[std::string_view("wxyz").find(c)] = k;
    }
    if (std::find(field.begin(), field.end(), RowLayout::npos) != field.end()) continue;
    if (run) return std::nullopt;  // two runs: neither is the quaternion
    run = field;
  }
  return run;
}

// Fields by their 1-based indices: "5-8" when they follow each other, else "5,7,6,8".
std::string one_based_fields(std::span<const size_t> cols) {
  bool run = true;
  for (size_t k = 1; k < cols.size(); ++k)
    run = run && cols[k] == cols[k - 1] + 1;
  if (run && !cols.empty()) return fmt::format("{}-{}", cols.front() + 1, cols.back() + 1);
  std::vector<size_t> one_based;
  for (size_t col : cols)
    one_based.push_back(col + 1);
  return fmt::format("{}", fmt::join(one_based, ","));
}

// What an error about the count of a row's fields adds when the header names them: the
// quaternion the names give (for --from quat or pose) and the option that picks the fields.
std::string columns_hint(const RowSpec& spec, const LayoutInput& in, int count) {
  // Too few fields: nothing to pick from.
  if (in.names.empty() || !spec.rotation_columns.empty() ||
      in.effective_count <= static_cast<size_t>(count))
    return "";
  std::string quaternion;
  const std::optional<std::array<size_t, 4>> named =
      in.from.kind == RepKind::quat || in.from.kind == RepKind::pose ? named_quaternion(in.names)
                                                                     : std::nullopt;
  if (named) {
    const std::array<size_t, 4>& f = *named;
    quaternion = fmt::format(" (the {} a quaternion's w,x,y,z in fields {}: {},{},{},{})",
                             in.json_objects ? "keys name" : "header names", one_based_fields(f),
                             in.names[f[0]], in.names[f[1]], in.names[f[2]], in.names[f[3]]);
  }
  return fmt::format("{}; pick the {} fields of {} with {} (1-based indices, ranges or {})",
                     quaternion, count, to_string(in.from), spec.rotation_option,
                     in.json_objects ? "keys" : "header names");
}

// The (row, column) a header name gives a matrix entry, 1-based or 0-based as written: letters
// ("r", "R", "m", "T", "rot"), an optional '_', then two digits, each optionally after '_'
// ("r11", "R_12", "m00", "T14", "r_1_2"); a leading '#' and a trailing unit are ignored.
// nullopt for any other name.
std::optional<std::pair<int, int>> matrix_entry(std::string_view name) {
  const std::string text = component_text(name);
  size_t i = 0;
  while (i < text.size() && std::isalpha(static_cast<unsigned char>(text[i])))
    ++i;
  if (i == 0) return std::nullopt;
  int digits[2];
  for (int& d : digits) {
    if (i < text.size() && text[i] == '_') ++i;
    if (i >= text.size() || !std::isdigit(static_cast<unsigned char>(text[i]))) return std::nullopt;
    d = text[i++] - '0';
  }
  if (i != text.size()) return std::nullopt;
  return std::pair{digits[0], digits[1]};
}

// The (row, column), 0-based, of the k-th number a matrix or transform `rep` reads (`count`
// numbers: 9, 12 or 16).
std::pair<int, int> matrix_position(const Representation& rep, size_t count, size_t k) {
  const int n = static_cast<int>(k);
  if (rep.kind == RepKind::matrix)
    return rep.column_major ? std::pair{n % 3, n / 3} : std::pair{n / 3, n % 3};
  const int rows = count == 12 ? 3 : 4;
  return rep.column_major ? std::pair{n % rows, n / rows} : std::pair{n / 4, n % 4};
}

// Whether the entries `named` (as matrix_entry gives them, one per number read, in reading
// order) are where `rep` reads them: every name's (row, column), less the smallest index
// written (0 or 1), is matrix_position's.
bool entries_fit(const std::vector<std::pair<int, int>>& named, const Representation& rep) {
  int base = 9;
  for (const auto& [r, c] : named)
    base = std::min({base, r, c});
  if (base > 1) return false;
  for (size_t k = 0; k < named.size(); ++k)
    if (std::pair{named[k].first - base, named[k].second - base} !=
        matrix_position(rep, named.size(), k))
      return false;
  return true;
}

// The axis a header name gives an angle as roll (x), pitch (y) or yaw (z), with any case,
// '#' and unit ("Roll [deg]", "yaw_rad" is not: a unit after '_' is part of the word); -1 else.
int roll_pitch_yaw_axis(std::string_view name) {
  std::string text = component_text(name);
  if (text == "roll") return 0;
  if (text == "pitch") return 1;
  if (text == "yaw") return 2;
  return -1;
}

// The axis an angle's name gives: roll, pitch or yaw, or rotkit's own names of an Euler angle
// (field_names: an axis letter and its position, "Z1", "x3"); -1 for any other name.
int named_angle_axis(std::string_view name) {
  const int axis = roll_pitch_yaw_axis(name);
  if (axis >= 0) return axis;
  const std::string_view t = trim_blanks(name);
  if (t.size() == 2 && t[1] >= '1' && t[1] <= '3') {
    const char c = static_cast<char>(t[0] | 0x20);
    if (c >= 'x' && c <= 'z') return c - 'x';
  }
  return -1;
}

}  // namespace

char quaternion_component(std::string_view name) {
  const std::string lower = component_text(name);
  if (lower.empty()) return 0;
  const char c = lower.back();
  if (std::string_view("wxyz").find(c) == std::string_view::npos) return 0;
  std::string_view prefix(lower.data(), lower.size() - 1);
  while (!prefix.empty() && std::string_view("_.- ").find(prefix.back()) != std::string_view::npos)
    prefix.remove_suffix(1);
  return prefix.empty() || is_quaternion_prefix(prefix) ? c : 0;
}

RowInput open_row_input(const std::string& path, Context& ctx) {
  RowInput in;
  in.bytes = ctx.open(path);
  in.name = Context::display_name(path);
  return in;
}

RowInput argument_input(std::string line) {
  RowInput in;
  in.bytes = io::string_source(std::move(line) + "\n");
  in.name = "<args>";
  in.from_arguments = true;
  return in;
}

void resolve_default_layout(const RowSpec& spec, const LayoutInput& in, RowLayout& layout) {
  if (spec.time) {
    try {
      layout.time_col = spec.time_column.empty() ? 0
                                                 : resolve_field(spec.time_column, in.names,
                                                                 in.field_count, spec.time_option);
    } catch (const ColumnError& e) {
      throw UsageError(e.what());
    }
  }
  if (spec.number_count > 0) resolve_numbers(spec, in, layout);
  if (!spec.rotation) return;
  resolve_rotation(spec, in, layout);
  for (size_t c : layout.rotation_cols) {
    if (std::find(layout.number_cols.begin(), layout.number_cols.end(), c) !=
        layout.number_cols.end())
      throw UsageError(fmt::format("{}: field {} is also a rotation field (--columns)",
                                   spec.number_option, label_of(in, c)));
    if (c == layout.time_col)
      throw UsageError(fmt::format("{}: field {} is the time ({})", spec.rotation_option, c + 1,
                                   spec.time_option));
  }
}

Row::Row() : record_(std::make_unique<io::Record>()) {}
Row::~Row() = default;
Row::Row(Row&&) noexcept = default;
Row& Row::operator=(Row&&) noexcept = default;

RowSource::RowSource(RowInput input, const CommonOptions& o, const Representation& from,
                     RowSpec spec, Context& ctx)
    : o_(o), spec_(std::move(spec)), ctx_(ctx), from_arguments_(input.from_arguments) {
  input_may_wait_ = input.bytes->may_wait();
  const io::InputFormat format = from_arguments_ ? io::InputFormat::csv : input_format_option(o);
  reader_ = std::make_unique<io::RecordReader>(std::move(input.bytes), std::move(input.name),
                                               format, from_arguments_ ? 0 : o.header_lines);
  layout_.from = from;
  // Header detection: a line that does not start like a number is the first data row when the
  // layout finds numbers in its rotation's fields (a name or an id before them passes through).
  reader_->set_data_row_test([this](const io::Record& rec) { return is_data_row(rec); });
}

RowSource::~RowSource() = default;

bool RowSource::next(Row& row) {
  try {
    return next_record(row);
  } catch (const io::ParseError& e) {
    if (!has_layout_ && !detection_error_.empty()) throw UsageError(detection_error_);
    throw;
  }
}

bool RowSource::next_record(Row& row) {
  io::Record& rec = *row.record_;
  while (reader_->next(rec)) {
    if (rec.kind != io::Record::Kind::data && !has_layout_) {
      held_.push_back(
          HeldLine{rec.kind == io::Record::Kind::header, rec.line, std::string(rec.text)});
      continue;
    }
    row.kind = rec.kind == io::Record::Kind::data ? Row::Kind::data : Row::Kind::comment;
    row.line = rec.line;
    row.text = rec.text;
    row.fields = rec.fields;
    row.prefetched_ = nullptr;
    return true;
  }
  if (!has_layout_ && !detection_error_.empty()) throw UsageError(detection_error_);
  return false;
}

RowLayout RowSource::layout_of(const io::Record& rec) const {
  RowLayout layout;
  layout.from = layout_.from;
  layout.field_count = rec.fields.size();
  layout.effective_count = effective_field_count(rec);
  layout.first_line = rec.line;
  const LayoutInput in{reader_->input_name(),
                       rec.line,
                       reader_->field_names(),
                       reader_->json_objects(),
                       layout.field_count,
                       layout.effective_count,
                       layout.from};
  if (spec_.layout_rule)
    spec_.layout_rule(in, layout);
  else
    resolve_default_layout(spec_, in, layout);
  Representation& from = layout.from;
  if (from.kind == RepKind::transform && from.transform_rows == TransformRows::automatic)
    from.transform_rows =
        layout.rotation_cols.size() == 12 ? TransformRows::three : TransformRows::four;
  const auto& names = reader_->field_names();
  layout.names_fit = !names.empty() &&
                     (names.size() == layout.field_count || names.size() == layout.effective_count);
  if (from_arguments_) check_argument_count(layout);
  return layout;
}

void RowSource::check_argument_count(const RowLayout& layout) const {
  const size_t used = layout.rotation_cols.size() + layout.number_cols.size() +
                      (layout.time_col != RowLayout::npos ? 1 : 0);
  if (used == layout.effective_count) return;
  const size_t rotation = layout.rotation_cols.size(), numbers = layout.number_cols.size();
  // Named as given: a transform with automatic rows takes 16 or 12.
  const std::string count = fmt::format("{}", fmt::join(rotation_counts(layout_.from), " or "));
  std::string wanted;
  if (rotation > 0 && numbers > 0)
    wanted = fmt::format("{} for {} and {} more", numbers_phrase(count), to_string(layout_.from),
                         numbers);
  else if (rotation > 0)
    wanted = fmt::format("{} for {}", numbers_phrase(count), to_string(layout_.from));
  else
    wanted = numbers_phrase(numbers);
  throw io::ParseError(
      reader_->input_name(), layout.first_line, "",
      fmt::format("expected {}, got {} (values on the command line are exactly "
                  "one {})",
                  wanted, layout.effective_count, rotation > 0 ? "rotation" : "vector"));
}

bool RowSource::is_data_row(const io::Record& rec) const {
  RowLayout layout;
  try {
    layout = layout_of(rec);
  } catch (const UsageError& e) {
    // Options that do not fit this line: not the first data row. After a header line, kept:
    // an input that then has no data row fails with it (a --columns name the header lacks,
    // or names twice), not with "no data rows" or an echo.
    if (!reader_->field_names().empty()) detection_error_ = e.what();
    return false;
  } catch (const io::ParseError&) {
    return false;  // a field count that does not fit: not the first data row
  }
  const auto is_number = [&](size_t col) {
    double x;
    return col < rec.fields.size() && io::parse_double(unquote(rec.fields[col]), x);
  };
  if (layout.rotation_cols.empty() && layout.number_cols.empty()) {
    Timestamp t;
    return layout.time_col < rec.fields.size() &&
           parse_timestamp(unquote(rec.fields[layout.time_col]), t);
  }
  return std::all_of(layout.rotation_cols.begin(), layout.rotation_cols.end(), is_number) &&
         std::all_of(layout.number_cols.begin(), layout.number_cols.end(), is_number);
}

void RowSource::resolve_layout(const Row& row) {
  layout_ = layout_of(*row.record_);
  unquote_numbers_ = spec_.json_strings_are_numbers || !reader_->is_json();
  check_turns_ = layout_.from.has_angles() && !layout_.from.degrees;
  if (reader_->json_objects() && spec_.rotation_columns.empty()) read_quaternion_by_key();
  check_quaternion_order(row);  // a --strict error leaves the source without layout
  check_quaternion_elsewhere(row);
  check_angle_unit(row);
  check_matrix_order(row);
  check_euler_names(row);
  time_unit_warned_ = check_time_unit(row);
  has_layout_ = true;
  fields_read_ = 0;
  for (const std::vector<size_t>* cols : {&layout_.rotation_cols, &layout_.number_cols})
    for (size_t col : *cols)
      fields_read_ = std::max(fields_read_, col + 1);
  far_norm_hint_.clear();
  const std::vector<size_t>& cols = layout_.rotation_cols;
  if (from_arguments_ ||
      (layout_.from.kind != RepKind::quat && layout_.from.kind != RepKind::pose) || cols.size() < 4)
    return;
  // Fields the header names as a quaternion's components are the quaternion: a norm far from 1
  // is then the data's, not the choice of fields.
  const auto& names = reader_->field_names();
  std::vector<std::string> read;
  bool named = true;
  for (size_t k = cols.size() - 4; k < cols.size(); ++k) {
    read.push_back(header_label(cols[k]));
    named = named && cols[k] < names.size() && quaternion_component(names[cols[k]]) != 0;
  }
  if (named) return;
  far_norm_hint_ = fmt::format(
      "; far from 1, so fields {} are probably not a quaternion: pick its fields with {}",
      fmt::join(read, ","), spec_.rotation_option);
}

bool RowSource::columns_by_name(const std::vector<size_t>& cols) const {
  const auto& names = reader_->field_names();
  return std::all_of(cols.begin(), cols.end(), [&](size_t col) {
    const std::string name = header_label(col);
    return col < names.size() &&
           std::all_of(name.begin(), name.end(),
                       [](unsigned char c) { return std::isalnum(c) || c == '_'; }) &&
           std::count(names.begin(), names.end(), names[col]) == 1;
  });
}

std::string RowSource::header_label(size_t col) const {
  const auto& names = reader_->field_names();
  if (col < names.size() && !trim_blanks(names[col]).empty())
    return std::string(trim_blanks(names[col]));
  return std::to_string(col + 1);
}

void RowSource::read_quaternion_by_key() {
  const Representation& from = layout_.from;
  std::vector<size_t>& cols = layout_.rotation_cols;
  if ((from.kind != RepKind::quat && from.kind != RepKind::pose) || cols.size() < 4) return;
  const auto& names = reader_->field_names();
  const size_t first = cols.size() - 4;  // a pose: the quaternion after tx ty tz
  std::array<size_t, 4> by_component{};  // the field of w, x, y, z
  std::string seen;
  for (size_t k = first; k < cols.size(); ++k) {
    const char c = cols[k] < names.size() ? quaternion_component(names[cols[k]]) : 0;
    if (c == 0 || seen.find(c) != std::string::npos) return;  // not four named components
    seen += c;
    by_component[std::string_view("wxyz").find(c)] = cols[k];
  }
  const std::string_view order = from.scalar_last ? "xyzw" : "wxyz";
  for (size_t k = 0; k < 4; ++k)
    cols[first + k] = by_component[std::string_view("wxyz").find(order[k])];
}

void RowSource::check_quaternion_order(const Row& row) const {
  const Representation& from = layout_.from;
  const std::vector<size_t>& cols = layout_.rotation_cols;
  if ((from.kind != RepKind::quat && from.kind != RepKind::pose) || cols.size() < 4) return;
  const auto& names = reader_->field_names();
  const size_t first = cols.size() - 4;  // a pose: the quaternion after tx ty tz
  std::string got;
  for (size_t k = first; k < cols.size(); ++k) {
    const char c = cols[k] < names.size() ? quaternion_component(names[cols[k]]) : 0;
    if (c == 0 || got.find(c) != std::string::npos) return;  // not four named components
    got += c;
  }
  const std::string_view expected = from.scalar_last ? "xyzw" : "wxyz";
  if (got == expected) return;
  // The fix: the other order of --from when the names are in it, and --columns in --from's order
  // (names when each names one field, else 1-based indices).
  const bool by_name = columns_by_name(cols);
  const auto spec_name = [&](size_t col) {
    return by_name ? header_label(col) : std::to_string(col + 1);
  };
  std::vector<std::string> in_order;
  for (size_t k = 0; k < first; ++k)
    in_order.push_back(spec_name(cols[k]));
  for (char c : expected)
    in_order.push_back(spec_name(cols[first + got.find(c)]));
  std::vector<std::string> read;
  for (size_t k = first; k < cols.size(); ++k)
    read.push_back(header_label(cols[k]));
  Representation other = from;
  other.scalar_last = !from.scalar_last;
  const std::string_view other_order = other.scalar_last ? "xyzw" : "wxyz";
  const std::string fix =
      got == other_order
          ? fmt::format("use {} {}, or {} {}", spec_.from_option, to_string(other),
                        spec_.rotation_option, fmt::join(in_order, ","))
          : fmt::format("use {} {}", spec_.rotation_option, fmt::join(in_order, ","));
  const bool json = reader_->is_json();
  header_warning(
      row, fmt::format("the {} the quaternion fields {} ({}) but {} {} reads them {}: {}",
                       json ? "JSON keys name" : "header names", fmt::join(read, ","), spelled(got),
                       spec_.from_option, to_string(from), spelled(expected), fix));
}

void RowSource::check_euler_names(const Row& row) const {
  const Representation& from = layout_.from;
  const std::vector<size_t>& cols = layout_.rotation_cols;
  if (from.kind != RepKind::euler || cols.size() != static_cast<size_t>(from.euler.count)) return;
  const auto& names = reader_->field_names();
  if (from.euler.count < 3) {
    check_short_euler_names(row);
    return;
  }
  // The names rotkit writes for another sequence's angles (field_names: "Z1,Y2,X3" for ZYX,
  // "z1,x2,z3" for zxz).
  std::vector<std::string> read_names;
  for (size_t col : cols)
    read_names.emplace_back(col < names.size() ? trim_blanks(names[col]) : std::string_view());
  for (const EulerSequence& seq : all_euler_sequences()) {
    Representation written = from;
    written.euler = seq;
    if (seq == from.euler || rotkit::field_names(written) != read_names) continue;
    header_warning(row, fmt::format("the {} the angles {} (rotkit's names for euler:{}) but {} {} "
                                    "reads another sequence: use {} {}",
                                    reader_->is_json() ? "JSON keys name" : "header names",
                                    fmt::join(read_names, ","), seq.name(), spec_.from_option,
                                    to_string(from), spec_.from_option, to_string(written)));
    return;
  }
  if (from.euler.proper()) return;
  std::array<int, 3> named{};  // the axis each field's name gives
  std::vector<std::string> labels;
  for (size_t k = 0; k < 3; ++k) {
    named[k] = cols[k] < names.size() ? roll_pitch_yaw_axis(names[cols[k]]) : -1;
    if (named[k] < 0) return;
    labels.push_back(header_label(cols[k]));
  }
  if (named == from.euler.axes) return;
  std::array<int, 3> sorted = named;
  std::sort(sorted.begin(), sorted.end());
  if (sorted != std::array<int, 3>{0, 1, 2}) return;  // not roll, pitch and yaw once each
  // --columns: the named fields in the order of --from's axes (about x: roll, y: pitch, z: yaw).
  std::vector<std::string> in_order;
  for (int axis : from.euler.axes)
    in_order.push_back(header_label(
        cols[static_cast<size_t>(std::find(named.begin(), named.end(), axis) - named.begin())]));
  std::string fix = fmt::format("use {} {}", spec_.rotation_option, fmt::join(in_order, ","));
  // The same rotations with the fields in the names' order: the reversed sequence, intrinsic
  // for extrinsic (euler:ZYX of yaw,pitch,roll is euler:xyz of roll,pitch,yaw).
  const std::array<int, 3> reversed{from.euler.axes[2], from.euler.axes[1], from.euler.axes[0]};
  if (named == reversed) {
    Representation other = from;
    other.euler.axes = reversed;
    other.euler.intrinsic = !from.euler.intrinsic;
    fix += fmt::format(", or {} {} (the same rotations)", spec_.from_option, to_string(other));
  }
  warn_angle_names(row, labels, ": " + fix);
}

void RowSource::warn_angle_names(const Row& row, const std::vector<std::string>& labels,
                                 const std::string& fix) const {
  const Representation& from = layout_.from;
  std::vector<std::string> read;  // the axis --from reads each named field about
  for (size_t k = 0; k < labels.size(); ++k)
    read.emplace_back(1, static_cast<char>('X' + from.euler.axes[k]));
  const bool one = labels.size() == 1;
  header_warning(
      row, fmt::format("the {} {} {} but {} {} reads {} about {} (roll about X, pitch "
                       "about Y, yaw about Z){}",
                       reader_->is_json() ? "JSON keys name" : "header names",
                       one ? "the angle" : "the angles", fmt::join(labels, ","), spec_.from_option,
                       to_string(from), one ? "it as the angle" : "them as the angles",
                       fmt::join(read, ","), fix));
}

void RowSource::check_short_euler_names(const Row& row) const {
  // euler:z over a field named roll (or X3, rotkit's name of a third angle about X): each field
  // so named must be the angle about the axis --from gives it (roll about x, pitch about y, yaw
  // about z).
  const Representation& from = layout_.from;
  const std::vector<size_t>& cols = layout_.rotation_cols;
  const auto& names = reader_->field_names();
  std::vector<std::string> labels;
  std::string named_seq;  // the sequence the names give, in --from's case
  bool differs = false;
  for (size_t k = 0; k < cols.size(); ++k) {
    const int axis = cols[k] < names.size() ? named_angle_axis(names[cols[k]]) : -1;
    if (axis < 0) return;
    labels.push_back(header_label(cols[k]));
    named_seq += static_cast<char>((from.euler.intrinsic ? 'X' : 'x') + axis);
    differs = differs || axis != from.euler.axes[k];
  }
  if (!differs) return;
  std::string fix;
  if (auto seq = parse_euler_sequence(named_seq)) {
    Representation other = from;
    other.euler = *seq;
    fix = fmt::format(": use {} {}", spec_.from_option, to_string(other));
  }
  // One angle, and another field is named for the axis read (Z1 beside X3): pick that one.
  for (size_t col = 0; cols.size() == 1 && col < names.size(); ++col)
    if (col != cols[0] && named_angle_axis(names[col]) == from.euler.axes[0]) {
      fix += fmt::format("{} {} {}", fix.empty() ? ": use" : ", or", spec_.rotation_option,
                         header_label(col));
      break;
    }
  warn_angle_names(row, labels, fix);
}

void RowSource::header_warning(const Row& row, const std::string& what) const {
  const size_t line = reader_->is_json() || names_line() == 0 ? row.line : names_line();
  // About the header, not a row: --skip-invalid would reject every row with it, so it ends the
  // run (io::InputError is not a row's error).
  if (o_.strict)
    throw io::InputError(fmt::format("{}:{}: {} (--strict)", reader_->input_name(), line, what));
  ctx_.diag.warn(fmt::format("{}:{}: {}", reader_->input_name(), line, what), what);
}

bool RowSource::check_time_unit(const Row& row) const {
  const double read = spec_.time_units_per_second;
  if (read <= 0.0 || layout_.time_col == RowLayout::npos || from_arguments_) return false;
  const std::string title = field_title(layout_.time_col);
  const double named = time_unit_of_name(title);
  if (named == 0.0 || named == read) return false;
  header_warning(
      row, fmt::format("the {} the time field {} in {} but {} is {}: use {} {}",
                       reader_->is_json() ? "JSON key gives" : "header gives", trim_blanks(title),
                       time_unit_name(named), spec_.time_unit_option, time_unit_name(read),
                       spec_.time_unit_option, time_unit_name(named)));
  return true;
}

void RowSource::check_quaternion_elsewhere(const Row& row) const {
  const Representation& from = layout_.from;
  const std::vector<size_t>& cols = layout_.rotation_cols;
  if (!spec_.rotation_columns.empty() || from_arguments_ ||
      (from.kind != RepKind::quat && from.kind != RepKind::pose) || cols.size() < 4)
    return;
  const auto& names = reader_->field_names();
  const std::optional<std::array<size_t, 4>> named = named_quaternion(names);
  if (!named) return;
  const size_t first = cols.size() - 4;  // a pose: the quaternion after tx ty tz
  std::array<size_t, 4> read{};
  std::copy(cols.begin() + static_cast<std::ptrdiff_t>(first), cols.end(), read.begin());
  std::array<size_t, 4> wanted = *named;
  std::sort(read.begin(), read.end());
  std::sort(wanted.begin(), wanted.end());
  if (read == wanted) return;  // the fields read (in whatever order: check_quaternion_order)
  // The named fields in --from's order, by name when each is a word naming one field.
  const std::string_view order = from.scalar_last ? "xyzw" : "wxyz";
  std::vector<size_t> named_cols;
  for (char c : order)
    named_cols.push_back((*named)[std::string_view("wxyz").find(c)]);
  const bool by_name = columns_by_name(named_cols);
  std::vector<std::string> labels;
  for (size_t col : named_cols)
    labels.push_back(header_label(col));
  const std::string fix =
      by_name ? fmt::format("{}", fmt::join(labels, ",")) : one_based_fields(named_cols);
  const std::span<const size_t> read_cols = std::span<const size_t>(cols).subspan(first);
  // JSON objects' fields by their keys, a header's by their 1-based indices.
  const bool json = reader_->is_json();
  std::string named_where, read_where;
  if (json) {
    std::vector<std::string> keys;
    for (size_t col : read_cols)
      keys.push_back(header_label(col));
    read_where = fmt::format("keys {}", fmt::join(keys, ","));
  } else {
    named_where = fmt::format(" (fields {})", one_based_fields(named_cols));
    read_where = fmt::format("fields {}", one_based_fields(read_cols));
  }
  const bool pose = from.kind == RepKind::pose;
  const std::string what = fmt::format(
      "the {} the quaternion fields {}{} but {} {} reads {}{} (without {}, the last {}): use {}",
      json ? "JSON keys name" : "header names", fmt::join(labels, ","), named_where,
      spec_.from_option, to_string(from), pose ? "its quaternion from " : "", read_where,
      spec_.rotation_option, pose ? "7 fields are the pose" : "4",
      pose ? fmt::format("{} with the translation's fields, then {}", spec_.rotation_option, fix)
           : fmt::format("{} {}", spec_.rotation_option, fix));
  header_warning(row, what);
}

void RowSource::check_angle_unit(const Row& row) const {
  const Representation& from = layout_.from;
  if (!from.has_angles() || layout_.rotation_cols.empty()) return;
  // The fields that hold angles: axis-angle's fourth, every field of the others.
  std::vector<size_t> angle_cols = layout_.rotation_cols;
  if (from.kind == RepKind::axis_angle) angle_cols = {layout_.rotation_cols.back()};
  const auto& names = reader_->field_names();
  const NamedUnit read = from.degrees ? NamedUnit::degrees : NamedUnit::radians;
  std::vector<std::string> other;  // the names that give the other unit
  for (size_t col : angle_cols) {
    const NamedUnit named = col < names.size() ? angle_unit_of_name(names[col]) : NamedUnit::none;
    if (named != NamedUnit::none && named != read) other.push_back(header_label(col));
  }
  if (other.empty()) return;
  Representation fixed = from;
  fixed.degrees = !from.degrees;
  const std::string what =
      fmt::format("the {} {} in {} but {} {} reads {}: use {} {}{}",
                  reader_->is_json() ? "JSON keys give" : "header gives", fmt::join(other, ","),
                  unit_word(read == NamedUnit::degrees ? NamedUnit::radians : NamedUnit::degrees),
                  spec_.from_option, to_string(from), unit_word(read), spec_.from_option,
                  to_string(fixed), fixed.degrees ? "" : ":rad");
  header_warning(row, what);
}

void RowSource::check_matrix_order(const Row& row) const {
  const Representation& from = layout_.from;
  const std::vector<size_t>& cols = layout_.rotation_cols;
  if ((from.kind != RepKind::matrix && from.kind != RepKind::transform) || cols.empty()) return;
  const auto& names = reader_->field_names();
  std::vector<std::pair<int, int>> named;
  std::vector<std::string> labels;
  for (size_t col : cols) {
    const auto entry = col < names.size() ? matrix_entry(names[col]) : std::nullopt;
    if (!entry) return;  // not every field named as an entry
    named.push_back(*entry);
    labels.push_back(header_label(col));
  }
  Representation other = from;
  other.column_major = !from.column_major;
  if (entries_fit(named, from) || !entries_fit(named, other)) return;
  const std::string order = from.column_major ? "row-major" : "column-major";
  const std::string what = fmt::format(
      "the {} the {} fields {} in {} order but {} {} reads them {}: use {} {}",
      reader_->is_json() ? "JSON keys name" : "header names",
      from.kind == RepKind::matrix ? "matrix" : "transform", fmt::join(labels, ","), order,
      spec_.from_option, to_string(from), from.column_major ? "column-major" : "row-major",
      spec_.from_option, to_string(other));
  header_warning(row, what);
}

void RowSource::check_field_count(const Row& row) const {
  if (spec_.same_field_count && row.fields.size() != layout_.field_count)
    throw io::ParseError(reader_->input_name(), row.line, "",
                         fmt::format("expected {} fields as in line {}, got {}",
                                     layout_.field_count, layout_.first_line, row.fields.size()));
}

void RowSource::decode(Row& row, BlockResult* block) const {
  if (row.prefetched_ != nullptr && block == nullptr) {
    replay_decode(*row.prefetched_, row.prefetched_entry_, ctx_.diag);
    return;
  }
  if (spec_.same_field_count && row.fields.size() != layout_.field_count) check_field_count(row);
  // Not zero-filled: only the first rotation_cols.size() numbers are read, and they are set here.
  std::array<double, kMaxRowNumbers> in;
  const std::vector<size_t>& cols = layout_.rotation_cols;
  read_numbers(row, cols, in.data());
  row.number_count_ = layout_.number_cols.size();
  if (row.number_count_ > 0) read_numbers(row, layout_.number_cols, row.numbers_.data());
  if (layout_.time_col != RowLayout::npos) row.time_text = unquote(row.fields[layout_.time_col]);
  if (cols.empty()) {
    row.pose = Pose{};
    return;
  }
  const std::span<const double> values(in.data(), cols.size());
  DecodeResult d = rotkit::decode(layout_.from, values, row.pose);
  if (d.status != DecodeStatus::ok && rounding_explains(row, values, d)) d = {};
  if (d.status == DecodeStatus::ok) {
    if (!check_turns_) return;
    d = check_turns(layout_.from, values);
    if (d.status == DecodeStatus::ok) return;
  }
  const std::string& input = reader_->input_name();
  std::string what = describe_check(d, layout_.from, o_.strict);
  const bool far = d.status == DecodeStatus::quat_normalized && !far_norm_hint_.empty() &&
                   !(std::abs(d.detail - 1.0) <= kFarNorm);
  if (far) what += far_norm_hint_;
  if (is_error(d.status) || o_.strict) fail(row, cols[0], what);
  std::string text = fmt::format("{}:{}: {}", input, row.line, what);
  std::string group = fmt::format("{}: {}{}", input, repeated_warning(d.status),
                                  far ? std::string_view(far_norm_hint_) : std::string_view());
  if (block)
    block->events.push_back({false, std::move(text), std::move(group)});
  else
    ctx_.diag.warn(text, group);
}

bool RowSource::rounding_explains(const Row& row, std::span<const double> values,
                                  const DecodeResult& d) const {
  if (d.status != DecodeStatus::quat_normalized && d.status != DecodeStatus::matrix_projected)
    return false;
  const std::vector<size_t>& cols = layout_.rotation_cols;
  std::array<std::string_view, kMaxRowNumbers> texts;
  std::array<double, kMaxRowNumbers> half_units;
  const size_t n = std::min(values.size(), cols.size());
  for (size_t k = 0; k < n; ++k)
    texts[k] = cols[k] < row.fields.size() ? unquote(row.fields[cols[k]]) : std::string_view();
  io::rounding_half_units(std::span(texts.data(), n), std::span(half_units.data(), n));
  return explained_by_rounding(d, layout_.from, values,
                               std::span<const double>(half_units.data(), n));
}

Timestamp RowSource::time(const Row& row) const {
  if (row.prefetched_ != nullptr && layout_.time_col != RowLayout::npos)
    return prefetched_time(*row.prefetched_, row.prefetched_entry_);
  const size_t col = layout_.time_col;
  if (col >= row.fields.size())
    fail(row, col,
         fmt::format("missing field: the row has {} field{}", row.fields.size(),
                     row.fields.size() == 1 ? "" : "s"));
  const std::string_view text = unquote(row.fields[col]);
  Timestamp t;
  if (!parse_timestamp(text, t)) fail(row, col, timestamp_error(text));
  return t;
}

std::string_view RowSource::field_text(const Row& row, size_t col) const {
  return unquote(row.fields[col]);
}

void RowSource::read_numbers(const Row& row, const std::vector<size_t>& cols, double* out) const {
  // Read once: parse_double could, as far as the compiler knows, change them.
  const size_t* col = cols.data();
  const size_t n = cols.size();
  const std::string_view* fields = row.fields.data();
  const bool in_range = row.fields.size() >= fields_read_;
  for (size_t k = 0; k < n; ++k) {
    if (in_range) {
      // A quoted number fails here (parse_double reads no '"') and is read by number().
      double x;
      if (io::parse_double(fields[col[k]], x) && std::isfinite(x)) {
        out[k] = x;
        continue;
      }
    }
    out[k] = number(row, col[k]);
  }
}

double RowSource::number(const Row& row, size_t col) const {
  if (col >= row.fields.size())
    fail(row, col,
         fmt::format("missing field: the row has {} field{}", row.fields.size(),
                     row.fields.size() == 1 ? "" : "s"));
  std::string_view text = row.fields[col];
  if (unquote_numbers_) text = unquote(text);
  double x;
  if (!io::parse_double(text, x))
    fail(row, col,
         text.empty() ? std::string("empty field, expected a number")
                      : fmt::format("'{}' is not a number", io::printable(text)));
  if (!std::isfinite(x))  // named here, with its field (the core would only see a NaN)
    fail(row, col, fmt::format("'{}' is not a finite number", io::printable(text)));
  return x;
}

void RowSource::fail(const Row& row, size_t col, const std::string& what) const {
  throw io::ParseError(reader_->input_name(), row.line,
                       col == RowLayout::npos ? std::string() : field_label(col), what);
}

std::string RowSource::field_label(size_t col) const {
  return cli::field_label(*reader_, col);
}

const std::string& RowSource::input_name() const {
  return reader_->input_name();
}

bool RowSource::is_json() const {
  return reader_->is_json();
}

const std::vector<std::string>& RowSource::field_names() const {
  return reader_->field_names();
}

std::string RowSource::field_title(size_t col) const {
  return std::string(reader_->field_title(col));
}

size_t RowSource::names_line() const {
  return reader_->names_line();
}

const std::string& RowSource::names_prefix() const {
  return reader_->names_prefix();
}

std::vector<std::string> RowSource::header_cells(std::string_view text) const {
  if (!has_layout_ || reader_->is_json() || reader_->format() == io::InputFormat::whitespace)
    return {};
  std::vector<std::string_view> raw;
  reader_->split(text, raw);
  const size_t count = layout_.field_count;
  if (raw.size() < count) return {};
  for (size_t i = count; i < raw.size(); ++i)
    if (!trim_blanks(raw[i]).empty()) return {};
  std::vector<std::string> cells = reader_->header_fields(text, nullptr);
  cells.resize(count);
  return cells;
}

io::OutputOptions RowSource::output_options() const {
  if (from_arguments_) return output_format_option(o_);  // values from the command line: CSV
  return output_options_like(o_, *reader_);
}

bool RowSource::read_block(std::string& chunk, size_t& first_line, size_t target_bytes) {
  return reader_->read_chunk(chunk, target_bytes, first_line) > 0;
}

void RowSource::classify(std::string_view line, size_t line_no, Row& row) const {
  io::Record& rec = *row.record_;
  reader_->classify_line(line, line_no, rec);
  row.kind = rec.kind == io::Record::Kind::data ? Row::Kind::data : Row::Kind::comment;
  row.line = rec.line;
  row.text = rec.text;
  row.fields = rec.fields;
  row.prefetched_ = nullptr;
}

}  // namespace rotkit::cli
