// cli/angle_unit: the units header names give to angles and angular rates.
#include <catch2/catch.hpp>

#include "cli/angle_unit.hpp"

using rotkit::cli::angle_unit_of_name;
using rotkit::cli::NamedUnit;
using rotkit::cli::rate_unit_of_name;

TEST_CASE("angle_unit_of_name: brackets, parentheses or the last word", "[angle_unit]") {
  for (const char* name : {"yaw [deg]", "roll (deg)", "pitch_deg", "heading deg", "Yaw [DEG]",
                           "angle [\xc2\xb0]", "z1 (degrees)", "theta_degree", " yaw [ deg ] "}) {
    INFO(name);
    CHECK(angle_unit_of_name(name) == NamedUnit::degrees);
  }
  for (const char* name : {"yaw [rad]", "roll (rad)", "pitch_rad", "angle radians", "rx [RAD]"}) {
    INFO(name);
    CHECK(angle_unit_of_name(name) == NamedUnit::radians);
  }
  // No unit, or a unit that is not an angle's, or one in the middle of the name.
  for (const char* name : {"yaw", "Z1", "rx", "deg", "rad", "degrees_yaw", "yaw [m]", "gx (deg/s)",
                           "roll (deg) x", "yaw_degs", "radius", "t [s]", ""}) {
    INFO(name);
    CHECK(angle_unit_of_name(name) == NamedUnit::none);
  }
}

TEST_CASE("rate_unit_of_name: deg/s and rad/s as datasets write them", "[angle_unit]") {
  for (const char* name : {"Gyroscope X (deg/s)", "gx [deg/s]", "gyro_x_dps", "wx_deg_s",
                           "w_x [deg s^-1]", "w_x [deg s-1]", "gz (\xc2\xb0/s)", "g (DEG/S)",
                           "wy (degrees/s)", "wz [deg/sec]", "w [deg*s^-1]"}) {
    INFO(name);
    CHECK(rate_unit_of_name(name) == NamedUnit::degrees);
  }
  for (const char* name : {"w_RS_S_x [rad s^-1]", "w_x [rad s-1]", "gx (rad/s)", "wx_rad_s",
                           "omega [radians/s]", "wy [rad/sec]"}) {
    INFO(name);
    CHECK(rate_unit_of_name(name) == NamedUnit::radians);
  }
  for (const char* name : {"gx", "gyro_x", "Gyroscope X", "gx (deg)", "a_x [m s^-2]",
                           "Accelerometer X (g)", "wx_deg", "t_s", "rad_s_x", ""}) {
    INFO(name);
    CHECK(rate_unit_of_name(name) == NamedUnit::none);
  }
}
