#include "cli/row_sink.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cli/columns.hpp"
#include "cli/parallel.hpp"
#include "cli/text.hpp"
#include "core/pose.hpp"
#include "io/errors.hpp"

namespace rotkit::cli {

namespace {

std::string gimbal_lock_error(const Representation& to) {
  return fmt::format("gimbal lock in {}: the third angle is not determined", to_string(to));
}

// What encoding a pose gave: the numbers, or why they cannot be written.
enum class Encoded { ok, not_finite, gimbal_lock_strict };

// Precondition: `pose` is finite.
Encoded checked_encode(const Representation& to, bool strict, const Pose& pose,
                       std::array<double, kMaxRowNumbers>& out, int& count, size_t& gimbal_rows) {
  const EncodeResult e = encode(to, pose, out.data());
  if (!e.finite) return Encoded::not_finite;
  if (e.gimbal_lock) {
    if (strict) return Encoded::gimbal_lock_strict;
    ++gimbal_rows;
  }
  count = e.count;
  return Encoded::ok;
}

// The error of a row whose pose checked_encode could not write.
[[noreturn]] void fail_encoding(const RowSource& source, const Row& row, Encoded e,
                                const Representation& to) {
  if (e == Encoded::not_finite) source.fail(row, source.layout().rotation_cols[0], kOverflow);
  source.fail(row, RowLayout::npos, gimbal_lock_error(to));
}

}  // namespace

namespace {

// --keep: which input fields are written besides the rotation's (and the numbers written back);
// every one without it. Throws UsageError for a list that does not fit the input or that names a
// field written anyway.
std::vector<bool> kept_fields(const RowSource& source, const std::vector<size_t>& written) {
  const RowLayout& layout = source.layout();
  const std::string_view spec = trim_blanks(source.options().keep);
  std::vector<bool> keep(layout.field_count, spec.empty());
  if (spec.empty() || spec == "none") return keep;
  std::vector<size_t> cols;
  try {  // any number of fields
    cols =
        resolve_columns(without_hash(spec), source.field_names(), layout.field_count, {}, "--keep");
  } catch (const ColumnError& e) {
    throw UsageError(e.what());
  }
  for (size_t c : cols) {
    if (std::find(written.begin(), written.end(), c) != written.end())
      throw UsageError(
          fmt::format("--keep: field {} is the rotation's (or a number written "
                      "back): it is written in any case",
                      c + 1));
    keep[c] = true;
  }
  return keep;
}

// InPlaceLayout::titles: each header line above the names that splits into the rows' fields,
// its cells in the order of out.fields; the rotation's cells (`rotation_cols`) in their order, as
// many as are written (`rotation_count`): a group's one title stays at its place in the group.
// Not laid out (InPlaceLayout::unfitting, written as read): several titles over a rotation whose
// count changes, or one past the fields written.
void lay_out_titles(const RowSource& source, const std::vector<size_t>& rotation_cols,
                    size_t rotation_count, InPlaceLayout& out) {
  std::vector<size_t> rot = rotation_cols;
  std::sort(rot.begin(), rot.end());
  const std::vector<size_t>& numbers = source.layout().number_cols;
  for (const RowSource::HeldLine& h : source.held_lines()) {
    if (!h.header || h.line >= source.names_line()) continue;
    const std::vector<std::string> cells = source.header_cells(h.text);
    if (cells.empty()) continue;
    std::vector<std::string> over_rotation;
    size_t titled = 0;
    for (size_t c : rot) {
      titled += !cells[c].empty();
      if (!cells[c].empty() && over_rotation.size() >= rotation_count) titled = 2;
      over_rotation.push_back(cells[c]);
    }
    if (titled > 1 && rot.size() != rotation_count) {
      out.unfitting.push_back(h.line);  // as read
      continue;
    }
    over_rotation.resize(rotation_count);
    std::vector<std::string> line;
    for (const OutputField& f : out.fields) {
      if (f.kind == OutputField::Kind::rotation)
        line.insert(line.end(), over_rotation.begin(), over_rotation.end());
      else
        line.push_back(cells[f.kind == OutputField::Kind::number ? numbers[f.index] : f.index]);
    }
    if (line != cells) out.titles.emplace_back(h.line, std::move(line));
  }
}

}  // namespace

InPlaceLayout in_place_layout(const RowSource& source, const Representation& to,
                              bool write_rotation, bool write_numbers) {
  const RowLayout& layout = source.layout();
  const std::vector<size_t>& rot = layout.rotation_cols;
  const std::vector<size_t>& numbers = layout.number_cols;
  write_rotation = write_rotation && !rot.empty();
  const size_t insert_at =
      write_rotation ? *std::min_element(rot.begin(), rot.end()) : layout.field_count;
  // The rotation's fields are written in any case: encoded, or as read (apply without --to).
  std::vector<size_t> written = rot;
  if (write_numbers) written.insert(written.end(), numbers.begin(), numbers.end());
  const std::vector<bool> keep = kept_fields(source, written);
  const auto is_rotation = [&](size_t i) {
    return std::find(rot.begin(), rot.end(), i) != rot.end();
  };
  InPlaceLayout out;
  for (size_t i = 0; i < layout.field_count; ++i) {
    const auto number = std::find(numbers.begin(), numbers.end(), i);
    if (i == insert_at) {
      out.fields.push_back({OutputField::Kind::rotation, 0});
    } else if (write_numbers && number != numbers.end()) {
      out.fields.push_back(
          {OutputField::Kind::number, static_cast<std::uint32_t>(number - numbers.begin())});
    } else if ((!write_rotation || !is_rotation(i)) && (keep[i] || is_rotation(i))) {
      out.fields.push_back({OutputField::Kind::input, static_cast<std::uint32_t>(i)});
    }
  }
  // Output names: the header's (or JSON keys), with the rotation's replaced.
  if (!layout.names_fit) return out;
  lay_out_titles(source, rot, write_rotation ? field_names(to).size() : rot.size(), out);
  const std::vector<std::string>& names = source.field_names();
  const auto name_of = [&names](size_t col) { return col < names.size() ? names[col] : ""; };
  for (const OutputField& f : out.fields) {
    if (f.kind == OutputField::Kind::rotation) {
      for (auto& n : field_names(to))
        out.names.push_back(std::move(n));
    } else if (f.kind == OutputField::Kind::number) {
      out.names.push_back(name_of(numbers[f.index]));
    } else {
      out.names.push_back(name_of(f.index));
    }
  }
  return out;
}

Pose as_decoded(const Pose& pose, const Representation& to, std::string_view input, size_t line,
                size_t leading_fields) {
  const Vec3& t = pose.translation;
  const Quat& q = pose.rotation;
  const std::array<double, 7> v = {t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()};
  Representation rep;
  rep.kind = to.has_translation() ? RepKind::pose : RepKind::quat;
  const size_t first = to.has_translation() ? 0 : 3;
  static constexpr std::array<const char*, 7> kNames = {"tx", "ty", "tz", "qw", "qx", "qy", "qz"};
  for (size_t i = first; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw io::ParseError(std::string(input), line, std::to_string(leading_fields + i - first + 1),
                           fmt::format("{}: its {} is {}", kOverflow, kNames[i], v[i]));
  Pose out;
  rotkit::decode(rep, std::span<const double>(v.data() + first, v.size() - first), out);
  return out;
}

RowSink::RowSink(const CommonOptions& o, const Representation& to, Context& ctx)
    : o_(o), to_(to), ctx_(ctx) {}

RowSink::~RowSink() = default;

void RowSink::open(const RowSource& source) {
  if (writer_) return;
  writer_ = std::make_unique<io::RecordWriter>(ctx_.out, source.output_options());
  input_name_ = source.input_name();
  json_fields_ = source.is_json();
}

void RowSink::open_arguments(std::string name) {
  if (writer_) return;
  writer_ = std::make_unique<io::RecordWriter>(ctx_.out, output_format_option(o_));
  input_name_ = std::move(name);
}

void RowSink::write_headers(const RowSource& source, const std::vector<std::string>& names,
                            HeaderLines which, const InPlaceLayout* in_place) {
  open(source);
  const bool fit = source.has_layout() && source.layout().names_fit && !names.empty();
  if (fit && writer_->is_json()) writer_->set_names(names);
  // JSON objects name their fields by keys: text output gets them as its header line.
  if (fit && source.is_json() && !o_.no_header) writer_->names_line("", names);
  const auto laid_out = [in_place](size_t line) -> const std::vector<std::string>* {
    if (in_place)
      for (const auto& [title_line, cells] : in_place->titles)
        if (title_line == line) return &cells;
    return nullptr;
  };
  for (const RowSource::HeldLine& h : source.held_lines()) {
    if (h.header && o_.no_header) continue;
    const std::vector<std::string>* title = h.header ? laid_out(h.line) : nullptr;
    if (h.header && in_place && fit && !writer_->is_json() &&
        std::find(in_place->unfitting.begin(), in_place->unfitting.end(), h.line) !=
            in_place->unfitting.end()) {
      const std::string what = fmt::format(
          "this header line is written as read: its titles over the rotation's fields do not "
          "map onto the {} fields of {}",
          field_names(to_).size(), to_string(to_));
      ctx_.diag.warn(fmt::format("{}:{}: {}", source.input_name(), h.line, what), what);
    }
    if (h.header && h.line == source.names_line() && fit && !source.is_json())
      writer_->names_line(source.names_prefix(), names);
    else if (title && fit)
      writer_->names_line("", *title);
    else if (h.header && (which == HeaderLines::all || (which == HeaderLines::names_and_comments &&
                                                        h.line == source.names_line())))
      writer_->header_line(h.text);
    else if (!h.header && which != HeaderLines::names_only)
      writer_->raw_line(h.text);
  }
}

void RowSink::write_names(const std::vector<std::string>& names) {
  if (writer_->is_json())
    writer_->set_names(names);
  else if (!o_.no_header)
    writer_->names_line("", names);
}

void RowSink::write_comment(std::string_view line) {
  writer_->raw_line(line);
}

void RowSink::set_in_place(InPlaceLayout layout, size_t time_col) {
  in_place_ = std::move(layout);
  in_place_time_col_ = time_col;
  in_place_rotation_ =
      std::any_of(in_place_.fields.begin(), in_place_.fields.end(),
                  [](const OutputField& f) { return f.kind == OutputField::Kind::rotation; });
}

void RowSink::write_in_place(const RowSource& source, const Row& row) {
  write_in_place(source, row, *writer_, gimbal_rows_);
}

void RowSink::write_in_place(const RowSource& source, const Row& row, io::RecordWriter& w,
                             BlockResult& block) const {
  write_in_place(source, row, w, block.gimbal_rows);
}

void RowSink::write_in_place(const RowSource& source, const Row& row, io::RecordWriter& w,
                             size_t& gimbal_rows) const {
  std::array<double, kMaxRowNumbers> rotation;
  int count = 0;
  if (in_place_rotation_) {
    const Encoded e = checked_encode(to_, o_.strict, row.pose, rotation, count, gimbal_rows);
    if (e != Encoded::ok) fail_encoding(source, row, e, to_);
  }
  // Fields copied as they are (the same dialect, or into JSON) cannot fail.
  if (!w.copies_verbatim(json_fields_)) check_copied_fields(source, row, w);
  // The time field: a time (an error at its field otherwise), converted with --time-unit-out.
  std::optional<std::string> time_text;
  if (in_place_time_col_ != RowLayout::npos) time_text = checked_time(source, row);
  w.begin_row();
  for (const OutputField& f : in_place_.fields) {
    switch (f.kind) {
      case OutputField::Kind::rotation:
        for (int i = 0; i < count; ++i)
          w.number_field(rotation[i]);
        break;
      case OutputField::Kind::number:
        w.number_field(row.number(f.index));
        break;
      case OutputField::Kind::input:
        if (f.index == in_place_time_col_ && time_text)
          w.raw_field(*time_text, true);  // a plain number: JSON text in every format
        else
          w.raw_field(row.fields[f.index], json_fields_);
        break;
    }
  }
  w.end_row();
}

void RowSink::check_copied_fields(const RowSource& source, const Row& row,
                                  const io::RecordWriter& w) const {
  for (const OutputField& f : in_place_.fields) {
    if (f.kind != OutputField::Kind::input) continue;
    try {
      w.check_field(row.fields[f.index], json_fields_);
    } catch (const io::UnwritableField& e) {
      source.fail(row, f.index, e.what());
    }
  }
}

std::optional<std::string> RowSink::checked_time(const RowSource& source, const Row& row) const {
  if (in_place_time_col_ >= row.fields.size())
    source.fail(row, in_place_time_col_, "missing field");
  const std::string_view text = source.field_text(row, in_place_time_col_);
  Timestamp t;
  if (!parse_timestamp(text, t)) source.fail(row, in_place_time_col_, timestamp_error(text));
  if (!time_out_.active) return std::nullopt;
  return convert_time_text(text, time_out_.from_units_per_second, time_out_.to_units_per_second);
}

void RowSink::encode(const Pose& pose, std::string_view input, size_t line,
                     std::string_view field) {
  encode_into(pose, input, line, field, encoded_, encoded_count_, gimbal_rows_);
}

void RowSink::encode_into(const Pose& pose, std::string_view input, size_t line,
                          std::string_view field, std::array<double, kMaxRowNumbers>& out,
                          int& count, size_t& gimbal_rows) const {
  const Encoded e = all_finite(pose) ? checked_encode(to_, o_.strict, pose, out, count, gimbal_rows)
                                     : Encoded::not_finite;
  if (e == Encoded::not_finite)
    throw io::ParseError(std::string(input), line, std::string(field), kOverflow);
  if (e == Encoded::gimbal_lock_strict)
    throw io::ParseError(std::string(input), line, "", gimbal_lock_error(to_));
}

void RowSink::begin_row() {
  writer_->begin_row();
}

void RowSink::text_field(std::string_view text, bool json) {
  writer_->raw_field(text, json);
}

void RowSink::time_field(std::string_view text, bool json) {
  write_time(*writer_, text, json);
}

void RowSink::write_time(io::RecordWriter& w, std::string_view text, bool json) const {
  if (!time_out_.active) return w.raw_field(text, json);
  const std::optional<std::string> converted =
      convert_time_text(text, time_out_.from_units_per_second, time_out_.to_units_per_second);
  if (!converted)  // the caller read it as a time: only text that is not a number gets here
    throw io::ParseError(input_name_, 0, "", timestamp_error(text));
  w.raw_field(*converted, true);
}

void RowSink::write_time_pose(std::string_view time_text, bool json, const Pose& pose,
                              std::string_view input, size_t line) {
  write_time_pose(time_text, json, pose, input, line, *writer_, gimbal_rows_);
}

void RowSink::write_time_pose(std::string_view time_text, bool json, const Pose& pose,
                              std::string_view input, size_t line, io::RecordWriter& w,
                              BlockResult& block) const {
  write_time_pose(time_text, json, pose, input, line, w, block.gimbal_rows);
}

void RowSink::write_time_pose(std::string_view time_text, bool json, const Pose& pose,
                              std::string_view input, size_t line, io::RecordWriter& w,
                              size_t& gimbal_rows) const {
  std::array<double, kMaxRowNumbers> rotation;
  int count = 0;
  encode_into(pose, input, line, {}, rotation, count, gimbal_rows);  // before the row: no half row
  w.begin_row();
  write_time(w, time_text, json);
  for (int i = 0; i < count; ++i)
    w.number_field(rotation[i]);
  w.end_row();
}

std::string RowSink::time_name(std::string_view name) const {
  if (!time_out_.active) return std::string(name);
  return rename_time_unit(name, time_out_.to_units_per_second);
}

void RowSink::number_field(double x) {
  writer_->number_field(x);
}

void RowSink::rotation_fields() {
  for (int i = 0; i < encoded_count_; ++i)
    writer_->number_field(encoded_[i]);
}

void RowSink::end_row() {
  writer_->end_row();
}

void RowSink::write_pose(const Pose& pose, std::string_view input, size_t line) {
  encode(pose, input, line);
  begin_row();
  rotation_fields();
  end_row();
}

void RowSink::finish(bool close_document) {
  if (writer_ && close_document) writer_->finish();
  if (gimbal_rows_ > 0 && !noted_) {
    noted_ = true;
    ctx_.diag.note(fmt::format("{}: {} row{} at gimbal lock for {}: third angle set to 0",
                               input_name_, gimbal_rows_, gimbal_rows_ == 1 ? "" : "s",
                               to_string(to_)));
  }
}

}  // namespace rotkit::cli
