#pragma once
/// The angle units header names give ("yaw [deg]", "Gyroscope X (deg/s)", EuRoC's
/// "w_RS_S_x [rad s^-1]"), so that a field written in degrees and read in radians (a factor of
/// 57 in every result, with nothing else to tell) is a warning naming the option that reads it.
#include <cstdint>
#include <string_view>

namespace rotkit::cli {

enum class NamedUnit : std::uint8_t { none, degrees, radians };

/// The unit of an angle a header name gives: between parentheses or brackets at its end
/// ("yaw [deg]", "roll (rad)", "angle [°]") or as its last word after '_' or ' ' ("pitch_deg",
/// "heading rad"): deg, degree(s), °; rad, radian(s). Case-insensitive; none otherwise.
NamedUnit angle_unit_of_name(std::string_view name);

/// The unit of an angular rate a header name gives, in the same places: deg/s, °/s, deg s^-1,
/// deg s-1, dps ("gx (deg/s)", "gyro_x_dps", "wx_deg_s"); rad/s, rad s^-1, rad s-1
/// ("w_x [rad s^-1]", "wx_rad_s"). none otherwise (also for a bare "deg": not a rate).
NamedUnit rate_unit_of_name(std::string_view name);

/// "degrees" or "radians".
std::string_view unit_word(NamedUnit unit);

}  // namespace rotkit::cli
