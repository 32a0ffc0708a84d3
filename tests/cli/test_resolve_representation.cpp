// resolve_representation: --degrees makes the angles of a representation degrees unless its text
// names the unit itself (:deg or :rad), as parse_representation reports.
#include <string>

#include <catch2/catch.hpp>

#include "cli/common.hpp"

using namespace rotkit;
using namespace rotkit::cli;

TEST_CASE("resolve_representation: --degrees applies only where no unit is written", "[common]") {
  CHECK_FALSE(resolve_representation("euler:ZYX", false, "--from").degrees);
  CHECK(resolve_representation("euler:ZYX", true, "--from").degrees);
  CHECK(resolve_representation("euler:ZYX:deg", false, "--from").degrees);
  CHECK(resolve_representation("euler:ZYX:deg", true, "--from").degrees);
  // :rad written: --degrees does not override it.
  CHECK_FALSE(resolve_representation("euler:ZYX:rad", true, "--from").degrees);
  CHECK_FALSE(resolve_representation("rotvec:rad:passive", true, "--to").degrees);
  CHECK(resolve_representation("axis-angle:passive", true, "--to").degrees);
  CHECK_THROWS_AS(resolve_representation("euler:ZYX:rad:deg", true, "--from"), UsageError);
}

TEST_CASE("resolve_output_representation: a sequence of one or two axes is read only", "[common]") {
  CHECK(resolve_output_representation("euler:ZYX:deg", false).euler.count == 3);
  CHECK(resolve_output_representation("quat:xyzw", true).scalar_last);
  CHECK(resolve_representation("euler:z:deg", false, "--from").euler.count == 1);
  try {
    resolve_output_representation("euler:zy", false);
    FAIL("no UsageError");
  } catch (const UsageError& e) {
    CHECK(std::string(e.what()) ==
          "--to: 'euler:zy' has two axes: an output needs three (e.g. euler:zyx); one or two, as "
          "scipy's from_euler('zy'), are read only");
  }
  CHECK_THROWS_WITH(resolve_output_representation("euler:X", false, "--initial"),
                    Catch::StartsWith("--initial: 'euler:X' has one axis"));
}
