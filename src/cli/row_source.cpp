#include "cli/row_source.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/columns.hpp"
#include "cli/fields.hpp"
#include "cli/parallel.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"
#include "io/record_reader.hpp"

namespace rotkit::cli {

namespace {

// A warning of the core without its row's detail: the text of the summary of repeats.
const char* repeated_warning(DecodeStatus c) {
  switch (c) {
    case DecodeStatus::quat_normalized:
      return "quaternion norm is not 1 (normalized)";
    case DecodeStatus::matrix_projected:
      return "matrix is not orthonormal (projected to the nearest rotation)";
    case DecodeStatus::axis_normalized:
      return "axis length is not 1 (normalized)";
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
        fmt::format("expected {} numbers, got {}", spec.number_count, in.effective_count));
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
                           fmt::format("expected a time and {} numbers for {}, got {} fields",
                                       counts.back(), to_string(in.from), in.effective_count));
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
        fmt::format("expected {} numbers for {}, got {}", counts.back(), to_string(in.from),
                    in.effective_count - layout.number_cols.size()));
}

}  // namespace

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
    wanted = fmt::format("{} numbers for {} and {} more", count, to_string(layout_.from), numbers);
  else if (rotation > 0)
    wanted = fmt::format("{} numbers for {}", count, to_string(layout_.from));
  else
    wanted = fmt::format("{} numbers", numbers);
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
  has_layout_ = true;
  unquote_numbers_ = spec_.json_strings_are_numbers || !reader_->is_json();
}

void RowSource::check_field_count(const Row& row) const {
  if (spec_.same_field_count && row.fields.size() != layout_.field_count)
    throw io::ParseError(reader_->input_name(), row.line, "",
                         fmt::format("expected {} fields as in line {}, got {}",
                                     layout_.field_count, layout_.first_line, row.fields.size()));
}

void RowSource::decode(Row& row, BlockResult* block) const {
  if (spec_.same_field_count && row.fields.size() != layout_.field_count) check_field_count(row);
  // Not zero-filled: only the first rotation_cols.size() numbers are read, and they are set here.
  std::array<double, kMaxRowNumbers> in;
  const std::vector<size_t>& cols = layout_.rotation_cols;
  for (size_t k = 0; k < cols.size(); ++k)
    in[k] = number(row, cols[k]);
  row.number_count_ = layout_.number_cols.size();
  for (size_t k = 0; k < row.number_count_; ++k)
    row.numbers_[k] = number(row, layout_.number_cols[k]);
  if (layout_.time_col != RowLayout::npos) row.time_text = unquote(row.fields[layout_.time_col]);
  if (cols.empty()) {
    row.pose = Pose{};
    return;
  }
  const DecodeResult d =
      rotkit::decode(layout_.from, std::span<const double>(in.data(), cols.size()), row.pose);
  if (d.status == DecodeStatus::ok) return;
  const std::string& input = reader_->input_name();
  const std::string what = describe_check(d, layout_.from, o_.strict);
  if (is_error(d.status) || o_.strict) fail(row, cols[0], what);
  std::string text = fmt::format("{}:{}: {}", input, row.line, what);
  std::string group = fmt::format("{}: {}", input, repeated_warning(d.status));
  if (block)
    block->events.push_back({false, std::move(text), std::move(group)});
  else
    ctx_.diag.warn(text, group);
}

Timestamp RowSource::time(const Row& row) const {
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

size_t RowSource::names_line() const {
  return reader_->names_line();
}

const std::string& RowSource::names_prefix() const {
  return reader_->names_prefix();
}

io::OutputOptions RowSource::output_options() const {
  if (from_arguments_) return output_format_option(o_);  // values from the command line: CSV
  return output_options_like(o_, *reader_);
}

bool RowSource::read_block(std::string& chunk, size_t& first_line) {
  return reader_->read_chunk(chunk, 1 << 18, first_line) > 0;
}

void RowSource::classify(std::string_view line, size_t line_no, Row& row) const {
  io::Record& rec = *row.record_;
  reader_->classify_line(line, line_no, rec);
  row.kind = rec.kind == io::Record::Kind::data ? Row::Kind::data : Row::Kind::comment;
  row.line = rec.line;
  row.text = rec.text;
  row.fields = rec.fields;
}

}  // namespace rotkit::cli
