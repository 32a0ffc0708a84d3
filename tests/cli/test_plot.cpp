// cli: rotkit plot and the --plot options of ape, rpe, diff and integrate, through the real main
// path (run_rotkit): what is drawn (series, legend names, labels), where it goes, and the errors.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include "support/output_rows.hpp"
#include "support/run_rotkit.hpp"

using namespace rotkit::testing;

namespace {

bool has_text(const std::string& svg, const std::string& text) {
  return svg.find(">" + text + "</text>") != std::string::npos;
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A scratch folder for files the runs write, removed at the end of the test.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    path = std::filesystem::temp_directory_path() /
           ("rotkit_plot_" + std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

const std::string kAngles =
    "t,roll_deg,pitch_deg,yaw_deg\n"
    "0,1,2,3\n"
    "0.5,2,1,4\n"
    "1,3,0,5\n";

/// A TUM trajectory: a quarter circle of radius 1, the orientation the identity.
std::string tum(double dx, int rows) {
  std::string s = "# timestamp tx ty tz qx qy qz qw\n";
  for (int i = 0; i < rows; ++i) {
    const double a = 1.5 * i / (rows - 1);
    s += std::to_string(100.0 + 0.1 * i) + " " + std::to_string(std::cos(a) + dx * (i % 2)) + " " +
         std::to_string(std::sin(a)) + " 0 0 0 " + std::to_string(std::sin(0.01 * i)) + " " +
         std::to_string(std::cos(0.01 * i)) + "\n";
  }
  return s;
}

}  // namespace

TEST_CASE("plot: every numeric field after the first, named by the header", "[plot]") {
  const auto r = run_rotkit({"plot", "a.csv", "-o", "-"}, Files{{"a.csv", kAngles}});
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  CHECK(count_of(r.out, "class=\"series\"") == 3);
  CHECK(has_text(r.out, "roll_deg"));
  CHECK(has_text(r.out, "yaw_deg"));
  CHECK(has_text(r.out, "roll, pitch, yaw [deg]"));  // the common unit
  CHECK(has_text(r.out, "t"));
  CHECK(has_text(r.out, "a.csv"));  // the title
  // Without -o, to stdout when it is not a terminal: the same bytes.
  CHECK(run_rotkit({"plot", "a.csv"}, Files{{"a.csv", kAngles}}).out == r.out);
}

TEST_CASE("plot: --columns, --x-index, --every, labels and size", "[plot]") {
  const Files files{{"a.csv", kAngles}};
  auto r = run_rotkit({"plot", "--columns", "yaw_deg", "a.csv"}, files);
  REQUIRE(r.status == 0);
  CHECK(count_of(r.out, "class=\"series\"") == 1);
  CHECK(has_text(r.out, "yaw [deg]"));
  r = run_rotkit({"plot", "--columns", "2-3", "--x-index", "--title", "T & U", "--xlabel", "n",
                  "--ylabel", "v", "--size", "640x300", "a.csv"},
                 files);
  REQUIRE(r.status == 0);
  CHECK(count_of(r.out, "class=\"series\"") == 2);
  CHECK(has_text(r.out, "T &amp; U"));
  CHECK(has_text(r.out, "n"));
  CHECK(has_text(r.out, "v"));
  CHECK(r.out.find("width=\"640\" height=\"300\"") != std::string::npos);
  // --every 2 keeps rows 0 and 2: two points per line.
  r = run_rotkit({"plot", "--every", "2", "--columns", "2", "a.csv"}, files);
  REQUIRE(r.status == 0);
  const size_t at = r.out.find("class=\"series\"");
  const size_t points = r.out.find("points=\"", at) + 8;
  CHECK(count_of(r.out.substr(points, r.out.find('"', points) - points), ",") == 2);
}

TEST_CASE("plot: several files overlay, named by file; Unix times from the first", "[plot]") {
  const Files files{{"dir/a.csv", "t,x_m\n1700000000,1\n1700000010,2\n"},
                    {"b.csv", "t,x_m\n1700000000,2\n1700000010,0\n"}};
  const auto r = run_rotkit({"plot", "dir/a.csv", "b.csv"}, files);
  REQUIRE(r.status == 0);
  CHECK(has_text(r.out, "a.csv"));
  CHECK(has_text(r.out, "b.csv"));
  CHECK(has_text(r.out, "x [m]"));
  CHECK(has_text(r.out, "t since 1700000000"));
  CHECK(has_text(r.out, "10"));  // a tick at 10 s, not 1700000010
  CHECK(r.out.find("1.7e+09") == std::string::npos);
  // One time line: b.csv starting 5 s later ends 5 s later.
  const auto later =
      run_rotkit({"plot", "dir/a.csv", "c.csv"},
                 Files{files.begin()->first == "b.csv" ? *std::next(files.begin()) : *files.begin(),
                       {"c.csv", "t,x_m\n1700000005,2\n1700000015,0\n"}});
  REQUIRE(later.status == 0);
  CHECK(has_text(later.out, "14"));  // 0..15 s: ticks every 2 s
  // ns in the header: drawn in seconds.
  const auto ns = run_rotkit(
      {"plot", "-"}, Files{{"-", "#timestamp [ns],w [rad]\n0,1\n2000000000,2\n4000000000,0\n"}});
  REQUIRE(ns.status == 0);
  CHECK(has_text(ns.out, "timestamp [s]"));
  CHECK(has_text(ns.out, "4.0"));
}

TEST_CASE("plot: JSON Lines and gaps", "[plot]") {
  const auto r = run_rotkit({"plot", "-"},
                            Files{{"-",
                                   "{\"t\":0,\"a\":1}\n{\"t\":1,\"a\":null}\n{\"t\":2,\"a\":3}\n"
                                   "{\"t\":3,\"a\":4}\n"}});
  REQUIRE(r.status == 0);
  CHECK(count_of(r.out, "class=\"series\"") == 2);  // the null breaks the line
}

TEST_CASE("plot: bad input is an error naming it (exit 1)", "[plot]") {
  auto r = run_rotkit({"plot", "a.csv"}, Files{{"a.csv", "t,name\n1,abc\n2,def\n"}});
  CHECK(r.status == 1);
  CHECK(error_message(r) ==
        "a.csv:2: no numeric field to plot after the first (x) field; give "
        "--columns");
  r = run_rotkit({"plot", "a.csv"}, Files{{"a.csv", "t,a,b\n1,nan,1\n2,nan,2\n"}});
  CHECK(r.status == 1);
  CHECK(error_message(r) == "a.csv: a is nan or empty on every row: nothing to plot");
  r = run_rotkit({"plot", "a.csv"}, Files{{"a.csv", "t,a\n1,2\n"}});
  CHECK(r.status == 1);
  CHECK(error_message(r) == "a.csv: 1 data row: a plot needs at least two");
  r = run_rotkit({"plot", "a.csv"}, Files{{"a.csv", "t,a\n1,2\n2,x\n"}});
  CHECK(r.status == 1);
  CHECK(error_message(r) == "a.csv:3:2: 'x' is not a number");
  r = run_rotkit({"plot", "a.csv", "-o", "/nonexistent/dir/out.svg"}, Files{{"a.csv", kAngles}});
  CHECK(r.status == 1);
  CHECK(error_message(r) == "cannot write /nonexistent/dir/out.svg: No such file or directory");
  CHECK(r.out.empty());
}

TEST_CASE("plot: no -o when stdout is a terminal is a usage error (exit 2)", "[plot]") {
  const auto r = run_rotkit({"plot", "a.csv"}, Files{{"a.csv", kAngles}}, Terminals{true, false});
  CHECK(r.status == 2);
  CHECK(error_message(r).starts_with("plot: give -o OUT.svg"));
  CHECK(r.out.empty());
  // -o - writes there anyway.
  CHECK(run_rotkit({"plot", "-o", "-", "a.csv"}, Files{{"a.csv", kAngles}}, Terminals{true, false})
            .status == 0);
  CHECK(run_rotkit({"plot", "--size", "80x50", "a.csv"}, Files{{"a.csv", kAngles}}).status == 2);
  CHECK(run_rotkit({"plot", "--columns", "9-12", "a.csv"}, Files{{"a.csv", kAngles}}).status == 2);
}

TEST_CASE("plot --traj: positions on a plane, equal axes, ends marked", "[plot]") {
  const Files files{{"ref.txt", tum(0.0, 20)}, {"est.txt", tum(0.02, 20)}};
  auto r = run_rotkit({"plot", "--traj", "ref.txt", "est.txt"}, files);
  REQUIRE(r.status == 0);
  CHECK(count_of(r.out, "class=\"series\"") == 2);
  CHECK(count_of(r.out, "<circle") == 3);  // two starts and the legend's
  CHECK(has_text(r.out, "x [m]"));
  CHECK(has_text(r.out, "y [m]"));
  r = run_rotkit({"plot", "--traj", "--plane", "xz", "ref.txt"}, files);
  REQUIRE(r.status == 0);
  CHECK(has_text(r.out, "z [m]"));
  r = run_rotkit({"plot", "--traj", "--from", "quat", "--columns", "2-5", "ref.txt"}, files);
  CHECK(r.status == 2);
  CHECK(error_message(r).find("has no position") != std::string::npos);
}

TEST_CASE("ape and rpe --plot, --plot-map: errors over time with statistics, the map", "[plot]") {
  TempDir dir;
  const Files files{{"ref.txt", tum(0.0, 30)}, {"est.txt", tum(0.02, 30)}};
  const std::string plot = dir.file("ape.svg"), map = dir.file("map.svg");
  const auto r = run_rotkit(
      {"ape", "--summary", "--plot", plot, "--plot-map", map, "ref.txt", "est.txt"}, files);
  REQUIRE(r.status == 0);
  const std::string over_time = read_file(plot);
  CHECK(count_of(over_time, "class=\"series\"") == 4);  // the errors, mean, median, RMSE
  CHECK(over_time.find(">mean 0.01</text>") != std::string::npos);
  CHECK(over_time.find(">RMSE 0.01414</text>") != std::string::npos);
  CHECK(has_text(over_time, "ape_trans [m]"));
  CHECK(has_text(over_time, "APE of est.txt against ref.txt"));
  const std::string drawn_map = read_file(map);
  CHECK(count_of(drawn_map, "class=\"colour-bar\"") == 1);
  CHECK(count_of(drawn_map, "class=\"mapped\"") >= 2);
  CHECK(has_text(drawn_map, "REF"));
  CHECK(has_text(drawn_map, "EST"));
  const auto rpe = run_rotkit({"rpe", "--plot", dir.file("rpe.svg"), "ref.txt", "est.txt"}, files);
  REQUIRE(rpe.status == 0);
  CHECK(has_text(read_file(dir.file("rpe.svg")), "rpe_trans [m]"));
  CHECK(run_rotkit({"ape", "--plot", "-", "ref.txt", "est.txt"}, files).status == 2);
  CHECK(run_rotkit({"rpe", "--kitti", "--plot", plot, "ref.txt", "est.txt"}, files).status == 2);
}

TEST_CASE("rpe --rpg --plot: a box per sub-trajectory length of the metric chosen", "[plot]") {
  TempDir dir;
  std::string ref, est;
  for (int k = 0; k < 50; ++k) {
    ref += fmt::format("{} {} {} 0 0 0 0 1\n", k, 0.1 * k, 0.002 * k * k);
    est += fmt::format("{} {} {} 0 0 0 0 1\n", k, 0.11 * k, 0.002 * k * k + 0.01 * (k % 3));
  }
  const Files files{{"ref.txt", ref}, {"est.txt", est}};
  const std::string plot = dir.file("boxes.svg");
  const auto r = run_rotkit({"rpe", "--rpg", "--summary", "--lengths", "1,2,3", "--plot-metric",
                             "trans_perc", "--plot", plot, "ref.txt", "est.txt"},
                            files);
  REQUIRE(r.status == 0);
  const std::string svg = read_file(plot);
  // Each box: its rectangle, the median, two whiskers and their two caps.
  CHECK(count_of(svg, "class=\"series\"") == 6 * 3);
  CHECK(has_text(svg, "trans_perc [%]"));
  CHECK(has_text(svg, "sub-trajectory length [m]"));
  CHECK(has_text(svg, "relative error (rpg) of est.txt against ref.txt"));
  CHECK(run_rotkit({"rpe", "--rpg", "--plot", "-", "ref.txt", "est.txt"}, files).status == 2);
}

TEST_CASE("diff and integrate --plot: what they write, over time", "[plot]") {
  TempDir dir;
  const Files files{{"ref.txt", tum(0.0, 30)}, {"est.txt", tum(0.02, 30)}};
  auto r = run_rotkit({"diff", "--degrees", "--from", "quat:xyzw", "--columns", "5-8",
                       "--columns-b", "5-8", "--plot", dir.file("d.svg"), "ref.txt", "est.txt"},
                      files);
  REQUIRE(r.status == 0);
  const std::string diff = read_file(dir.file("d.svg"));
  CHECK(has_text(diff, "angle [deg]"));
  CHECK(count_of(diff, "class=\"series\"") == 1);
  const Files gyro{{"g.csv", "t,wx,wy,wz\n0,0,0,1\n0.1,0,0,1\n0.2,0,0,1\n0.3,0,0,1\n"}};
  r = run_rotkit({"integrate", "--plot", dir.file("i.svg"), "-i", "g.csv"}, gyro);
  REQUIRE(r.status == 0);
  std::string integ = read_file(dir.file("i.svg"));
  CHECK(count_of(integ, "class=\"series\"") == 3);
  CHECK(has_text(integ, "ZYX Euler angles [deg]"));
  CHECK(has_text(integ, "Z1 [deg]"));
  r = run_rotkit(
      {"integrate", "--plot", dir.file("i.svg"), "--plot-euler", "xyz:rad", "-i", "g.csv"}, gyro);
  REQUIRE(r.status == 0);
  integ = read_file(dir.file("i.svg"));
  CHECK(has_text(integ, "xyz Euler angles [rad]"));
  r = run_rotkit({"integrate", "--plot", dir.file("i.svg"), "--plot-euler", "ZZX", "-i", "g.csv"},
                 gyro);
  CHECK(r.status == 2);
}

TEST_CASE("fuse --plot: the orientation written, as Euler angles over time", "[plot]") {
  TempDir dir;
  // At rest, level, turning about z at 1 rad/s: yaw grows, roll and pitch stay near 0.
  std::string imu = "t,gx,gy,gz,ax,ay,az\n";
  for (int k = 0; k <= 20; ++k)
    imu += fmt::format("{},0,0,1,0,0,9.81\n", 0.05 * k);
  const Files files{{"imu.csv", imu}};
  auto r = run_rotkit({"fuse", "--plot", dir.file("f.svg"), "-i", "imu.csv"}, files);
  REQUIRE(r.status == 0);
  const std::string svg = read_file(dir.file("f.svg"));
  CHECK(count_of(svg, "class=\"series\"") == 3);
  CHECK(has_text(svg, "ZYX Euler angles [deg]"));
  CHECK(has_text(svg, "t [s] since 0"));
  r = run_rotkit({"fuse", "--plot", dir.file("f.svg"), "--plot-euler", "ZZX", "-i", "imu.csv"},
                 files);
  CHECK(r.status == 2);
  r = run_rotkit({"fuse", "--plot", "-", "-i", "imu.csv"}, files);
  CHECK(r.status == 2);
}
