// Round trips between output formats: what rotkit writes in any -F it reads back with the
// automatic format detection, with the same numbers and the same copied fields (issue 14).
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "io/writer.hpp"
#include "support/run_rotkit.hpp"

using namespace rotkit;
using namespace rotkit::testing;

namespace {

const std::vector<std::string> kFormats = {"csv", "tsv", "ssv", "json", "jsonl", "text"};

// Copied fields that each format must quote or escape (a delimiter of every dialect, quotes,
// spaces, a leading '#', an empty field, text that is no JSON number), numbers that must keep
// their text (19 digits, -0, a tiny and a huge one) and names repeated as ahrs' header has them.
const std::string kInput =
    "t,id,qw,qx,qy,qz,X,Y,Z,X,Y,Z\n"
    "1700000000000000000,\"a,b\",1,0,0,0,1.6232e-035,-0,1e308,0.1,2,3\n"
    "1700000000000000001,\"say \"\"hi\"\"\",0,0,1,0,000123.4500,+0.5,4,5,6,7\n"
    "1700000000000000002,x y,0.5,0.5,0.5,0.5,8,9,10,11,12,13\n"
    "1700000000000000003,\"a;b\tc\",0,1,0,0,1,2,3,4,5,6\n"
    "1700000000000000004,\"#x\",1,0,0,0,1,2,3,4,5,6\n"
    "1700000000000000005,,1,0,0,0,1,2,3,4,5,6\n";

/// `rotkit convert --columns qw,qx,qy,qz ARGS` of `in` on stdin; REQUIREs exit status 0.
std::string convert(const std::string& in, const std::string& format) {
  const Run r = run_rotkit({"convert", "--columns", "qw,qx,qy,qz", "-F", format}, {{"-", in}});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  return r.out;
}

std::string first_line(const std::string& s) {
  return s.substr(0, s.find('\n'));
}

std::string after_first_line(const std::string& s) {
  return s.substr(s.find('\n') + 1);
}

}  // namespace

TEST_CASE("every output format reads back from every input format", "[formats]") {
  const std::string want = convert(kInput, "csv");
  REQUIRE(want == kInput.substr(0, kInput.find('\n') + 1) + after_first_line(want));
  // JSON keys are unique; a header line made from them names the repeats so.
  std::vector<std::string> names = {"t", "id", "qw", "qx", "qy", "qz",
                                    "X", "Y",  "Z",  "X",  "Y",  "Z"};
  std::string unique_header;
  for (const std::string& k : io::unique_keys(names))
    unique_header += (unique_header.empty() ? "" : ",") + k;
  CHECK(unique_header == "t,id,qw,qx,qy,qz,X,Y,Z,X_2,Y_2,Z_2");
  for (const std::string& in_format : kFormats) {
    const std::string input = convert(kInput, in_format);
    for (const std::string& out_format : kFormats) {
      INFO("input -F " << in_format << ", output -F " << out_format);
      const std::string written = convert(input, out_format);
      const std::string back = convert(written, "csv");
      CHECK(after_first_line(back) == after_first_line(want));  // numbers and fields
      const bool json = in_format == "json" || in_format == "jsonl" || out_format == "json" ||
                        out_format == "jsonl";
      CHECK(first_line(back) == (json ? unique_header : first_line(want)));
    }
  }
}

TEST_CASE("JSON output of ahrs' repeated header names has unique keys", "[formats]") {
  // ahrs' repoIMU.csv: two ';' header lines, the second naming X, Y, Z three times.
  const std::string in =
      "Time (s);Vicon Orientation;;;;IMU Acceleration;;;IMU Gyroscope;;;IMU Magnetometer;;;\n"
      ";W;X;Y;Z;X;Y;Z;X;Y;Z;X;Y;Z;\n"
      "0.08;1;0;1.6232e-035;0;-0.071594;0.21157;9.7958;0.002314;-0.00634;0.001322;-0.33533;"
      "0.19856;-0.88708\n";
  const Run r = run_rotkit({"convert", "--columns", "2-5", "-F", "jsonl"}, {{"-", in}});
  REQUIRE(r.status == 0);
  CHECK(r.out ==
        "{\"field_1\":0.08,\"qw\":1,\"qx\":0,\"qy\":1.6232e-35,\"qz\":0,\"X\":-0.071594,"
        "\"Y\":0.21157,\"Z\":9.7958,\"X_2\":0.002314,\"Y_2\":-0.00634,\"Z_2\":0.001322,"
        "\"X_3\":-0.33533,\"Y_3\":0.19856,\"Z_3\":-0.88708}\n");
  // ...which rotkit reads back, by name.
  const Run back = run_rotkit({"convert", "--columns", "qw,qx,qy,qz", "-F", "csv"}, {{"-", r.out}});
  INFO(back.err);
  REQUIRE(back.status == 0);
  CHECK(back.out ==
        "field_1,qw,qx,qy,qz,X,Y,Z,X_2,Y_2,Z_2,X_3,Y_3,Z_3\n"
        "0.08,1,0,1.6232e-35,0,-0.071594,0.21157,9.7958,0.002314,-0.00634,0.001322,-0.33533,"
        "0.19856,-0.88708\n");
}
