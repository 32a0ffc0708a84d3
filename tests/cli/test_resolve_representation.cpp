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
