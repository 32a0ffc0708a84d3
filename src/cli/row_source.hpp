#pragma once
/// The one row source of every subcommand that reads rows (convert, compose, apply, inverse,
/// mean, slerp's keyframes and --at, integrate, diff's A and B, and the trajectory commands):
/// reads records in any input format (io::RecordReader), decides on the first data row which
/// fields are the rotation, the time and the extra numbers (the layout: --columns and the
/// subcommand's own options), and decodes each data row into a pose, its numbers and its time
/// text, with warnings and errors located as input:line:field. Every other field stays available
/// as raw text, to pass through.
///
/// The order of calls for each input (RowSource::next returns every record after the headers):
///   while (source.next(row)) {
///     if (row.kind == Row::Kind::comment) { ...the comment's text, in input order...; continue; }
///     if (!source.has_layout()) source.resolve_layout(row);   // first data row; may throw
///     source.decode(row);                                      // may throw io::ParseError
///     ...row.pose, row.number(j), row.time_text, row.fields...
///   }
/// Headers before the first data row are held (held_headers()) until the sink writes them.
/// io::ParseError from resolve_layout or decode rejects that row: with --skip-invalid the caller
/// reports it (ctx.diag.error(e.located())) and calls next() again; a row whose layout failed
/// leaves the source without layout, and the next data row tries again.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cli/common.hpp"
#include "cli/timestamp.hpp"
#include "core/representation.hpp"
#include "core/types.hpp"
#include "io/line_reader.hpp"
#include "io/writer.hpp"

namespace rotkit::io {
class RecordReader;
struct Record;
}  // namespace rotkit::io

namespace rotkit::cli {

struct BlockResult;
struct PrefetchBlock;

/// Where a source reads from: a file or stdin, or values given on the command line.
struct RowInput {
  std::unique_ptr<io::ByteSource> bytes;
  std::string name;             ///< for messages: a path, "<stdin>" or "<args>"
  bool from_arguments = false;  ///< values from the command line: CSV, no header lines
};

/// Opens `path` ("-" is stdin) through ctx.open; named as Context::display_name(path).
RowInput open_row_input(const std::string& path, Context& ctx);

/// One line of values from the command line, named "<args>": read as CSV without header lines,
/// and written as CSV unless --format (RowSink::open).
RowInput argument_input(std::string line);

/// The most numbers a row's rotation or its extra numbers can have (a 4x4 transform: 16).
inline constexpr size_t kMaxRowNumbers = 16;

/// The quaternion component ('w', 'x', 'y' or 'z') a header name (or JSON key) names, else 0.
/// Case-insensitive; a leading '#' and a trailing unit ("[]", "(s)") are ignored. Names of a
/// component: the bare letter (w, X), or the letter after a quaternion prefix, one of whose
/// parts split at '_', '.', '-' or ' ' is q, quat, quaternion or orientation (qw, q_w, quat.x,
/// q_RS_w, field.pose.orientation.z). Not tx, px, bwx, gyro_x.
char quaternion_component(std::string_view name);

/// What a layout rule sees of the first data row.
struct LayoutInput {
  const std::string& input;               ///< the input's name, for messages
  size_t line;                            ///< the first data row's line
  const std::vector<std::string>& names;  ///< the header's field names (or JSON keys)
  bool json_objects;                      ///< JSON objects: fields are named by their keys
  size_t field_count;                     ///< fields of the first data row
  size_t effective_count;                 ///< fields up to its last non-empty one
  const Representation& from;             ///< the rotation's representation (--from)
};

/// The fields of the rows of one input, fixed on the first data row.
struct RowLayout {
  static constexpr size_t npos = static_cast<size_t>(-1);
  size_t field_count = 0;             ///< fields of the first data row
  size_t effective_count = 0;         ///< ...up to its last non-empty one
  size_t first_line = 0;              ///< the first data row's line
  std::vector<size_t> rotation_cols;  ///< 0-based, in --from's order; empty: no rotation
  size_t time_col = npos;             ///< npos: no time field
  std::vector<size_t> number_cols;    ///< the extra numbers' fields, in RowSpec order
  /// --from with a transform's automatic rows decided (16 fields: 4x4, 12: 3x4).
  Representation from;
  /// The header's names (or JSON keys) name the fields of the rows: an output may rewrite them.
  bool names_fit = false;
};

/// Which fields of a row are what: the rules RowSource applies on the first data row. The
/// default rules (resolve_default_layout) are the stream subcommands':
/// - extra numbers (number_count > 0): number_columns, default the last number_count fields;
/// - the time (time = true): time_column (one field, index or name), default field 1;
/// - the rotation (rotation = true): rotation_columns (with --from's count; a transform with
///   automatic rows takes 16 or 12), default the last fields that are neither numbers nor the
///   time; with a time and no rotation_columns, exactly the fields after the time.
struct RowSpec {
  bool rotation = true;  ///< false: no rotation; Row::pose is the identity
  /// A --columns spec; empty: the default above. With a layout_rule, which reads its own, the
  /// spec the user gave (empty: none): JSON keys and header names then do not second-guess it.
  std::string rotation_columns;
  std::string rotation_option = "--columns";  ///< the option named in messages
  std::string from_option = "--from";         ///< the rotation's representation option, in messages

  bool time = false;                          ///< a time field (Row::time_text, time())
  std::string time_column;                    ///< empty: the first field
  std::string time_option = "--time-column";  ///< the option named in messages
  /// The unit the time is read in (units per second: 1 for s to 1e9 for ns), for the warning
  /// about a header that names another (check_time_unit); 0: no unit, no check.
  double time_units_per_second = 0.0;
  std::string time_unit_option = "--time-unit";  ///< the option that gives it, in messages

  int number_count = 0;                     ///< extra numbers read besides the rotation
  std::string number_columns;               ///< a --columns spec of them (see above)
  std::string number_option = "--columns";  ///< the option named in messages

  /// Every data row has as many fields as the first one ("expected 8 fields as in line 3, got
  /// 7"); false: a row only needs the fields the layout reads ("missing field").
  bool same_field_count = true;
  /// A JSON string holding a number ("1.5") is read as the number (diff, integrate, slerp);
  /// false: it is "not a number" (the stream subcommands).
  bool json_strings_are_numbers = false;

  /// A subcommand's own layout rules instead of the default ones (integrate's T,X,Y,Z, diff's
  /// optional time): called on the first data row; sets rotation_cols, time_col and
  /// number_cols of the layout. Throws UsageError for options that do not fit the input, or
  /// io::ParseError for a row that does not fit (the next data row tries again).
  std::function<void(const LayoutInput& input, RowLayout& layout)> layout_rule;
};

/// The rules of the stream subcommands (RowSpec's comment); what layout_rule replaces. Throws
/// UsageError for options that do not fit the input, io::ParseError for a row with too few
/// fields.
void resolve_default_layout(const RowSpec& spec, const LayoutInput& input, RowLayout& layout);

/// One record of an input after its headers: a data row or a comment. Reused from row to row
/// (nothing is allocated per row); its views are valid until the next call to next().
class Row {
 public:
  enum class Kind : std::uint8_t { data, comment };

  Row();
  ~Row();
  Row(Row&&) noexcept;
  Row& operator=(Row&&) noexcept;

  Kind kind = Kind::data;
  size_t line = 0;        ///< 1-based input line
  std::string_view text;  ///< a comment: the whole line; a data row: its text
  /// A data row: the raw text of every field (text formats: between delimiters; JSON: the
  /// value's JSON text, strings with their quotes), to pass through.
  std::span<const std::string_view> fields;

  /// decode(): the rotation as a pose (a transform's or pose's translation included); the
  /// identity without a rotation. A step may replace it.
  Pose pose;
  /// decode(): the time field without the quotes of a quoted CSV field or JSON string.
  std::string_view time_text;

  /// decode(): extra number j (RowLayout::number_cols[j]). A step may change it; an in-place
  /// sink writes it back to its field.
  double& number(size_t j) { return numbers_[j]; }
  double number(size_t j) const { return numbers_[j]; }
  size_t number_count() const { return number_count_; }
  std::span<double> numbers() { return {numbers_.data(), number_count_}; }

 private:
  friend class RowSource;
  friend class RowPrefetch;
  std::unique_ptr<io::Record> record_;
  std::array<double, kMaxRowNumbers> numbers_;
  size_t number_count_ = 0;
  /// A row read ahead (RowPrefetch): its block, holding what time() and decode() found on the
  /// worker thread, and its entry there.
  const PrefetchBlock* prefetched_ = nullptr;
  std::uint32_t prefetched_entry_ = 0;
};

class RowSource {
 public:
  /// Reads `input` with o.input_format (UsageError for an unknown one; CSV for arguments) and
  /// o.header_lines (none for arguments); decodes rotations with `from`, with o.strict turning
  /// decode warnings into errors. `o` is copied (a temporary is fine).
  RowSource(RowInput input, const CommonOptions& o, const Representation& from, RowSpec spec,
            Context& ctx);
  ~RowSource();
  RowSource(const RowSource&) = delete;
  RowSource& operator=(const RowSource&) = delete;

  /// The next data row or comment after the headers; false at the end of the input. Records
  /// before the layout is known (headers, and comments before the first good data row) are held
  /// instead. Throws io::ParseError for input the reader cannot read (binary data, malformed
  /// JSON); after an error it cannot read past, the next call returns false.
  bool next(Row& row);

  bool has_layout() const { return has_layout_; }
  /// Decides the layout on `row`, the first data row (RowSpec). Throws as
  /// resolve_default_layout.
  void resolve_layout(const Row& row);
  /// The layout (after resolve_layout).
  const RowLayout& layout() const { return layout_; }

  /// Decodes a data row with the layout: the field count (RowSpec::same_field_count), the
  /// rotation's and extra numbers (finite, else io::ParseError at their field), the rotation
  /// with the layout's --from (a correction is a warning "input:line: what", its repeats counted
  /// as "input: what" without the row's number; an invalid rotation, or any correction with
  /// --strict, is an error at the rotation's first field), the time text.
  /// Warnings go to `block` when given (a worker thread), else to ctx.diag. Thread-safe with a
  /// block: changes no member. A row read ahead (RowPrefetch) was decoded on the worker: without
  /// a block, its warnings are given now and its error thrown now, as decoding it here would.
  void decode(Row& row, BlockResult* block = nullptr) const;

  /// The check of decode's first step: the row has the first data row's field count
  /// (RowSpec::same_field_count), else io::ParseError "expected 8 fields as in line 3, got 7".
  void check_field_count(const Row& row) const;
  /// The time field of a data row read exactly. Throws io::ParseError at the time field with
  /// timestamp_error's message. Reads row.fields: usable before decode (a subcommand that
  /// reports a bad time before a bad rotation). A row read ahead returns (or throws) what the
  /// worker found.
  Timestamp time(const Row& row) const;
  /// Field `col` of a data row as text without the quotes of a quoted CSV field or JSON string
  /// (as Row::time_text), for messages before decode. Precondition: col < row.fields.size().
  std::string_view field_text(const Row& row, size_t col) const;
  /// Field `col` of a data row as a finite number ("empty field, expected a number", "'abc' is
  /// not a number", "'nan' is not a finite number", "missing field: the row has 3 fields").
  /// Reads row.fields: usable before decode, after resolve_layout.
  double number(const Row& row, size_t col) const;
  /// What a check of the header (this class's, or integrate's and fuse's gyroscope unit) found
  /// about the input's names, not about a row: a warning "<input>:<line>: <what>" at the names
  /// line (JSON: `row`'s line); with --strict an io::InputError "<input>:<line>: <what>
  /// (--strict)", which ends the run also with --skip-invalid.
  void header_warning(const Row& row, const std::string& what) const;
  /// An io::ParseError at `row`'s line and field `col` (RowLayout::npos: the whole row).
  [[noreturn]] void fail(const Row& row, size_t col, const std::string& what) const;

  /// How messages name field `col` (0-based): its 1-based index, or its key for JSON objects.
  std::string field_label(size_t col) const;
  const std::string& input_name() const;
  bool from_arguments() const { return from_arguments_; }
  /// The input is JSON or JSON Lines: raw fields are JSON text.
  bool is_json() const;
  /// The header named the time field's unit, another than the one it is read in, and the
  /// source warned (check_time_unit): a guess of the unit from the times would say it again.
  bool time_unit_warned() const { return time_unit_warned_; }
  /// The header's field names (or the keys of JSON objects); known after the first data row.
  const std::vector<std::string>& field_names() const;
  /// Field `col`'s name for a header that names the output's fields: its name, or where the
  /// names line leaves it empty that of a header line above it (io::RecordReader::field_title).
  std::string field_title(size_t col) const;

  /// A held header line or comment (see next()), in input order.
  struct HeldLine {
    bool header = false;  ///< a header line (not a comment)
    size_t line = 0;
    std::string text;
  };
  const std::vector<HeldLine>& held_lines() const { return held_; }
  /// The line of the header line that names the fields (0: none), known after the first data
  /// row, and its prefix ("#", "# " or ""), kept when the line is rewritten.
  size_t names_line() const;
  const std::string& names_prefix() const;
  /// The fields of a held header line above the names line, read as the names are (unquoted,
  /// trimmed), when the line splits into the rows' fields (trailing empty ones aside, as
  /// ";W;X;Y;Z;" over rows of 4): a grouped header's titles over their fields. Empty otherwise:
  /// a title of another shape, and any line of whitespace-separated input (whose names split
  /// by spaces, not into its fields) or JSON. After the first data row.
  std::vector<std::string> header_cells(std::string_view text) const;

  /// The options the source was made with (--skip-invalid, --threads, ...), and its context.
  const CommonOptions& options() const { return o_; }
  Context& context() const { return ctx_; }

  /// The output options of --format and --precision; without --format the input's format and
  /// delimiter (CSV stays CSV with its ';' or ','), or CSV for arguments. Known after the first
  /// data row. Throws UsageError for an unknown --format.
  io::OutputOptions output_options() const;

  /// Block-parallel reading after the first data row (text input only, not JSON): whole lines
  /// into `chunk`; false at the end of the input.
  bool read_block(std::string& chunk, size_t& first_line, size_t target_bytes = 1 << 18);
  /// Makes `row` the record of one line of a block (text formats, after the headers): a data
  /// row or a comment. Thread-safe. Throws io::ParseError for binary data.
  void classify(std::string_view line, size_t line_no, Row& row) const;
  /// A read can wait for bytes that are not there yet (a pipe, a terminal): reading ahead in
  /// blocks would hold rows back. False for a regular file and for values in memory.
  bool input_may_wait() const { return input_may_wait_; }

 private:
  /// The layout of the rows whose first data row is `rec` (RowSpec); throws as
  /// resolve_default_layout.
  RowLayout layout_of(const io::Record& rec) const;
  /// Header detection's data-row test: the layout fits `rec` and finds numbers in its rotation's
  /// fields and extra numbers' fields (without either: a time in its time field).
  bool is_data_row(const io::Record& rec) const;
  /// next() without the replacement of its errors by detection_error_.
  bool next_record(Row& row);
  /// Values on the command line are exactly the layout's fields (one rotation, or one vector):
  /// else io::ParseError "expected 3 numbers for euler:ZYX:deg, got 4 (...)".
  void check_argument_count(const RowLayout& layout) const;
  /// The header's names (or JSON keys) of the quaternion fields of a quat or pose --from name
  /// the components in another order than --from reads them (TUM's qx qy qz qw read as w
  /// first): a warning naming the fix (--from ...:xyzw, or --columns in --from's order); with
  /// --strict an io::InputError "<input>:<line>: ... (--strict)" at `row`'s line (about the
  /// header, not a row: it ends the run also with --skip-invalid).
  void check_quaternion_order(const Row& row) const;
  /// The header's names (or JSON keys) name one quaternion's four components in fields other
  /// than those a quat or pose --from reads by default (no --columns): the last fields, say a
  /// bias or a magnetometer after the orientation. A warning naming the fields and the fix
  /// (--columns qw,qx,qy,qz); with --strict an io::InputError as check_quaternion_order's.
  void check_quaternion_elsewhere(const Row& row) const;
  /// Whether the rounding of the rotation's fields as written (their last digits) explains
  /// decode's warning `d` about `values`, a normalized quaternion or a projected matrix (core's
  /// explained_by_rounding): then nothing is said (TUM RGB-D's 4-decimal quaternions).
  bool rounding_explains(const Row& row, std::span<const double> values,
                         const DecodeResult& d) const;
  /// The header's names (or JSON keys) of the angles of an euler, rotvec or axis-angle --from
  /// give the other unit than it reads ("yaw [deg]" read in radians): a warning naming the
  /// fields and the fix (--from euler:ZYX:deg); with --strict an io::InputError as
  /// check_quaternion_order's.
  void check_angle_unit(const Row& row) const;
  /// The header's names (or JSON keys) of the fields a matrix or transform --from reads name
  /// its entries (r11, R_12, m00, T14) in the other storage order (rotkit's matrix:col output,
  /// r11,r21,r31,..., read by --from matrix: every rotation inverted): a warning naming the fix
  /// (--from matrix:col); with --strict an io::InputError as check_quaternion_order's.
  void check_matrix_order(const Row& row) const;
  /// The header's names (or JSON keys) of the three angles of an euler --from are rotkit's for
  /// another sequence (Z1,Y2,X3 read by euler:XYZ: use --from euler:ZYX), or, for a Tait-Bryan
  /// one, roll, pitch and yaw (the angles about x, y and z) in another order than its axes
  /// (roll,pitch,yaw read by euler:ZYX, whose first angle is about Z: --columns yaw,pitch,roll,
  /// or the equivalent euler:xyz): a warning naming the fix; with --strict an io::InputError.
  void check_euler_names(const Row& row) const;
  /// check_euler_names for a sequence of one or two axes: a field named roll, pitch or yaw read as
  /// the angle about another axis (a yaw column read by euler:x).
  void check_short_euler_names(const Row& row) const;
  /// The header warning of both: "the header names the angle(s) LABELS but --from REP reads
  /// it/them as the angle(s) about X,Y,... (roll about X, ...)" and `fix`.
  void warn_angle_names(const Row& row, const std::vector<std::string>& labels,
                        const std::string& fix) const;
  /// The header's title of the time field names a unit (time_unit_of_name: "#timestamp [ns]",
  /// "Time (s)") other than the one the time is read in (RowSpec::time_units_per_second): a
  /// warning naming the fix (use --time-unit ns); with --strict an io::InputError. Returns
  /// whether it warned.
  bool check_time_unit(const Row& row) const;
  /// JSON objects without --columns are read by key: when the keys of the quaternion fields of
  /// a quat or pose --from name four distinct components (qx qy qz qw), the layout reads each
  /// component from the field its key names, whatever order --from gives.
  void read_quaternion_by_key();
  /// Field `col` as messages about the fields read name it: its header name (or JSON key), or
  /// its 1-based index.
  std::string header_label(size_t col) const;
  /// A --columns spec for fields `cols` by their names: each is a word (letters, digits, '_')
  /// that names one field only. Else a fix names them by 1-based indices.
  bool columns_by_name(const std::vector<size_t>& cols) const;
  /// Fields `cols` of a data row as finite numbers into `out` (decode's numbers): a field in
  /// range that is a plain number is read here, every other (missing, quoted, empty, not a
  /// finite number) by number(), which names the error.
  void read_numbers(const Row& row, const std::vector<size_t>& cols, double* out) const;

  std::unique_ptr<io::RecordReader> reader_;
  CommonOptions o_;
  RowSpec spec_;
  Context& ctx_;
  bool from_arguments_ = false;
  bool input_may_wait_ = true;
  bool has_layout_ = false;
  bool unquote_numbers_ =
      true;  ///< numbers may be quoted (text input, or json_strings_are_numbers)
  RowLayout layout_;
  /// 1 + the largest field index the layout reads (rotation and extra numbers; 0: none).
  size_t fields_read_ = 0;
  std::vector<HeldLine> held_;
  /// Header detection: the last usage error of the options on a line after a header line.
  mutable std::string detection_error_;
  /// The quaternion norm warning's addition for a norm more than kFarNorm off 1 (set by
  /// resolve_layout; empty for values on the command line, which choose no fields).
  std::string far_norm_hint_;
  bool time_unit_warned_ = false;  ///< time_unit_warned()
  bool check_turns_ = false;       ///< --from reads angles in radians: decode's check_turns
};

/// A quaternion norm further than this from 1 says the fields read are probably not a
/// quaternion (--columns picked other fields): the norm warning names them.
inline constexpr double kFarNorm = 0.1;

}  // namespace rotkit::cli
