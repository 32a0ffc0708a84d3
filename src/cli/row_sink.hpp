#pragma once
/// The one row sink of every subcommand that writes rows: the output format (the input's
/// unless --format), the header (the source's held header lines with the names line rewritten,
/// or JSON keys), rows written in place of the input's (the rotation fields replaced by --to's,
/// every other field passed through) or computed rows (leading fields then a rotation), the
/// encoding with --to and its gimbal-lock accounting: --strict makes it an error at its row,
/// otherwise the rows are counted and one closing note says how many.
///
/// The order of calls:
///   sink.open(source);                      // at the first data row (or open_arguments())
///   sink.write_headers(source, names, HeaderLines::all);   // once the layout is known
///   ...sink.write_comment(line), sink.write_in_place(row), or for a computed row:
///      sink.encode(pose, input, line); sink.begin_row(); sink.text_field(...);
///      sink.rotation_fields(); sink.end_row();
///   sink.finish();                          // also before rethrowing an error
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cli/common.hpp"
#include "cli/row_source.hpp"
#include "core/representation.hpp"
#include "core/types.hpp"
#include "io/writer.hpp"

namespace rotkit::cli {

struct BlockResult;

/// The message for a result that overflows the range of a double (a product, a mean or an
/// inverse translation near 1e308): reported as an error at its row, never written as inf.
inline constexpr const char* kOverflow =
    "the result is not finite (it overflows the range of a double)";

/// Which of the source's held header lines RowSink::write_headers writes.
enum class HeaderLines : std::uint8_t {
  all,         ///< every held line, the names line rewritten (rows written in place, integrate)
  names_only,  ///< only the names line, rewritten (computed rows: slerp, diff, mean)
  /// the names line, rewritten (as read when the names do not fit the rows), and comment lines,
  /// as read; other header lines, which describe
  /// the input's fields and not the rows written, are left out (integrate, fuse: a time and an
  /// orientation for each row of a log with a two-line header)
  names_and_comments,
};

/// One field of a row written in place of an input row.
struct OutputField {
  enum class Kind : std::uint8_t {
    input,     ///< input field `index`, passed through as read
    rotation,  ///< the rotation encoded with --to (its number of fields)
    number,    ///< extra number `index` (Row::number), written back in its field
  };
  Kind kind = Kind::input;
  std::uint32_t index = 0;
};

/// The fields of rows written in place, and their names.
struct InPlaceLayout {
  std::vector<OutputField> fields;
  /// The output's names: the input's, with the rotation's replaced by --to's (empty when the
  /// input's names do not fit its rows).
  std::vector<std::string> names;
  /// Header lines above the names line that split into the rows' fields (RowSource::
  /// header_cells), laid out as the output's fields, by line number: a grouped header's "Time
  /// (s);Vicon Orientation;;;;IMU Gyroscope;;" stays over its fields when --keep drops some or
  /// --to writes another count. Only lines whose layout changes; a line that cannot be laid out
  /// (several titles over a rotation whose field count changes, or a title past the fields --to
  /// writes) is not here: written as read.
  std::vector<std::pair<size_t, std::vector<std::string>>> titles;
  /// The lines of those that cannot be laid out: written as read, with a warning.
  std::vector<size_t> unfitting;
};

/// The output fields of rows written in place of `source`'s (after its layout is known): every
/// input field in order; with `write_rotation` the rotation's fields replaced by --to's at the
/// place of the first of them; with `write_numbers` the extra numbers written back to their
/// fields.
InPlaceLayout in_place_layout(const RowSource& source, const Representation& to,
                              bool write_rotation, bool write_numbers);

/// `pose` as a row source decodes the shortest text of its numbers (tx ty tz qw qx qy qz, or
/// qw qx qy qz when `to` has no translation): the quaternion scaled to norm 1 as decode does,
/// the translation zero when `to` has none. For poses computed from command-line arguments
/// (compose A B, inverse ROT, slerp's two rotations), so that they are written as a row of
/// their text would be. A number that is not finite throws io::ParseError at `input`:`line` and
/// its field (`leading_fields` fields come before the pose's): kOverflow and what overflowed
/// ("...: its tx is inf"); nobody typed that inf.
Pose as_decoded(const Pose& pose, const Representation& to, std::string_view input, size_t line,
                size_t leading_fields = 0);

class RowSink {
 public:
  /// Writes to ctx.out with --to `to`, o.precision, o.format and o.strict.
  RowSink(const CommonOptions& o, const Representation& to, Context& ctx);
  ~RowSink();
  RowSink(const RowSink&) = delete;
  RowSink& operator=(const RowSink&) = delete;

  /// Opens the output in `source`'s format (RowSource::output_options); messages (the closing
  /// note) name the source's input. Does nothing when the output is open.
  void open(const RowSource& source);
  /// Opens the output for rows computed from command-line arguments: CSV unless --format;
  /// messages name `name`. Does nothing when the output is open.
  void open_arguments(std::string name = "<args>");
  bool is_open() const { return writer_ != nullptr; }
  /// The writer (after open), for fields that are neither text nor numbers nor a rotation.
  io::RecordWriter& writer() { return *writer_; }
  const io::RecordWriter& writer() const { return *writer_; }
  const Representation& to() const { return to_; }

  /// Writes `source`'s held header lines (`which`), its names line replaced by `names` when the
  /// names fit its rows (RowLayout::names_fit; without a layout: never): for JSON output `names`
  /// become the keys. Opens the output first when needed.
  /// With `in_place` (rows written in place), its titles replace the header lines they lay out.
  void write_headers(const RowSource& source, const std::vector<std::string>& names,
                     HeaderLines which, const InPlaceLayout* in_place = nullptr);
  /// A header line of `names` (JSON: the keys) whatever the input had: diff --summary.
  void write_names(const std::vector<std::string>& names);
  /// A comment or header line, as read.
  void write_comment(std::string_view line);

  /// Sets the fields of write_in_place (in_place_layout); JSON output takes its names as keys
  /// when they fit. `time_col`: the input field that holds a time (npos: none): a row whose
  /// field is not a time is an error there; with --time-unit-out it is converted.
  void set_in_place(InPlaceLayout layout, size_t time_col = RowLayout::npos);
  /// Writes a decoded row in place: its fields per set_in_place, the rotation `row.pose` (finite:
  /// as decoded, or a step's result that run_rows checks) with --to. Throws io::ParseError at the
  /// row (input `source`'s name, the rotation's first field) for an encoding that is not finite, or
  /// gimbal lock with --strict; counts gimbal lock.
  void write_in_place(const RowSource& source, const Row& row);
  /// The same into `w` on a worker thread: gimbal lock is counted in `block`. Thread-safe:
  /// changes no member.
  void write_in_place(const RowSource& source, const Row& row, io::RecordWriter& w,
                      BlockResult& block) const;

  /// Encodes `pose` with --to for the next computed row (rotation_fields). Throws
  /// io::ParseError at `input`:`line` (and `field`) when the result is not finite, or at gimbal
  /// lock with --strict ("gimbal lock in euler:ZYX: the third angle is not determined");
  /// otherwise counts gimbal lock. Call it before begin_row: no half row before an error.
  void encode(const Pose& pose, std::string_view input, size_t line, std::string_view field = {});
  void begin_row();
  /// A field of text as read (`json`: JSON text, e.g. a string with its quotes).
  void text_field(std::string_view text, bool json);
  /// A time field as read (`json`: JSON text): with --time-unit-out (set_time_output) its number
  /// in the new unit, exact (convert_time_text), else text_field(text, json). Precondition: with
  /// --time-unit-out, `text` is a time parse_timestamp reads.
  void time_field(std::string_view text, bool json);
  /// --time-unit-out for time_field, the time field of rows written in place and time_name.
  void set_time_output(const TimeOutput& time_out) { time_out_ = time_out; }
  const TimeOutput& time_output() const { return time_out_; }
  /// The output's name of a time field named `name`: with --time-unit-out its unit renamed
  /// (rename_time_unit: "#time(ns)" to "#time(s)"); unchanged without it. (A name that gives
  /// another unit than the one the times are read in is the source's warning:
  /// RowSource::check_time_unit.)
  std::string time_name(std::string_view name) const;
  void number_field(double x);
  /// The fields of the last encode().
  void rotation_fields();
  void end_row();
  /// A computed row of a time field (time_field) and `pose` (slerp's queries):
  /// encode(pose, input, line), then the row.
  void write_time_pose(std::string_view time_text, bool json, const Pose& pose,
                       std::string_view input, size_t line);
  /// The same into `w` on a worker thread (cli/row_pipeline.hpp's block-parallel pieces):
  /// gimbal lock is counted in `block`. Thread-safe: changes no member.
  void write_time_pose(std::string_view time_text, bool json, const Pose& pose,
                       std::string_view input, size_t line, io::RecordWriter& w,
                       BlockResult& block) const;
  /// A row of just `pose` encoded with --to: encode(pose, input, line), then the row.
  void write_pose(const Pose& pose, std::string_view input, size_t line);

  /// Adds gimbal-lock rows counted elsewhere (a block's).
  void add_gimbal_rows(size_t n) { gimbal_rows_ += n; }
  /// Ends the output: closes a JSON document (unless !close_document: nothing at all was
  /// written, not even "[]"), and notes the gimbal-lock rows once: "<input>: 3 rows at gimbal
  /// lock for euler:ZYX: third angle set to 0". Call it also before rethrowing an error.
  void finish(bool close_document = true);

 private:
  void write_in_place(const RowSource& source, const Row& row, io::RecordWriter& w,
                      size_t& gimbal_rows) const;
  /// write_in_place's checks of a row before it is begun (no half row before an error): the
  /// copied fields can be written in the output's dialect (UnwritableField: an error at its
  /// field); the time field is a time, returned converted with --time-unit-out (else nullopt).
  void check_copied_fields(const RowSource& source, const Row& row,
                           const io::RecordWriter& w) const;
  std::optional<std::string> checked_time(const RowSource& source, const Row& row) const;
  void write_time_pose(std::string_view time_text, bool json, const Pose& pose,
                       std::string_view input, size_t line, io::RecordWriter& w,
                       size_t& gimbal_rows) const;
  /// encode() into `out`, counting gimbal lock in `gimbal_rows`.
  void encode_into(const Pose& pose, std::string_view input, size_t line, std::string_view field,
                   std::array<double, kMaxRowNumbers>& out, int& count, size_t& gimbal_rows) const;
  /// time_field() into `w`.
  void write_time(io::RecordWriter& w, std::string_view text, bool json) const;

  const CommonOptions& o_;
  Representation to_;
  Context& ctx_;
  std::unique_ptr<io::RecordWriter> writer_;
  std::string input_name_;
  bool json_fields_ = false;  ///< input fields are JSON text
  InPlaceLayout in_place_;
  TimeOutput time_out_;
  size_t in_place_time_col_ = RowLayout::npos;  ///< set_in_place: the time field
  bool in_place_rotation_ = false;              ///< in_place_ has the rotation's fields
  std::array<double, kMaxRowNumbers> encoded_{};
  int encoded_count_ = 0;
  size_t gimbal_rows_ = 0;
  bool noted_ = false;
};

}  // namespace rotkit::cli
