// parse_representation reports whether the text names the angle unit (:deg or :rad), apart
// from the Representation itself: the unit's default is radians, and a caller with its own
// default (the command line's --degrees) overrides only an unwritten unit.
#include <string>

#include <catch2/catch.hpp>

#include "core/representation.hpp"

using namespace rotkit;

TEST_CASE("representation parse: the angle unit written or not", "[representation]") {
  struct Case {
    const char* text;
    bool written;
    bool degrees;
  };
  for (const Case& c : {Case{"euler:ZYX", false, false}, Case{"euler:ZYX:deg", true, true},
                        Case{"euler:ZYX:rad", true, false}, Case{"rotvec", false, false},
                        Case{"rotvec:deg", true, true}, Case{"axis-angle:rad:passive", true, false},
                        Case{"axis-angle:passive:deg", true, true}, Case{"quat", false, false},
                        Case{"pose:xyzw", false, false}, Case{"matrix:col", false, false}}) {
    INFO(c.text);
    const RepresentationParse p = parse_representation(c.text);
    REQUIRE(p.rep);
    CHECK(p.angle_unit_written == c.written);
    CHECK(p.rep->degrees == c.degrees);
  }
}

TEST_CASE("representation parse: no unit reported for text that does not parse",
          "[representation]") {
  for (const char* text :
       {"euler:ZYX:deg:rad", "euler:ZYX:deg:deg", "rotvec:deg:bogus", "qaut:deg"}) {
    INFO(text);
    const RepresentationParse p = parse_representation(text);
    CHECK_FALSE(p.rep);
    CHECK_FALSE(p.angle_unit_written);
    CHECK_FALSE(p.error.empty());
  }
}

TEST_CASE("representation parse: the canonical spelling keeps a written degree unit",
          "[representation]") {
  // to_string writes :deg for degrees; parsing it again reports the unit as written.
  const RepresentationParse p = parse_representation("euler:zyx:deg");
  REQUIRE(p.rep);
  const RepresentationParse again = parse_representation(to_string(*p.rep));
  REQUIRE(again.rep);
  CHECK(again.angle_unit_written);
  CHECK(again.rep->degrees);
}
