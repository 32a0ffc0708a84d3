// rotkit ape and rpe through the real main path: every case of tests/reference/ape_reference.json
// (an independent numpy implementation, gen_ape_reference.py) per pair and summarized, the
// association, alignment and pair errors, and the messages of bad input.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "io/line_reader.hpp"
#include "io/number.hpp"
#include "support/random.hpp"
#include "support/reference.hpp"
#include "support/run_rotkit.hpp"
#include "support/test_size.hpp"

using rotkit::testing::error_message;
using rotkit::testing::Files;
using rotkit::testing::Run;
using rotkit::testing::run_rotkit;

namespace {

const Files& reference_inputs() {
  static const Files files = {{"ref.txt", rotkit::testing::reference_text("trajectories/ref.txt")},
                              {"est.txt", rotkit::testing::reference_text("trajectories/est.txt")}};
  return files;
}

/// gen_rpg_reference.py's pair in rpg_trajectory_evaluation's file names' TUM layout.
const Files& rpg_inputs() {
  static const Files files = {
      {"gt.txt", rotkit::testing::reference_text("rpg/stamped_groundtruth.txt")},
      {"est.txt", rotkit::testing::reference_text("rpg/stamped_traj_estimate.txt")}};
  return files;
}

/// The rows of a space-separated output after its header line: fields as text.
std::vector<std::vector<std::string>> text_rows_of(const std::string& out) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line[0] == 'c') continue;  // "# timestamp", "count"
    std::istringstream fields(line);
    std::vector<std::string> row;
    for (std::string f; fields >> f;)
      row.push_back(f);
    rows.push_back(row);
  }
  return rows;
}

/// The rows after the header line of a run that succeeded (a --summary table's), fields as text.
std::vector<std::vector<std::string>> table_rows(const Run& run) {
  REQUIRE(run.status == 0);
  return text_rows_of(run.out.substr(run.out.find('\n') + 1));
}

double number(const std::string& text) {
  double x = 0.0;
  REQUIRE(rotkit::io::parse_double(text, x));
  return x;
}

/// Agreement to 1e-12 relative, or `absolute` for errors near zero (--align origin makes the
/// first pair's error zero up to rounding).
bool close(double got, double expected, double absolute = 1e-14) {
  return std::abs(got - expected) <= 1e-12 * std::abs(expected) + absolute;
}

/// A run that fails with `status` and the message `message` (error_message's: the text after
/// "rotkit: error: ").
void check_fails(const Run& run, int status, const std::string& message) {
  CHECK(run.status == status);
  CHECK(error_message(run) == message);
}

std::string tum_row(double t, double x, double y, double z) {
  return fmt::format("{} {} {} {} 0 0 0 1\n", t, x, y, z);
}

/// Runs every case of a reference file in ape_reference.json's layout: the rows (REF's time byte
/// for byte, the error to 1e-12 relative or `absolute`) and, with --summary, the statistics.
void check_reference_cases(const nlohmann::json& doc, double absolute = 1e-14) {
  for (const nlohmann::json& c : doc["cases"]) {
    const std::vector<std::string> args = c["args"].get<std::vector<std::string>>();
    INFO(fmt::format("rotkit {}", fmt::join(args, " ")));
    const Run rows = run_rotkit(args, reference_inputs());
    REQUIRE(rows.status == 0);
    const std::vector<std::vector<std::string>> got = text_rows_of(rows.out);
    const nlohmann::json& expected = c["rows"];
    REQUIRE(got.size() == expected.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      REQUIRE(got[k].size() == 2);
      CHECK(got[k][0] == expected[k][0].get<std::string>());  // REF's time, byte for byte
      CHECK(close(number(got[k][1]), expected[k][1].get<double>(), absolute));
    }
    std::vector<std::string> summary_args = args;
    summary_args.insert(summary_args.begin() + 1, "--summary");
    const Run summary = run_rotkit(summary_args, reference_inputs());
    REQUIRE(summary.status == 0);
    CHECK(summary.out.substr(0, summary.out.find('\n')) ==
          "count rmse mean median std min max sse");
    const std::vector<std::vector<std::string>> s = text_rows_of(summary.out);
    REQUIRE(s.size() == 1);
    REQUIRE(s[0].size() == 8);
    const nlohmann::json& e = c["summary"];
    CHECK(s[0][0] == std::to_string(e["count"].get<int>()));
    const char* keys[] = {"rmse", "mean", "median", "std", "min", "max", "sse"};
    for (int i = 0; i < 7; ++i)
      CHECK(close(number(s[0][i + 1]), e[keys[i]].get<double>(), absolute));
  }
}

}  // namespace

TEST_CASE("ape, rpe: every reference case, per pair and summarized", "[ape][reference]") {
  const nlohmann::json& doc = rotkit::testing::reference("ape_reference.json");
  REQUIRE(doc["cases"].size() >= 20);
  check_reference_cases(doc);
}

TEST_CASE(
    "ape, rpe --project-to-plane, --relation dist and dist_ratio, --t-start, --downsample, "
    "--motion-filter, --change-unit: evo's own figures (gen_evo_reference.py)",
    "[ape][reference]") {
  const nlohmann::json& doc = rotkit::testing::reference("evo_reference.json");
  REQUIRE(doc["cases"].size() == 29);
  // evo's angles come from rotation matrices (so3_log), rotkit's from quaternions: small angles
  // in degrees differ by up to 2.8e-14 (5e-16 rad). dist_ratio divides a difference of two
  // distances, |d_ref| - |d_est|, by |d_ref|: where they nearly cancel (1.4e-5 of 0.05 m) the
  // positions' last bits (1e-15 m after the alignment) give 2e-12 %.
  nlohmann::json ratio = doc, others = doc;
  ratio["cases"] = others["cases"] = nlohmann::json::array();
  for (const nlohmann::json& c : doc["cases"]) {
    const auto args = c["args"].get<std::vector<std::string>>();
    const bool is_ratio = std::find(args.begin(), args.end(), "dist_ratio") != args.end();
    (is_ratio ? ratio : others)["cases"].push_back(c);
  }
  CHECK(ratio["cases"].size() == 4);
  check_reference_cases(others, 1e-13);
  check_reference_cases(ratio, 1e-11);
}

TEST_CASE("ape -v prints the alignment of the reference's sim3 case", "[ape]") {
  const Run run = run_rotkit({"ape", "-v", "--align", "sim3", "--summary", "ref.txt", "est.txt"},
                             reference_inputs());
  REQUIRE(run.status == 0);
  const nlohmann::json& doc = rotkit::testing::reference("ape_reference.json");
  const nlohmann::json& sim3 = doc["cases"][2];
  REQUIRE(sim3["args"][2] == "sim3");
  CHECK(run.err.find("rotkit: 207 pairs matched (220 rows of REF, 217 of EST)") !=
        std::string::npos);
  const std::string scale_line = "rotkit:   s = ";
  const std::size_t at = run.err.find(scale_line);
  REQUIRE(at != std::string::npos);
  const std::string scale =
      run.err.substr(at + scale_line.size(), run.err.find('\n', at) - at - scale_line.size());
  CHECK(close(number(scale), sim3["alignment"]["scale"].get<double>()));
}

TEST_CASE("ape: a header names the time and the error; CSV stays CSV", "[ape]") {
  const Files files = {{"ref.csv", "#t,x,y,z,qx,qy,qz,qw\n0.0,0,0,0,0,0,0,1\n0.1,1,0,0,0,0,0,1\n"},
                       {"est.csv", "0.002,0,0,0.5,0,0,0,1\n0.1,1,0,0,0,0,0,1\n"}};
  const Run run = run_rotkit({"ape", "ref.csv", "est.csv"}, files);
  REQUIRE(run.status == 0);
  CHECK(run.out == "#t,ape_trans\n0.0,0.5\n0.1,0\n");
}

TEST_CASE("ape: EuRoC nanoseconds against a TUM estimate in seconds", "[ape]") {
  const Files files = {
      {"gt.csv",
       "#timestamp [ns],x,y,z,qw,qx,qy,qz,vx\n1403636579758555648,1,2,3,1,0,0,0,9\n"
       "1403636579763555584,1,2,4,1,0,0,0,9\n"},
      {"est.txt", "1403636579.758556 1 2 3 0 0 0 1\n1403636579.763556 1 2 3 0 0 0 1\n"}};
  const Run run = run_rotkit({"ape", "--time-unit", "ns", "--time-unit-b", "s", "--from", "pose",
                              "--columns", "2-8", "--max-dt", "0.001", "gt.csv", "est.txt"},
                             files);
  REQUIRE(run.status == 0);
  CHECK(run.out == "#timestamp [ns],ape_trans\n1403636579758555648,0\n1403636579763555584,1\n");
  // The same files without the units: no pair, and a message that says why.
  const Run mixed =
      run_rotkit({"ape", "--from", "pose", "--columns", "2-8", "gt.csv", "est.txt"}, files);
  CHECK(mixed.status == 1);
  CHECK(error_message(mixed) ==
        "est.txt: no pose of est.txt is within --max-dt 0.01 s of a pose of gt.csv (--offset 0 "
        "s): gt.csv spans 1403636579758555648 to 1403636579763555584 s, est.txt spans "
        "1403636579.758556 to 1403636579.763556 s; the times look like different units: give "
        "each its unit, e.g. --time-unit ns --time-unit-b s");
}

TEST_CASE("ape, rpe: bad input is an error that says what and where", "[ape]") {
  std::string line3;
  for (int k = 0; k < 5; ++k)
    line3 += tum_row(k, k, 2 * k, 3 * k);  // all on one line
  std::string plane;
  for (int k = 0; k < 5; ++k)
    plane += tum_row(k, k, k * k, 0);
  const Files files = {
      {"line.txt", line3},
      {"plane.txt", plane},
      {"two.txt", tum_row(0, 0, 0, 0) + tum_row(1, 1, 1, 0)},
      {"back.txt", tum_row(0, 0, 0, 0) + tum_row(2, 1, 1, 0) + tum_row(1, 0, 0, 0)},
      {"repeat.txt", tum_row(0, 0, 0, 0) + tum_row(0, 1, 0, 0) + tum_row(1, 1, 1, 0)},
      {"late.txt", tum_row(100, 0, 0, 0)}};
  const Run back = run_rotkit({"ape", "plane.txt", "back.txt"}, files);
  CHECK(back.status == 1);
  CHECK(error_message(back) == "back.txt:3:1: time 1 is before the previous row's (line 2)");
  const Run repeat = run_rotkit({"ape", "plane.txt", "repeat.txt"}, files);
  CHECK(repeat.status == 0);
  CHECK(repeat.err ==
        "rotkit: warning: repeat.txt:2: 1 repeated time kept (a time equal to the previous "
        "row's)\n");
  const Run few = run_rotkit({"ape", "--align", "se3", "plane.txt", "two.txt"}, files);
  CHECK(few.status == 1);
  CHECK(error_message(few) == "two.txt: se3 alignment needs at least 3 matched pairs, got 2");
  const Run degenerate = run_rotkit({"ape", "--align", "sim3", "line.txt", "line.txt"}, files);
  CHECK(degenerate.status == 1);
  CHECK(error_message(degenerate) ==
        "line.txt: sim3 alignment: the 5 matched positions are degenerate (all equal or on one "
        "line): the alignment is not determined");
  CHECK(run_rotkit({"ape", "--align", "se3", "plane.txt", "plane.txt"}, files).status == 0);
  const Run none = run_rotkit({"ape", "plane.txt", "late.txt"}, files);
  CHECK(none.status == 1);
  CHECK(error_message(none) ==
        "late.txt: no pose of late.txt is within --max-dt 0.01 s of a pose of plane.txt "
        "(--offset 0 s): plane.txt spans 0 to 4 s, late.txt spans 100 to 100 s");
  const Run far = run_rotkit({"rpe", "--delta", "9", "plane.txt", "plane.txt"}, files);
  CHECK(far.status == 1);
  CHECK(error_message(far).rfind("plane.txt: --delta 9 frames yields no pair of poses: plane.txt "
                                 "has 5 matched poses, a path of ",
                                 0) == 0);
  CHECK(run_rotkit({"ape", "--align", "affine", "plane.txt", "plane.txt"}, files).status == 2);
  CHECK(run_rotkit({"rpe", "--delta", "1.5", "plane.txt", "plane.txt"}, files).status == 2);
  CHECK(
      run_rotkit({"rpe", "--delta", "200", "--delta-unit", "deg", "plane.txt", "plane.txt"}, files)
          .status == 2);
  CHECK(run_rotkit({"ape", "plane.txt"}, files).status == 2);
  CHECK(run_rotkit({"ape", "-", "-"}, files).status == 2);
}

TEST_CASE("rpe: time deltas are exact decimals; pairs by REF", "[ape][rpe]") {
  std::string ref, est;
  for (int k = 0; k < 7; ++k) {
    ref += fmt::format("0.{} {} 0 0 0 0 0 1\n", k, k);
    est += fmt::format("0.{} {} 0 0 0 0 0 1\n", k, k * 1.5);
  }
  const Files files = {{"ref.txt", ref}, {"est.txt", est}};
  // Pairs (0, 0.3) and (0.3, 0.6): REF moves 3, EST 4.5: an error of 1.5 each.
  const Run run =
      run_rotkit({"rpe", "--delta", "0.3", "--delta-unit", "s", "ref.txt", "est.txt"}, files);
  REQUIRE(run.status == 0);
  CHECK(run.out == "0.0 1.5\n0.3 1.5\n");
  const Run all = run_rotkit(
      {"rpe", "--delta", "0.3", "--delta-unit", "s", "--all-pairs", "ref.txt", "est.txt"}, files);
  REQUIRE(all.status == 0);
  CHECK(all.out == "0.0 1.5\n0.1 1.5\n0.2 1.5\n0.3 1.5\n");
}

TEST_CASE("ape --by-index: KITTI rows of 12 numbers, paired in order", "[ape]") {
  std::string ref, est, shorter;
  for (int k = 0; k < 4; ++k) {
    ref += fmt::format("1 0 0 {} 0 1 0 0 0 0 1 0\n", k);
    est += fmt::format("0 -1 0 {} 1 0 0 0 0 0 1 0.5\n", k);  // 90 degrees about z, z + 0.5
    if (k < 3) shorter += fmt::format("1 0 0 {} 0 1 0 0 0 0 1 0\n", k);
  }
  const Files files = {{"ref.txt", ref}, {"est.txt", est}, {"short.txt", shorter}};
  const Run trans =
      run_rotkit({"ape", "--by-index", "--from", "transform:3x4", "ref.txt", "est.txt"}, files);
  REQUIRE(trans.status == 0);
  CHECK(trans.out == "0.5\n0.5\n0.5\n0.5\n");
  const Run angle = run_rotkit({"ape", "--by-index", "--from", "transform:3x4", "--relation",
                                "angle", "--degrees", "--summary", "ref.txt", "est.txt"},
                               files);
  REQUIRE(angle.status == 0);
  const std::vector<std::vector<std::string>> s = text_rows_of(angle.out);
  REQUIRE(s.size() == 1);
  CHECK(s[0][0] == "4");
  CHECK(close(number(s[0][1]), 90.0));
  const Run rpe = run_rotkit(
      {"rpe", "--by-index", "--from", "transform:3x4", "--delta", "2", "ref.txt", "est.txt"},
      files);
  REQUIRE(rpe.status == 0);
  // (REF_0^-1 REF_2)^-1 (EST_0^-1 EST_2): REF moves 2 along x, EST 2 along its own -y.
  CHECK(close(number(rpe.out.substr(0, rpe.out.find('\n'))), std::sqrt(8.0)));
  const Run mismatch =
      run_rotkit({"ape", "--by-index", "--from", "transform:3x4", "ref.txt", "short.txt"}, files);
  CHECK(mismatch.status == 1);
  CHECK(error_message(mismatch) == "short.txt: --by-index: ref.txt has 4 rows and short.txt has 3");
  CHECK(run_rotkit({"rpe", "--by-index", "--from", "transform:3x4", "--delta-unit", "s", "ref.txt",
                    "est.txt"},
                   files)
            .status == 2);
}

TEST_CASE("ape --assoc interpolate: REF rows outside EST's span are left out, with a note",
          "[ape]") {
  const Files files = {
      {"ref.txt", "0 0 0 0 0 0 0 1\n0.5 5 0 0 0 0 0 1\n1 10 0 0 0 0 0 1\n2 20 0 0 0 0 0 1\n"},
      {"est.txt", "0.25 0 0 0 0 0 0 1\n1.25 10 0 0 0 0 0 1\n"}};
  // EST at 0.5: a quarter of the way, x = 2.5; at 1: x = 7.5. REF's 0 and 2 are outside.
  const Run run = run_rotkit({"ape", "--assoc", "interpolate", "ref.txt", "est.txt"}, files);
  REQUIRE(run.status == 0);
  CHECK(run.out == "0.5 2.5\n1 2.5\n");
  CHECK(run.err ==
        "rotkit: warning: ref.txt: 2 of 4 rows outside the times of est.txt left out (--assoc "
        "interpolate)\n");
  const Run none =
      run_rotkit({"ape", "--assoc", "interpolate", "--offset", "5", "ref.txt", "est.txt"}, files);
  CHECK(none.status == 1);
  CHECK(error_message(none) ==
        "est.txt: no time of ref.txt is inside the times of est.txt (--assoc interpolate, "
        "--offset 5 s): ref.txt spans 0 to 2 s, est.txt spans 0.25 to 1.25 s");
}

TEST_CASE("align: the reference's se3, sim3 and posyaw alignments as one row", "[ape][align]") {
  const nlohmann::json& cases = rotkit::testing::reference("ape_reference.json")["cases"];
  const std::vector<std::pair<std::string, std::string>> kinds = {
      {"se3", ""}, {"sim3", "--scale"}, {"posyaw", "--yaw-only"}};
  for (const auto& [kind, flag] : kinds) {
    INFO(kind);
    const nlohmann::json* expected = nullptr;
    for (const nlohmann::json& c : cases)
      if (c["args"].size() == 5 && c["args"][0] == "ape" && c["args"][2] == kind) expected = &c;
    REQUIRE(expected != nullptr);
    std::vector<std::string> args = {"align", "--to", "transform:3x4"};
    if (!flag.empty()) args.push_back(flag);
    args.insert(args.end(), {"ref.txt", "est.txt"});
    const Run run = run_rotkit(args, reference_inputs());
    REQUIRE(run.status == 0);
    CHECK(run.out.substr(0, run.out.find('\n')) ==
          "T11 T12 T13 T14 T21 T22 T23 T24 T31 T32 T33 T34 scale");
    std::istringstream row(run.out.substr(run.out.find('\n') + 1));
    std::vector<double> v;
    for (std::string f; row >> f;)
      v.push_back(number(f));
    REQUIRE(v.size() == 13);
    const nlohmann::json& al = (*expected)["alignment"];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        CHECK(close(v[4 * i + j], al["rotation"][3 * i + j].get<double>()));
      CHECK(close(v[4 * i + 3], al["translation"][i].get<double>()));
    }
    CHECK(close(v[12], al["scale"].get<double>()));
  }
  CHECK(run_rotkit({"align", "--scale", "--yaw-only", "ref.txt", "est.txt"}, reference_inputs())
            .status == 2);
}

TEST_CASE("rpe --kitti: the devkit's drift of the reference drive, per length and overall",
          "[rpe][kitti][reference]") {
  const nlohmann::json& doc = rotkit::testing::reference("kitti_reference.json");
  const Files files = {{"ref.txt", rotkit::testing::reference_text("kitti/ref.txt")},
                       {"est.txt", rotkit::testing::reference_text("kitti/est.txt")}};
  const std::vector<std::string> kitti = {"rpe",           "--kitti",       "--by-index",
                                          "--from",        "transform:3x4", "--from-b",
                                          "transform:3x4", "ref.txt",       "est.txt"};
  // The two errors agree with the independent numpy figures to 1e-9 relative (the rotation's
  // acos near 1 turns rounding of the trace into about 1e-10).
  const auto agree = [](const std::string& got, double expected) {
    return std::abs(number(got) - expected) <= 1e-9 * std::abs(expected);
  };
  const Run table = run_rotkit(kitti, files);
  REQUIRE(table.status == 0);
  CHECK(table.out.substr(0, table.out.find('\n')) == "length_m count trans_pct rot_deg_per_100m");
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(table.out.substr(table.out.find('\n') + 1));
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    rows.emplace_back();
    for (std::string f; fields >> f;)
      rows.back().push_back(f);
  }
  const nlohmann::json& per_length = doc["per_length"];
  REQUIRE(rows.size() == per_length.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    REQUIRE(rows[k].size() == 4);
    CHECK(rows[k][0] == std::to_string(per_length[k]["length_m"].get<int>()));
    CHECK(rows[k][1] == std::to_string(per_length[k]["count"].get<int>()));
    CHECK(agree(rows[k][2], per_length[k]["trans_pct"].get<double>()));
    CHECK(agree(rows[k][3], per_length[k]["rot_deg_per_100m"].get<double>()));
  }
  std::vector<std::string> summary_args = kitti;
  summary_args.insert(summary_args.begin() + 1, "--summary");
  const Run summary = run_rotkit(summary_args, files);
  REQUIRE(summary.status == 0);
  const std::vector<std::vector<std::string>> s = text_rows_of(summary.out);
  CHECK(summary.out.substr(0, summary.out.find('\n')) == "count trans_pct rot_deg_per_100m");
  REQUIRE(s.size() == 1);
  REQUIRE(s[0].size() == 3);
  CHECK(s[0][0] == std::to_string(doc["summary"]["count"].get<int>()));
  CHECK(agree(s[0][1], doc["summary"]["trans_pct"].get<double>()));
  CHECK(agree(s[0][2], doc["summary"]["rot_deg_per_100m"].get<double>()));
  // The options of evo's pairs are refused beside it; a path shorter than 100 m is an error.
  for (const std::vector<std::string>& extra : std::vector<std::vector<std::string>>{
           {"--delta", "2"}, {"--delta-unit", "m"}, {"--all-pairs"}, {"--relation", "angle"}}) {
    std::vector<std::string> args = kitti;
    args.insert(args.begin() + 1, extra.begin(), extra.end());
    INFO(extra[0]);
    const Run refused = run_rotkit(args, files);
    CHECK(refused.status == 2);
    CHECK(refused.err.find("--kitti chooses its own pairs") != std::string::npos);
  }
  std::string short_ref;
  for (int k = 0; k < 30; ++k)
    short_ref += fmt::format("1 0 0 {} 0 1 0 0 0 0 1 0\n", 3 * k);
  check_fails(
      run_rotkit(
          {"rpe", "--kitti", "--by-index", "--from", "transform:3x4", "short.txt", "short.txt"},
          {{"short.txt", short_ref}}),
      1,
      "short.txt: --kitti: no segment of 100 m or more: short.txt has 30 matched poses, a path "
      "of 87 m");
}

TEST_CASE("rpe --rpg: rpg_trajectory_evaluation's relative error of the reference pair",
          "[rpe][rpg][reference]") {
  // gen_rpg_reference.py: numpy from rpg's definition, checked there against rpg's own code.
  const nlohmann::json& doc = rotkit::testing::reference("rpg_reference.json");
  const Files& files = rpg_inputs();
  const char* const metrics[] = {"trans", "trans_perc", "yaw", "rot", "gravity", "rot_deg_per_m"};
  // 1e-9 relative: rot's acos near 1 turns the rounding of the trace into about 1e-12 of it.
  const auto agree = [](const std::string& got, double expected) {
    return std::abs(number(got) - expected) <= 1e-9 * std::abs(expected) + 1e-15;
  };
  for (const nlohmann::json& c : doc["cases"]) {
    const std::string lengths = c["lengths"].get<std::string>();
    const std::vector<std::string> args = {"rpe",           "--rpg",
                                           "--align",       c["align"].get<std::string>(),
                                           "--max-dt",      "0.02",
                                           "--lengths",     lengths,
                                           "--rpg-pairing", c["pairing"].get<std::string>(),
                                           "gt.txt",        "est.txt"};
    std::vector<std::string> summary_args = args;
    summary_args.insert(summary_args.begin() + 1, "--summary");
    INFO(fmt::format("{}", fmt::join(summary_args, " ")));
    const Run summary = run_rotkit(summary_args, files);
    REQUIRE(summary.status == 0);
    CHECK(summary.out.substr(0, summary.out.find('\n')) ==
          "length_m error count rmse mean median std min max sse");
    const std::vector<std::vector<std::string>> rows = table_rows(summary);
    const nlohmann::json& per_length = c["per_length"];
    REQUIRE(rows.size() == 6 * per_length.size());
    std::size_t k = 0, pairs = 0;
    for (const nlohmann::json& l : per_length) {
      pairs += l["trans"]["count"].get<std::size_t>();
      for (const char* m : metrics) {
        const std::vector<std::string>& r = rows[k++];
        REQUIRE(r.size() == 10);
        CHECK(number(r[0]) == l["length_m"].get<double>());
        CHECK(r[1] == m);
        const nlohmann::json& e = l[m];
        CHECK(r[2] == std::to_string(e["count"].get<int>()));
        int f = 3;
        for (const char* key : {"rmse", "mean", "median", "std", "min", "max"}) {
          INFO(l["length_m"].get<double>() << " " << m << " " << key);
          CHECK(agree(r[f++], e[key].get<double>()));
        }
      }
    }
    // Without --summary: one row per sub-trajectory, REF's time of its start first.
    const Run table = run_rotkit(args, files);
    REQUIRE(table.status == 0);
    CHECK(table.out.substr(0, table.out.find('\n')) ==
          "# timestamp length_m trans trans_perc yaw rot gravity rot_deg_per_m");
    const std::vector<std::vector<std::string>> subs = text_rows_of(table.out);
    CHECK(subs.size() == pairs);
    CHECK(subs.front()[0] == "1403636580.00");
    // The sub-trajectories rpg starts at another pose are told (the generated EST misses the
    // rows of a fast stretch, so poses before it have no end at the shortest lengths).
    const bool told = summary.err.find("rpg_trajectory_evaluation starts") != std::string::npos;
    CHECK(told == (c["pairing"] == "own"));
  }
}

TEST_CASE("ape: rpg_trajectory_evaluation's absolute error, sim3 and posyaw on the first pose",
          "[ape][rpg][reference]") {
  // rpg's compute_absolute_error (e_trans, and e_rot in degrees) after its alignTrajectory:
  // ape's trans and angle relations.
  const nlohmann::json& doc = rotkit::testing::reference("rpg_reference.json");
  const Files& files = rpg_inputs();
  for (const nlohmann::json& c : doc["absolute"]) {
    std::vector<std::string> args = {
        "ape", "--summary", "--align", c["align"].get<std::string>(), "--max-dt", "0.02"};
    if (c["n_to_align"].get<int>() > 0)
      args.insert(args.end(), {"--n-to-align", std::to_string(c["n_to_align"].get<int>())});
    for (const char* relation : {"trans", "rot"}) {
      std::vector<std::string> a = args;
      if (std::string(relation) == "rot") a.insert(a.end(), {"--relation", "angle", "--degrees"});
      a.insert(a.end(), {"gt.txt", "est.txt"});
      INFO(fmt::format("{}", fmt::join(a, " ")));
      const Run r = run_rotkit(a, files);
      REQUIRE(r.status == 0);
      const std::vector<std::vector<std::string>> rows = text_rows_of(r.out);
      REQUIRE(rows.size() == 1);
      REQUIRE(rows[0].size() == 8);
      const nlohmann::json& e = c[relation];
      CHECK(rows[0][0] == std::to_string(e["count"].get<int>()));
      int f = 1;
      for (const char* key : {"rmse", "mean", "median", "std", "min", "max"}) {
        INFO(key);
        const double expected = e[key].get<double>();
        // rot: rpg's angle is an acos of the trace, about 1e-12 of it off
        CHECK(std::abs(number(rows[0][f++]) - expected) <= 1e-9 * std::abs(expected) + 1e-14);
      }
    }
  }
  // On the first pose alone posyaw needs orientations whose yaw is determined: EST's first
  // orientation upside down against REF's (a half turn about x) is an error.
  check_fails(run_rotkit({"ape", "--align", "posyaw", "--n-to-align", "1", "ref.txt", "est.txt"},
                         {{"ref.txt", "0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n"},
                          {"est.txt", "0 0 0 0 1 0 0 0\n1 1 0 0 0 0 0 1\n"}}),
              1,
              "est.txt: posyaw alignment on the first pose (--n-to-align 1): the first "
              "orientations differ by a half turn about a horizontal axis, so every yaw is as "
              "good");
}

TEST_CASE("ape --assoc tum: associate.py's pairs, closest first, each row once",
          "[ape][assoc][reference]") {
  // gen_rpg_reference.py's association case (checked there against rpg's copy of associate.py):
  // EST's x is its row index, so the error of each pair tells its EST row.
  const nlohmann::json& a = rotkit::testing::reference("rpg_reference.json")["association"];
  std::string ref, est;
  for (const nlohmann::json& t : a["ref"])
    ref += fmt::format("{} 0 0 0 0 0 0 1\n", t.get<double>());
  std::size_t j = 0;
  for (const nlohmann::json& t : a["est"])
    est += fmt::format("{} {} 0 0 0 0 0 1\n", t.get<double>(), j++);
  const Files files = {{"ref.txt", ref}, {"est.txt", est}};
  const Run r =
      run_rotkit({"ape", "--assoc", "tum", "--max-dt", "0.02", "ref.txt", "est.txt"}, files);
  REQUIRE(r.status == 0);
  const std::vector<std::vector<std::string>> rows = text_rows_of(r.out);
  const nlohmann::json& matches = a["matches"];
  REQUIRE(rows.size() == matches.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    INFO(k);
    CHECK(number(rows[k][0]) == a["ref"][matches[k][0].get<std::size_t>()].get<double>());
    CHECK(rows[k][1] == std::to_string(matches[k][1].get<std::size_t>()));
  }
  // evo's nearest pairs the same times otherwise: the shorter input's rows each to the nearest.
  const Run nearest = run_rotkit({"ape", "--max-dt", "0.02", "ref.txt", "est.txt"}, files);
  REQUIRE(nearest.status == 0);
  CHECK(text_rows_of(nearest.out).size() != rows.size());
}

TEST_CASE("rpe --tum: the TUM benchmark's evaluate_rpe.py --fixed_delta", "[rpe][tum][reference]") {
  // gen_tum_rpe_reference.py: numpy from the script's definition, checked there against the
  // script's own evaluate_trajectory.
  const nlohmann::json& doc = rotkit::testing::reference("tum_rpe_reference.json");
  for (const nlohmann::json& c : doc["cases"]) {
    const bool rpg = c["files"] == "rpg";
    const Files& files = rpg ? rpg_inputs() : reference_inputs();
    const std::string unit = c["unit"] == "f" ? "frames" : c["unit"].get<std::string>();
    const std::vector<std::string> args = {"rpe",
                                           "--tum",
                                           "--summary",
                                           "--delta",
                                           unit == "frames"
                                               ? std::to_string(c["delta"].get<int>())
                                               : fmt::format("{}", c["delta"].get<double>()),
                                           "--delta-unit",
                                           unit,
                                           "--offset",
                                           fmt::format("{}", c["offset"].get<double>()),
                                           rpg ? "gt.txt" : "ref.txt",
                                           rpg ? "est.txt" : "est.txt"};
    INFO(fmt::format("{}", fmt::join(args, " ")));
    const std::vector<std::vector<std::string>> rows = table_rows(run_rotkit(args, files));
    REQUIRE(rows.size() == 2);
    for (std::size_t r = 0; r < 2; ++r) {
      const std::string name = r == 0 ? "trans" : "rot_deg";
      CHECK(rows[r][0] == name);
      const nlohmann::json& e = c[name];
      CHECK(rows[r][1] == std::to_string(e["count"].get<int>()));
      // The angle: acos near 1 (1e-9 of it), and acos's noise (1e-6 degrees) for a pair of
      // equal motions.
      const double tol = r == 0 ? 1e-9 : 1e-8, floor = r == 0 ? 1e-14 : 1e-5;
      int f = 2;
      for (const char* key : {"rmse", "mean", "median", "std", "min", "max"}) {
        INFO(name << " " << key);
        const double expected = e[key].get<double>();
        CHECK(std::abs(number(rows[r][f++]) - expected) <= tol * std::abs(expected) + floor);
      }
    }
  }
  // The script's default unit is s (rpe's frames); rows: EST's time of the pair's first pose.
  const Run rows = run_rotkit({"rpe", "--tum", "ref.txt", "est.txt"}, reference_inputs());
  const Run one_second = run_rotkit(
      {"rpe", "--tum", "--delta", "1", "--delta-unit", "s", "--summary", "ref.txt", "est.txt"},
      reference_inputs());
  REQUIRE(rows.status == 0);
  CHECK(text_rows_of(rows.out).size() == std::stoul(table_rows(one_second)[0][1]));
  CHECK(text_rows_of(rows.out)[0][0] == "1305031100.003101");
  for (const std::vector<std::string>& bad :
       std::vector<std::vector<std::string>>{{"--align", "se3"},
                                             {"--assoc", "tum"},
                                             {"--max-dt", "0.02"},
                                             {"--all-pairs"},
                                             {"--pairs-from-ref"},
                                             {"--relation", "angle"},
                                             {"--plot", "x.svg"},
                                             {"--rpg"},
                                             {"--kitti"}}) {
    std::vector<std::string> args = {"rpe", "--tum"};
    args.insert(args.end(), bad.begin(), bad.end());
    args.insert(args.end(), {"ref.txt", "est.txt"});
    INFO(fmt::format("{}", fmt::join(args, " ")));
    CHECK(run_rotkit(args, reference_inputs()).status == 2);
  }
}

TEST_CASE("rpe --rpg and --tum --summary: JSON rows for JSON input, the metric a string",
          "[rpe][rpg][tum]") {
  std::string tum, jsonl;
  for (int k = 0; k < 50; ++k) {
    tum += fmt::format("{} {} {} 0 0 0 0 1\n", k, 0.1 * k, 0.002 * k * k);
    jsonl += fmt::format(
        R"({{"t": "{}", "tx": {}, "ty": {}, "tz": 0, "qx": 0, "qy": 0, "qz": 0, "qw": 1}})"
        "\n",
        k, 0.11 * k, 0.002 * k * k);
  }
  const Files files = {{"ref.txt", tum}, {"est.jsonl", jsonl}};
  // The names come from the JSON file: --tum writes in EST's format, --rpg in REF's.
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"rpe", "--tum", "--summary", "ref.txt", "est.jsonl"},
           {"rpe", "--rpg", "--summary", "--lengths", "1", "est.jsonl", "ref.txt"}}) {
    INFO(fmt::format("{}", fmt::join(args, " ")));
    const Run r = run_rotkit(args, files);
    REQUIRE(r.status == 0);
    std::istringstream lines(r.out);
    int rows = 0;
    for (std::string line; std::getline(lines, line); ++rows) {
      INFO(line);
      const nlohmann::json row = nlohmann::json::parse(line);  // throws on invalid JSON
      CHECK(row["error"].is_string());
      CHECK(row["count"].is_number());
    }
    CHECK(rows == (args[1] == "--tum" ? 2 : 6));
  }
}

TEST_CASE("rpe --rpg: its options, lengths without sub-trajectories, usage errors", "[rpe][rpg]") {
  std::string ref, est;
  for (int k = 0; k < 50; ++k) {
    ref += fmt::format("{} {} 0 0 0 0 0 1\n", k, 0.1 * k);
    est += fmt::format("{} {} 0 0 0 0 0 1\n", k, 0.11 * k);
  }
  const Files files = {{"ref.txt", ref}, {"est.txt", est}};
  // 4.9 m of path: 10% is 0.49 m (steps of 0.1 m: within 0.098 m), every share has ends.
  const Run ok = run_rotkit({"rpe", "--rpg", "--summary", "ref.txt", "est.txt"}, files);
  const std::vector<std::vector<std::string>> rows = table_rows(ok);
  REQUIRE(rows.size() == 30);
  CHECK(rows[0][0] == "0.49");
  CHECK(rows[0][1] == "trans");
  CHECK(rows[1][1] == "trans_perc");
  CHECK(rows[24][0] == "2.45");
  // 6.05 m has one sub-trajectory (pose 0 to 49: 4.9 m, within 1.21 m; from pose 1 1.25 m
  // short): fewer than 2, left out. 1 m: EST's steps are 10 % too long; poses 0-39 end 10
  // poses on, pose 40 ends at 49 (0.9 m, within 0.2 m): 41 errors, 40 of 10 % and one of 9 %
  // (rpg divides by the length asked, not the path measured).
  const Run few =
      run_rotkit({"rpe", "--rpg", "--summary", "--lengths", "1,6.05", "ref.txt", "est.txt"}, files);
  const std::vector<std::vector<std::string>> one_length = table_rows(few);
  REQUIRE(one_length.size() == 6);
  CHECK(one_length[1][1] == "trans_perc");
  CHECK(one_length[1][2] == "41");
  CHECK(number(one_length[1][4]) == Approx(409.0 / 41.0).epsilon(1e-12));
  CHECK(number(one_length[1][7]) == Approx(9.0).epsilon(1e-12));
  CHECK(number(one_length[1][8]) == Approx(10.0).epsilon(1e-12));
  CHECK(few.err.find("--rpg: 6.05 m: 1 sub-trajectory within 20 % of the length, fewer than 2") !=
        std::string::npos);
  // --assoc interpolate replaces EST's rows by its poses at REF's times: EST at twice REF's rate
  // (every other row at a REF time) gives the same sub-trajectories as the nearest association.
  std::string curve, dense;
  for (int k = 0; k < 50; ++k)
    curve += fmt::format("{} {} {} 0 0 0 0 1\n", k, 0.1 * k, 0.004 * k * k);
  for (int k = 0; k < 99; ++k)
    dense += fmt::format("{} {} {} 0 0 0 {} {}\n", 0.5 * k, 0.055 * k, 0.001 * k * k,
                         std::sin(0.002 * k), std::cos(0.002 * k));
  const Files dense_files = {{"ref.txt", curve}, {"est.txt", dense}};
  const Run by_nearest = run_rotkit(
      {"rpe", "--rpg", "--summary", "--align", "sim3", "ref.txt", "est.txt"}, dense_files);
  const Run by_interpolation = run_rotkit({"rpe", "--rpg", "--summary", "--align", "sim3",
                                           "--assoc", "interpolate", "ref.txt", "est.txt"},
                                          dense_files);
  const std::vector<std::vector<std::string>> n_rows = table_rows(by_nearest);
  const std::vector<std::vector<std::string>> i_rows = table_rows(by_interpolation);
  REQUIRE(n_rows.size() == i_rows.size());
  for (std::size_t k = 0; k < n_rows.size(); ++k)
    for (std::size_t f = 3; f < 9; ++f) {
      INFO(k << " " << f);
      CHECK(number(i_rows[k][f]) == Approx(number(n_rows[k][f])).epsilon(1e-9).margin(1e-12));
    }
  check_fails(run_rotkit({"rpe", "--rpg", "--lengths", "10", "ref.txt", "est.txt"}, files), 1,
              "ref.txt: --rpg: no length of --lengths 10 has 2 sub-trajectories: ref.txt has 50 "
              "matched poses, a path of 4.9 m");
  for (const std::vector<std::string>& bad :
       std::vector<std::vector<std::string>>{{"--rpg", "--lengths", "0"},
                                             {"--rpg", "--lengths", "5,,6"},
                                             {"--rpg", "--lengths", "120%"},
                                             {"--rpg", "--lengths", "x"},
                                             {"--lengths", "5"},
                                             {"--rpg-pairing", "rpg"},
                                             {"--rpg", "--kitti"},
                                             {"--rpg", "--delta", "2"},
                                             {"--rpg", "--relation", "angle"},
                                             {"--rpg", "--plot-map", "x.svg"},
                                             {"--plot-metric", "yaw"},
                                             {"--rpg", "--plot-metric", "speed"},
                                             {"--rpg", "--project-to-plane", "xy"},
                                             {"--rpg", "--rpg-pairing", "evo"}}) {
    std::vector<std::string> args = {"rpe"};
    args.insert(args.end(), bad.begin(), bad.end());
    args.insert(args.end(), {"ref.txt", "est.txt"});
    INFO(fmt::format("{}", fmt::join(args, " ")));
    const Run r = run_rotkit(args, files);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
  }
}

namespace {

/// A TUM trajectory of `n` poses on a 1 ms grid from `t0_ms` (steps of 0 to 2 `step_ms`: repeated
/// times and ties), a header, a comment, one quaternion in 40 off unit norm (warnings past the
/// repeat limit), and row `bad_row` (when >= 0) with a non-number. Without `timed`, no time field
/// (--by-index).
std::string stream_tum(rotkit::testing::Random& rng, int n, long long t0_ms, int step_ms,
                       bool timed = true, int bad_row = -1) {
  std::string s = timed ? "# timestamp tx ty tz qx qy qz qw\n" : "# tx ty tz qx qy qz qw\n";
  long long t_ms = t0_ms;
  for (int i = 0; i < n; ++i) {
    if (i == n / 2) s += "# a comment\n";
    t_ms += rng.integer(0, 2 * step_ms);
    const rotkit::Quat q = rng.quat();
    const double scale = i % 40 == 7 ? 1.01 : 1.0;
    if (timed) s += fmt::format("{}.{:03} ", t_ms / 1000, t_ms % 1000);
    const std::string z = i == bad_row ? "abc" : fmt::format("{}", rng.uniform(-1.0, 1.0));
    s += fmt::format("{} {} {} {} {} {} {}\n", i * 0.01, std::sin(i * 0.1), z, q.x() * scale,
                     q.y() * scale, q.z() * scale, q.w() * scale);
  }
  return s;
}

/// The run of `args` and the same run read whole (--plot draws every pair: no streaming).
std::pair<Run, Run> streamed_and_whole(std::vector<std::string> args,
                                       const rotkit::testing::Opener& open) {
  Run streamed = run_rotkit(args, open);
  args.insert(args.end(), {"--plot", "/dev/null"});
  return {std::move(streamed), run_rotkit(args, open)};
}

/// The rows of an output after its header line.
std::size_t row_count(const std::string& out) {
  return static_cast<std::size_t>(std::count(out.begin(), out.end(), '\n')) -
         (out.rfind("# ", 0) == 0 ? 1 : 0);
}

}  // namespace

TEST_CASE("ape streams its rows: the bytes and messages of reading both inputs whole",
          "[ape][stream]") {
  using rotkit::testing::temp_file;
  rotkit::testing::Random rng(1515);
  struct Case {
    const char* name;
    int ref_rows, est_rows;
    long long est_t0_ms;
  };
  const std::vector<std::vector<std::string>> options = {
      {},
      {"--max-dt", "0"},
      {"--max-dt", "0.02", "--offset", "0.004", "-r", "angle", "-d"},
      {"--offset", "-0.01", "--align", "origin", "-v"},
      {"--assoc", "interpolate"},
      {"--assoc", "interpolate", "--offset", "0.05", "--align", "origin", "--format", "json"},
      {"--format", "csv", "--time-unit-out", "ms", "-r", "full"}};
  for (const Case c :
       {Case{"REF shorter", 300, 450, 1000002}, Case{"EST shorter", 450, 300, 1000000},
        Case{"equal", 400, 400, 1000007}, Case{"EST later", 400, 300, 1000250}}) {
    const std::string ref_text = stream_tum(rng, c.ref_rows, 1000000, 30);
    const std::string est_text =
        stream_tum(rng, c.est_rows, c.est_t0_ms, 30 * c.ref_rows / c.est_rows);
    const std::string ref = temp_file("ref.txt", ref_text), est = temp_file("est.txt", est_text);
    for (const std::vector<std::string>& o : options) {
      std::vector<std::string> args = {"ape"};
      args.insert(args.end(), o.begin(), o.end());
      INFO(c.name << ": " << fmt::format("{}", fmt::join(args, " ")));
      std::vector<std::string> files = args;
      files.insert(files.end(), {ref, est});
      const auto [streamed, whole] = streamed_and_whole(files, rotkit::testing::from_disk());
      CHECK(streamed.status == 0);
      CHECK(row_count(streamed.out) > 3);
      CHECK(streamed.out == whole.out);
      CHECK(streamed.err == whole.err);
      // EST on stdin: nearest cannot count it first and reads whole; the others stream.
      std::vector<std::string> piped = args;
      piped.insert(piped.end(), {ref, "-"});
      const auto [from_stdin, whole_stdin] =
          streamed_and_whole(piped, rotkit::testing::from_disk(est_text));
      CHECK(from_stdin.status == 0);
      CHECK(from_stdin.out == streamed.out);
      CHECK(from_stdin.err == whole_stdin.err);
    }
  }
  // --by-index: no times; rows in lockstep.
  const std::string ref = temp_file("ref.txt", stream_tum(rng, 200, 0, 0, false));
  const std::string est = temp_file("est.txt", stream_tum(rng, 200, 0, 0, false));
  for (const std::vector<std::string>& o :
       {std::vector<std::string>{}, {"--align", "origin", "-r", "rot"}}) {
    std::vector<std::string> args = {"ape", "--by-index", ref, est};
    args.insert(args.end(), o.begin(), o.end());
    const auto [streamed, whole] = streamed_and_whole(args, rotkit::testing::from_disk());
    CHECK(streamed.status == 0);
    CHECK(row_count(streamed.out) == 200);
    CHECK(streamed.out == whole.out);
    CHECK(streamed.err == whole.err);
  }
}

TEST_CASE("ape streams its rows: those before a late error are written, the error is the same",
          "[ape][stream]") {
  using rotkit::testing::temp_file;
  rotkit::testing::Random rng(1516);
  const std::string ref = temp_file("ref.txt", stream_tum(rng, 500, 1000000, 30));
  const std::string est = temp_file("est.txt", stream_tum(rng, 500, 1000003, 30, true, 400));
  const std::string ref_bad =
      temp_file("ref_bad.txt", stream_tum(rng, 500, 1000000, 30, true, 450));
  struct Case {
    std::vector<std::string> args;
    const char* failing;  ///< the input the error names
  };
  for (const Case& c : {Case{{"ape", ref, est}, "est.txt:403:4"},
                        Case{{"ape", "--assoc", "interpolate", ref, est}, "est.txt:403:4"},
                        Case{{"ape", est, ref}, "est.txt:403:4"},
                        Case{{"ape", "-r", "angle", ref_bad, est}, "ref_bad.txt:453:4"}}) {
    INFO(fmt::format("{}", fmt::join(c.args, " ")));
    const auto [streamed, whole] = streamed_and_whole(c.args, rotkit::testing::from_disk());
    CHECK(streamed.status == 1);
    CHECK(whole.status == 1);
    CHECK(streamed.err == whole.err);  // REF's error when both have one, as REF is read first
    CHECK(error_message(streamed).find(c.failing) != std::string::npos);
    CHECK(whole.out.empty());
    CHECK(row_count(streamed.out) > 150);  // the pairs before the bad row were written
  }
  // --strict: a header time name whose unit is not --time-unit's fails at REF's header, before
  // EST's bad row, streamed as read whole, with no row written.
  std::string named = "#t[ns] tx ty tz qx qy qz qw\n", unit_est;
  for (int k = 0; k < 500; ++k) {
    named += tum_row(1000 + 0.03 * k, k, 0, 0);
    unit_est += k == 400 ? "1012.001 1 2 abc 0 0 0 1\n" : tum_row(1000.001 + 0.03 * k, k, 1, 0);
  }
  const std::string ns = temp_file("ns.txt", named);
  for (const std::string& e : {temp_file("unit_est.txt", unit_est), ns}) {
    const auto [streamed, whole] = streamed_and_whole(
        {"ape", "--strict", "--time-unit-out", "ms", ns, e}, rotkit::testing::from_disk());
    CHECK(streamed.status == 1);
    CHECK(streamed.err == whole.err);
    CHECK(streamed.out.empty());
    CHECK(error_message(streamed).find("ns.txt:1: the header gives the time field t[ns] in ns "
                                       "but --time-unit is s: use --time-unit ns") !=
          std::string::npos);
  }
  // --by-index: the row counts are known at the end, after the rows of the shorter input.
  const std::string short_est = temp_file("short.txt", stream_tum(rng, 300, 0, 0, false));
  const std::string long_ref = temp_file("long.txt", stream_tum(rng, 320, 0, 0, false));
  const Run mismatch =
      run_rotkit({"ape", "--by-index", long_ref, short_est}, rotkit::testing::from_disk());
  CHECK(mismatch.status == 1);
  CHECK(error_message(mismatch) == fmt::format("{}: --by-index: {} has 320 rows and {} has 300",
                                               short_est, long_ref, short_est));
  CHECK(row_count(mismatch.out) == 300);
}

namespace {

/// `text` read as a file is, and how much stdout the run had written when it came to the end.
class WatchedEnd : public rotkit::io::ByteSource {
 public:
  WatchedEnd(const std::string& text, const std::string& out, std::size_t& out_at_end)
      : text_(text), out_(out), out_at_end_(out_at_end) {}
  std::size_t read(char* buf, std::size_t n) override {
    const std::size_t k = std::min(n, text_.size() - pos_);
    std::memcpy(buf, text_.data() + pos_, k);
    pos_ += k;
    if (k == 0) out_at_end_ = out_.size();
    return k;
  }

 private:
  const std::string& text_;
  const std::string& out_;
  std::size_t& out_at_end_;
  std::size_t pos_ = 0;
};

}  // namespace

TEST_CASE("ape streams its rows: most are written before EST's end is read", "[ape][stream]") {
  using rotkit::testing::temp_file;
  rotkit::testing::Random rng(1517);
  // Not large_input_rows: the output must span several of the writer's flushes (64 KiB) to
  // show rows written before EST's end, under the sanitizers too (4000 rows would be 62 KB).
  const int rows = 20000;
  const std::string ref_text = stream_tum(rng, rows, 1000000, 30);
  const std::string est_text = stream_tum(rng, rows, 1000002, 30);
  const std::string ref = temp_file("ref.txt", ref_text), est = temp_file("est.txt", est_text);
  const std::string ref_nt = temp_file("ref_nt.txt", stream_tum(rng, rows, 0, 0, false));
  const std::string est_nt_text = stream_tum(rng, rows, 0, 0, false);
  const std::string est_nt = temp_file("est_nt.txt", est_nt_text);
  // --threads 1: no writer thread, so that the run's stdout can be read while it runs.
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"ape", "-q", "--threads", "1", ref, est},
        {"ape", "-q", "--threads", "1", "--assoc", "interpolate", ref, est},
        {"ape", "-q", "--threads", "1", "--by-index", ref_nt, est_nt}}) {
    INFO(fmt::format("{}", fmt::join(args, " ")));
    std::size_t out_at_end = 0;
    const rotkit::testing::Opener watched =
        [&](const std::string& path,
            const std::string& out) -> std::unique_ptr<rotkit::io::ByteSource> {
      if (path == est || path == est_nt)
        return std::make_unique<WatchedEnd>(path == est ? est_text : est_nt_text, out, out_at_end);
      return rotkit::io::open_input(path);
    };
    const auto [streamed, whole] = streamed_and_whole(args, watched);
    REQUIRE(streamed.status == 0);
    CHECK(streamed.out == whole.out);
    CHECK(out_at_end == 0);  // the last run, read whole: nothing written before both are read
    const Run again = run_rotkit(args, watched);
    CHECK(out_at_end > again.out.size() / 2);
  }
}

TEST_CASE("ape, rpe, align --downsample and --motion-filter: usage, stdin, the time range",
          "[ape][reference]") {
  const Files files = {{"ref.txt", rotkit::testing::reference_text("trajectories/ref.txt")},
                       {"est.txt", rotkit::testing::reference_text("trajectories/est.txt")}};
  for (const char* bad : {"0.1", "0.1,2,3", "-1,2", "0.1,x", "0.1,inf", ""}) {
    const Run r = run_rotkit({"ape", "--motion-filter", bad, "ref.txt", "est.txt"}, files);
    INFO(bad << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find("--motion-filter") != std::string::npos);
  }
  CHECK(run_rotkit({"ape", "--downsample", "0", "ref.txt", "est.txt"}, files).status == 2);
  const Run by_index =
      run_rotkit({"ape", "--by-index", "--motion-filter", "0.1,5", "ref.txt", "ref.txt"}, files);
  CHECK(by_index.status == 2);
  CHECK(by_index.err.find("--by-index") != std::string::npos);
  // --by-index with --downsample: both inputs reduced to the same rows.
  const Run same = run_rotkit(
      {"ape", "--by-index", "--downsample", "10", "--summary", "ref.txt", "ref.txt"}, files);
  REQUIRE(same.status == 0);
  CHECK(same.out.find("\n10 0 0 0 0 0 0 0\n") != std::string::npos);
  // REF on stdin: the same figures as from the file (read whole either way).
  const std::vector<std::string> args = {"ape", "--align",         "se3",   "--downsample",
                                         "50",  "--motion-filter", "0.01,1"};
  std::vector<std::string> from_file = args, from_stdin = args;
  from_file.insert(from_file.end(), {"ref.txt", "est.txt"});
  from_stdin.insert(from_stdin.end(), {"-", "est.txt"});
  Files with_stdin = files;
  with_stdin["-"] = files.at("ref.txt");
  const Run a = run_rotkit(from_file, files), b = run_rotkit(from_stdin, with_stdin);
  REQUIRE(a.status == 0);
  CHECK(a.out == b.out);
  CHECK(text_rows_of(a.out).size() <= 50);
  // A time range that leaves out nothing after the reduction says so, as without it.
  const Run wide = run_rotkit(
      {"ape", "--downsample", "20", "--t-start", "0", "--summary", "ref.txt", "est.txt"}, files);
  REQUIRE(wide.status == 0);
  CHECK(wide.err.find("leave out none of the 20 rows") != std::string::npos);
  const Run none =
      run_rotkit({"ape", "--downsample", "20", "--t-start", "2e9", "ref.txt", "est.txt"}, files);
  CHECK(none.status == 1);
  CHECK(none.err.find("none of its 20 rows is inside") != std::string::npos);
  // align reads the options too.
  CHECK(run_rotkit({"align", "--downsample", "30", "ref.txt", "est.txt"}, files).status == 0);
}

TEST_CASE("ape, rpe: EST that is REF's file read the same way does not repeat its warnings",
          "[ape]") {
  // Quaternions of norm 2: a warning on every row of each input read.
  const Files files = {{"same.txt", "0 0 0 0 0 0 0 2\n1 1 0 0 0 0 0 2\n2 2 0 0 0 0 0 2\n"},
                       {"copy.txt", "0 0 0 0 0 0 0 2\n1 1 0 0 0 0 0 2\n2 2 0 0 0 0 0 2\n"}};
  const auto warnings = [](const std::string& err) {
    std::size_t n = 0;
    for (std::size_t at = err.find("warning:"); at != std::string::npos;
         at = err.find("warning:", at + 1))
      ++n;
    return n;
  };
  for (const char* threads : {"1", "2"})
    for (const std::vector<std::string>& mode :
         {std::vector<std::string>{"ape"}, {"ape", "--summary"}, {"rpe", "--summary"}}) {
      std::vector<std::string> args = mode;
      args.insert(args.end(), {"--threads", threads});
      std::vector<std::string> same = args, copy = args, other = args;
      same.insert(same.end(), {"same.txt", "same.txt"});
      copy.insert(copy.end(), {"same.txt", "copy.txt"});
      other.insert(other.end(), {"--columns-b", "2-8", "same.txt", "same.txt"});
      const Run a = run_rotkit(same, files), b = run_rotkit(copy, files),
                c = run_rotkit(other, files);
      INFO(mode[0] << " " << (mode.size() > 1 ? mode[1] : "") << " --threads " << threads);
      REQUIRE(a.status == 0);
      CHECK(warnings(a.err) == 3);
      CHECK(warnings(b.err) == 6);
      CHECK(warnings(c.err) == 6);
      CHECK(a.out == b.out);
    }
}
