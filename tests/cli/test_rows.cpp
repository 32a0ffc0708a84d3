// The row source and row sink (cli/row_source.hpp, cli/row_sink.hpp) through their API, the way
// the subcommands that drive them themselves use them: a time field read exactly, a
// subcommand's own layout rule, computed rows under the input's names line, poses from
// arguments, the gimbal-lock note.
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <catch2/catch.hpp>

#include "cli/row_pipeline.hpp"
#include "io/errors.hpp"

using namespace rotkit;
using namespace rotkit::cli;

namespace {

struct RowsContext {
  std::string out, err;
  io::OutputSink sink{&out};
  Diagnostics diag{&err};
  Context ctx{sink, diag};
};

RowInput text_input(const std::string& text, const std::string& name) {
  RowInput in;
  in.bytes = io::string_source(text);
  in.name = name;
  return in;
}

std::string parse_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const io::ParseError& e) {
    return e.located();
  }
  return "no error";
}

}  // namespace

TEST_CASE("row source: a time field read exactly, the rotation after it", "[rows]") {
  RowsContext r;
  RowSpec spec;
  spec.time = true;
  spec.json_strings_are_numbers = true;
  const Representation quat = resolve_representation("quat", false, "--from");
  RowSource source(text_input("# t,qw,qx,qy,qz\n1403636579758555648,1,0,0,0\n# gap\n"
                              "1403636579763555584,0,2,0,0\n",
                              "k.csv"),
                   CommonOptions{}, quat, spec, r.ctx);
  Row row;
  REQUIRE(source.next(row));
  REQUIRE(row.kind == Row::Kind::data);
  source.resolve_layout(row);
  CHECK(source.layout().time_col == 0);
  CHECK(source.layout().rotation_cols == std::vector<size_t>{1, 2, 3, 4});
  CHECK(source.layout().names_fit);
  REQUIRE(source.held_lines().size() == 1);
  CHECK(source.held_lines()[0].header);
  source.decode(row);
  const Timestamp first = source.time(row);
  CHECK(first.whole == 1403636579758555648);
  CHECK(row.time_text == "1403636579758555648");
  REQUIRE(source.next(row));
  CHECK(row.kind == Row::Kind::comment);
  CHECK(row.text == "# gap");
  REQUIRE(source.next(row));
  source.decode(row);
  // 4999936 ns later: exact, where the doubles of such stamps are 256 ns apart.
  CHECK(source.time(row).whole - first.whole == 4999936);
  CHECK(row.pose.rotation.x() == 1.0);  // normalized, with a warning at its line
  CHECK(r.err == "rotkit: warning: k.csv:4: quaternion norm 2 is not 1 (normalized)\n");
  CHECK_FALSE(source.next(row));
}

TEST_CASE("row source: a row with a time and too few rotation fields", "[rows]") {
  RowsContext r;
  RowSpec spec;
  spec.time = true;
  const Representation quat = resolve_representation("quat", false, "--from");
  RowSource source(text_input("0.5,1,0,0\n", "k.csv"), CommonOptions{}, quat, spec, r.ctx);
  Row row;
  REQUIRE(source.next(row));
  CHECK(parse_error([&] { source.resolve_layout(row); }) ==
        "k.csv:1: expected a time and 4 numbers for quat, got 4 fields");
  CHECK_FALSE(source.has_layout());
}

TEST_CASE("row source: a subcommand's own layout rule, rows of any length", "[rows]") {
  RowsContext r;
  RowSpec spec;
  spec.rotation = false;
  spec.same_field_count = false;
  spec.json_strings_are_numbers = true;
  spec.layout_rule = [](const LayoutInput& in, RowLayout& layout) {
    CHECK(in.field_count == 5);
    layout.time_col = 0;
    layout.number_cols = {2, 3, 4};  // a time and three rates, field 2 skipped
  };
  RowSource source(text_input("1,x,0.1,0.2,0.3\n2,x,0.4\n", "imu.csv"), CommonOptions{},
                   resolve_representation("quat", false, "--from"), spec, r.ctx);
  Row row;
  REQUIRE(source.next(row));
  source.resolve_layout(row);
  source.decode(row);
  REQUIRE(row.number_count() == 3);
  CHECK(row.number(0) == 0.1);
  CHECK(row.number(2) == 0.3);
  REQUIRE(source.next(row));
  CHECK(parse_error([&] { source.decode(row); }) ==
        "imu.csv:2:4: missing field: the row has 3 fields");
}

TEST_CASE("row sink: computed rows under the input's names line", "[rows]") {
  RowsContext r;
  CommonOptions o;
  RowSpec spec;
  spec.time = true;
  RowSource source(text_input("% a comment header\n#t,qw,qx,qy,qz\n0,1,0,0,0\n", "k.csv"), o,
                   resolve_representation("quat", false, "--from"), spec, r.ctx);
  Row row;
  REQUIRE(source.next(row));
  source.resolve_layout(row);
  RowSink sink(o, resolve_representation("rotvec", false, "--to"), r.ctx);
  sink.write_headers(source, {"t", "rx", "ry", "rz"}, HeaderLines::names_only);
  Pose half_turn;
  half_turn.rotation = Quat(0.0, 0.0, 0.0, 1.0);
  sink.encode(half_turn, "--times", 1);
  sink.begin_row();
  sink.text_field("0.5", false);
  sink.rotation_fields();
  sink.end_row();
  sink.finish();
  r.sink.flush();
  CHECK(r.out == "#t,rx,ry,rz\n0.5,0,0,3.141592653589793\n");
}

TEST_CASE("row sink: gimbal lock noted once, or an error with --strict", "[rows]") {
  const Representation zyx = resolve_representation("euler:ZYX", false, "--to");
  Pose pitch_up;
  pitch_up.rotation = Quat(std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0);
  {
    RowsContext r;
    CommonOptions o;
    RowSink sink(o, zyx, r.ctx);
    sink.open_arguments("q.csv");
    sink.write_pose(pitch_up, "q.csv", 1);
    sink.write_pose(pitch_up, "q.csv", 2);
    sink.finish();
    sink.finish();
    CHECK(r.err ==
          "rotkit: warning: q.csv: 2 rows at gimbal lock for euler:ZYX: third angle "
          "set to 0\n");
  }
  RowsContext r;
  CommonOptions o;
  o.strict = true;
  RowSink sink(o, zyx, r.ctx);
  sink.open_arguments();
  CHECK(parse_error([&] { sink.write_pose(pitch_up, "q.csv", 7); }) ==
        "q.csv:7: gimbal lock in euler:ZYX: the third angle is not determined");
}

TEST_CASE("as_decoded: a computed pose as its text would be read", "[rows]") {
  const Representation pose_rep = resolve_representation("pose", false, "--to");
  const Representation quat = resolve_representation("quat", false, "--to");
  Pose p;
  p.translation = Vec3(1.0, 2.0, 3.0);
  p.rotation = Quat(1.0 + 1e-12, 0.0, 0.0, 0.0);
  const Pose d = as_decoded(p, quat, "<args>", 1);
  CHECK(d.rotation.w() == 1.0);
  CHECK(d.translation == Vec3::Zero());  // a rotation-only output has no translation to read
  CHECK(as_decoded(p, pose_rep, "<args>", 1).translation == p.translation);
  p.translation.x() = std::numeric_limits<double>::infinity();
  CHECK(parse_error([&] { as_decoded(p, pose_rep, "<args>", 3, 1); }) ==
        "<args>:3:2: the result is not finite (it overflows the range of a double): its tx is "
        "inf");
  CHECK(as_decoded(p, quat, "<args>", 3, 1).translation == Vec3::Zero());
}

namespace {

/// The held header lines and the first data row's line and fields of `text` read with `spec`.
struct FirstRow {
  std::vector<std::string> headers;
  size_t line = 0;
  std::vector<std::string> fields;
};

FirstRow first_row(const std::string& text, RowSpec spec, const std::string& from = "quat",
                   const CommonOptions& o = CommonOptions{}) {
  RowsContext r;
  RowSource source(text_input(text, "in.csv"), o, resolve_representation(from, false, "--from"),
                   std::move(spec), r.ctx);
  Row row;
  FirstRow first;
  while (source.next(row))
    if (row.kind == Row::Kind::data) break;
  for (const auto& h : source.held_lines())
    if (h.header) first.headers.push_back(h.text);
  if (row.kind != Row::Kind::data || row.fields.empty()) return first;
  first.line = row.line;
  for (auto f : row.fields)
    first.fields.emplace_back(f);
  return first;
}

}  // namespace

TEST_CASE("header detection: numbers in the rotation's fields make the first data row",
          "[rows][headers]") {
  using V = std::vector<std::string>;
  {  // A row id before the rotation passes through; the header names it.
    const FirstRow f = first_row("id,qw,qx,qy,qz\nkf_0001,1,0,0,0\n", RowSpec{});
    CHECK(f.headers == V{"id,qw,qx,qy,qz"});
    CHECK(f.line == 2);
    CHECK(f.fields == V{"kf_0001", "1", "0", "0", "0"});
  }
  {  // NA, or nothing, in the first field.
    CHECK(first_row("NA,1,0,0,0\n", RowSpec{}).line == 1);
    CHECK(first_row(",1,0,0,0\n", RowSpec{}).line == 1);
    CHECK(first_row("\"NA\",\"1\",0,0,0\n", RowSpec{}).line == 1);  // quoted CSV numbers
  }
  {  // Too few fields for the representation: a header (the next line is the data).
    const FirstRow f = first_row("label,1,0\nx,1,0,0,0\n", RowSpec{});
    CHECK(f.headers == V{"label,1,0"});
    CHECK(f.line == 2);
  }
  {  // --columns by name: the names of the header before the candidate.
    RowSpec spec;
    spec.rotation_columns = "qw,qx,qy,qz";
    const FirstRow f = first_row("qw,qx,qy,qz,id\n1,0,0,0,kf_1\n", spec);
    CHECK(f.line == 2);
    const FirstRow g = first_row("id,qw,qx,qy,qz,note\nkf_1,1,0,0,0,ok\n", spec);
    CHECK(g.headers == V{"id,qw,qx,qy,qz,note"});
    CHECK(g.line == 2);
  }
  {  // A rotation field that is a word: a header line.
    const FirstRow f = first_row("a,b,c,d\nkf,1,x,0,0\n1,0,0,0\n", RowSpec{});
    CHECK(f.headers == V{"a,b,c,d", "kf,1,x,0,0"});
    CHECK(f.line == 3);
  }
  {  // A subcommand's own rule (integrate's time and three rates): the rates decide, and a word
     // in the time field is then a bad time, not a header.
    RowSpec spec;
    spec.rotation = false;
    spec.time = true;
    spec.number_count = 3;
    const FirstRow f = first_row("t,wx,wy,wz\nkf_0001,0.1,0,0\n", spec);
    CHECK(f.headers == V{"t,wx,wy,wz"});
    CHECK(f.line == 2);
  }
  {  // Only a time (slerp's --at): a time in the time field.
    RowSpec spec;
    spec.rotation = false;
    spec.time = true;
    CHECK(first_row("label\nkf\n", spec).line == 0);
    const FirstRow f = first_row("label\n\"1.5\"\n", spec);
    CHECK(f.line == 2);
  }
  {  // --header-lines N wins over the test.
    CommonOptions o;
    o.header_lines = 2;
    const FirstRow f = first_row("title\nkf_0000,1,0,0,0\nkf_0001,1,0,0,0\n", RowSpec{}, "quat", o);
    CHECK(f.headers == V{"title", "kf_0000,1,0,0,0"});
    CHECK(f.line == 3);
  }
}

TEST_CASE("header detection: no data rows after more than 3 header lines is an error",
          "[rows][headers]") {
  CHECK(parse_error([] { first_row("a\nb\nc\nd\n", RowSpec{}); }) ==
        "in.csv: no data rows: 4 lines read as headers; use --header-lines");
  CHECK(parse_error([] {
          first_row("#include <x>\n#include <y>\nint main() {\n}\n", RowSpec{});
        }) == "no error");  // two counted lines: an input without rows
  CHECK(first_row("a\nb\nc\n", RowSpec{}).headers.size() == 3);
}

TEST_CASE("a header name selected by name must name one field", "[rows][columns]") {
  const auto usage_error = [](const std::string& text, const std::string& columns) {
    RowsContext r;
    RowSpec spec;
    spec.rotation_columns = columns;
    RowSource source(text_input(text, "in.csv"), CommonOptions{},
                     resolve_representation("rotvec", false, "--from"), spec, r.ctx);
    Row row;
    try {
      while (source.next(row))
        if (row.kind == Row::Kind::data) source.resolve_layout(row);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // ahrs' header: X, Y, Z under each sensor.
  const std::string ahrs = "t;W;X;Y;Z;X;Y;Z;X;Y;Z\n0;1;0;0;0;0.1;0.2;0.3;1;2;3\n";
  CHECK(usage_error(ahrs, "X,Y,Z") ==
        "--columns: 'X' names 3 fields of the header, 3, 6 and 9: pick one by its 1-based index");
  CHECK(usage_error(ahrs, "6-8") == "no error");
  CHECK(usage_error("t,X,X\n0,1,2,3\n", "t,X,3") ==
        "--columns: 'X' names 2 fields of the header, 2 and 3: pick one by its 1-based index");
  // By a unit suffix too: "gx [rad/s]" twice.
  CHECK(usage_error("gx [rad/s],gx [deg/s],y,z\n1,2,3,4\n", "gx,y,z") ==
        "--columns: 'gx' names 2 fields of the header, 1 and 2: pick one by its 1-based index");
  // Found by the header detection on a row id line: the same error, not an echo.
  CHECK(usage_error("id,X,Y,Z,X\nkf,1,0,0,5\n", "X,Y,Z") ==
        "--columns: 'X' names 2 fields of the header, 2 and 5: pick one by its 1-based index");
  CHECK(usage_error("id,qw,qx,qy\nkf,1,0,0\n", "qww,qx,qy") ==
        "--columns: no field named 'qww' (fields: id, qw, qx, qy)");
}

TEST_CASE("quaternion_component: header names of a quaternion's components", "[rows][order]") {
  for (const char* w : {"qw", "QW", "q_w", "w", "W", "q_RS_w []", "#qw", "# q.w", "quat_w",
                        "quaternion.w", "field.pose.orientation.w", "qw (1)", " qw "})
    CHECK(quaternion_component(w) == 'w');
  CHECK(quaternion_component("qx") == 'x');
  CHECK(quaternion_component("q_RS_y []") == 'y');
  CHECK(quaternion_component("Z") == 'z');
  for (const char* other : {"tx", "px", "p_RS_R_x [m]", "bwx", "gyro_x", "vx", "timestamp(s)", "",
                            "qq", "ax", "rw", "#", "q"})
    CHECK(quaternion_component(other) == 0);
}

namespace {

// Reads `text` as --from `from` to its end; the warnings, or the error.
std::string read_all(const std::string& text, const std::string& from, bool strict = false,
                     RowSpec spec = RowSpec{}, const std::string& name = "in.csv") {
  RowsContext r;
  CommonOptions o;
  o.strict = strict;
  RowSource source(text_input(text, name), o, resolve_representation(from, false, "--from"),
                   std::move(spec), r.ctx);
  Row row;
  try {
    while (source.next(row)) {
      if (row.kind != Row::Kind::data) continue;
      if (!source.has_layout()) source.resolve_layout(row);
      source.decode(row);
    }
  } catch (const io::ParseError& e) {
    return r.err + "error: " + e.located();
  } catch (const io::InputError& e) {
    return r.err + "error: " + e.what();
  }
  return r.err;
}

}  // namespace

TEST_CASE("row source: a header naming the quaternion order against --from", "[rows][order]") {
  const std::string tum = "# timestamp(s) tx ty tz qx qy qz qw\n0 1 2 3 0 0 0 1\n1 1 2 3 0 0 1 0\n";
  RowSpec timed;
  timed.time = true;
  CHECK(read_all(tum, "pose", false, timed) ==
        "rotkit: warning: in.csv:1: the header names the quaternion fields qx,qy,qz,qw "
        "(x y z w) but --from pose reads them w x y z: use --from pose:xyzw, or --columns "
        "tx,ty,tz,qw,qx,qy,qz\n");
  CHECK(read_all(tum, "pose:xyzw", false, timed).empty());
  CHECK(read_all(tum, "pose", true, timed) ==
        "error: in.csv:1: the header names the quaternion fields qx,qy,qz,qw (x y z w) "
        "but --from pose reads them w x y z: use --from pose:xyzw, or --columns "
        "tx,ty,tz,qw,qx,qy,qz (--strict)");
  // EuRoC / TUM-VI names with units, w first: fits quat, not quat:xyzw; the option named is the
  // source's (a second input's --from-b, --columns-b).
  const std::string euroc = "#t [ns],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z []\n0,1,0,0,0\n";
  CHECK(read_all(euroc, "quat").empty());
  RowSpec b;
  b.from_option = "--from-b";
  b.rotation_option = "--columns-b";
  CHECK(read_all(euroc, "quat:xyzw", false, b) ==
        "rotkit: warning: in.csv:1: the header names the quaternion fields q_RS_w [],"
        "q_RS_x [],q_RS_y [],q_RS_z [] (w x y z) but --from-b quat:xyzw reads them x y z w: use "
        "--from-b quat, or --columns-b 3,4,5,2\n");
  // Another order than either: only --columns fixes it; duplicate names are picked by index.
  CHECK(read_all("id,qx,qw,qy,qz\na,0,1,0,0\n", "quat") ==
        "rotkit: warning: in.csv:1: the header names the quaternion fields qx,qw,qy,qz "
        "(x w y z) but --from quat reads them w x y z: use --columns qw,qx,qy,qz\n");
  // ahrs' W X Y Z (X, Y, Z repeated under each sensor) fits w first.
  RowSpec ahrs;
  ahrs.rotation_columns = "2-5";
  CHECK(read_all("t;W;X;Y;Z;X;Y;Z\n0;1;0;0;0;4;5;6\n", "quat", false, ahrs).empty());
  CHECK(read_all("t;X;Y;Z;W;X;Y;Z\n0;0;0;0;1;4;5;6\n", "quat", false, ahrs) ==
        "rotkit: warning: in.csv:1: the header names the quaternion fields X,Y,Z,W "
        "(x y z w) but --from quat reads them w x y z: use --from quat:xyzw, or --columns "
        "5,2,3,4\n");
  // Names that are not all four components: nothing to say.
  CHECK(read_all("a,b,c,d\n1,0,0,0\n", "quat").empty());
  CHECK(read_all("qx,qy,qz,s\n0,0,0,1\n", "quat").empty());
  // JSON keys picked by --columns: read in --from's order, so the keys warn.
  RowSpec picked;
  picked.rotation_columns = "1-4";
  CHECK(read_all("{\"qx\":0,\"qy\":0,\"qz\":0,\"qw\":1}\n", "quat", false, picked, "in.jsonl") ==
        "rotkit: warning: in.jsonl:1: the JSON keys name the quaternion fields qx,qy,qz,qw "
        "(x y z w) but --from quat reads them w x y z: use --from quat:xyzw, or --columns "
        "qw,qx,qy,qz\n");
}

TEST_CASE("row source: JSON objects without --columns read the quaternion by key",
          "[rows][order]") {
  // Reads the first data row of `text` as `from`: the warnings and the rotation (w x y z).
  const auto first = [](const std::string& text, const std::string& from, bool time) {
    RowsContext r;
    CommonOptions o;
    RowSpec spec;
    spec.time = time;
    RowSource source(text_input(text, "in.jsonl"), o, resolve_representation(from, false, "--from"),
                     std::move(spec), r.ctx);
    Row row;
    REQUIRE(source.next(row));
    source.resolve_layout(row);
    source.decode(row);
    const Quat& q = row.pose.rotation;
    return std::make_pair(
        r.err, std::array<double, 7>{q.w(), q.x(), q.y(), q.z(), row.pose.translation.x(),
                                     row.pose.translation.y(), row.pose.translation.z()});
  };
  // 0.6 0.8 is not its own conjugate or a permutation that reads as the same rotation.
  for (const char* from : {"quat", "quat:xyzw"}) {
    const auto [err, v] = first("{\"qx\":0,\"qy\":0.8,\"qz\":0,\"qw\":0.6}\n", from, false);
    CHECK(err.empty());
    CHECK(v[0] == Approx(0.6).margin(1e-15));
    CHECK(v[2] == Approx(0.8).margin(1e-15));
  }
  // TUM's order in a pose after a time, and keys in an order neither --from has.
  const auto [err, v] =
      first("{\"t\":1,\"tx\":1,\"ty\":2,\"tz\":3,\"qx\":0.8,\"qw\":0.6,\"qy\":0,\"qz\":0}\n",
            "pose", true);
  CHECK(err.empty());
  const std::array<double, 7> expected{0.6, 0.8, 0, 0, 1, 2, 3};
  for (size_t i = 0; i < 7; ++i)
    CHECK(v[i] == Approx(expected[i]).margin(1e-15));
  // Keys that do not name four components: by position, as before.
  const auto [err2, v2] = first("{\"a\":0.6,\"b\":0.8,\"c\":0,\"d\":0}\n", "quat", false);
  CHECK(err2.empty());
  CHECK(v2[0] == Approx(0.6).margin(1e-15));
  CHECK(v2[1] == Approx(0.8).margin(1e-15));
}

TEST_CASE("row source: a quaternion norm far from 1 names the fields read", "[rows][norm]") {
  // Within 0.1 of 1: the warning as it was.
  CHECK(read_all("qw,qx,qy,qz\n1.05,0,0,0\n", "quat") ==
        "rotkit: warning: in.csv:2: quaternion norm 1.05 is not 1 (normalized)\n");
  CHECK(read_all("vx,vy,vz,bwx\n0.1,0.04,0.02,0.01\n", "quat") ==
        "rotkit: warning: in.csv:2: quaternion norm 0.11 is not 1 (normalized); far from 1, "
        "so fields vx,vy,vz,bwx are probably not a quaternion: pick its fields with --columns\n");
  // Fields the header names as the quaternion's: the data is wrong, not the fields.
  CHECK(read_all("qw,qx,qy,qz\n0.1,0.04,0.02,0.01\n", "quat") ==
        "rotkit: warning: in.csv:2: quaternion norm 0.11 is not 1 (normalized)\n");
  // Without a header: 1-based indices; a pose: its quaternion's fields; a second input's option.
  RowSpec b;
  b.rotation_option = "--columns-b";
  CHECK(read_all("5,6,7,2,0,0,0\n", "pose", false, b) ==
        "rotkit: warning: in.csv:1: quaternion norm 2 is not 1 (normalized); far from 1, so "
        "fields 4,5,6,7 are probably not a quaternion: pick its fields with --columns-b\n");
  CHECK(read_all("2,0,0,0\n", "quat", true) ==
        "error: in.csv:1:1: quaternion norm 2 is not 1 (--strict); far from 1, so fields 1,2,3,4 "
        "are probably not a quaternion: pick its fields with --columns");
}
