#pragma once
/// Reading rotkit's text output back into numbers, and writing rotations as command-line
/// literals with every digit, for tests that check results numerically.
#include <cstddef>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace rotkit::testing {

/// The numbers of each output line (comma-separated); blank lines and '#' comments are skipped.
/// Throws std::runtime_error for a line that is not numbers.
std::vector<std::vector<double>> rows_of(const std::string& text);

/// A CSV output row of a time and a quaternion (integrate's and fuse's default output).
struct TimedQuat {
  std::string time;  ///< as written
  Quat q;
};
/// The rows of such an output after its header line. Throws std::runtime_error for a row that
/// is not a time and four numbers.
std::vector<TimedQuat> time_quat_rows(const std::string& csv);

/// How many times `what` occurs in `text` (overlapping occurrences counted).
std::size_t count_of(const std::string& text, const std::string& what);

/// The first field of each line after the first (a CSV log's times, as written).
std::vector<std::string> first_fields(const std::string& csv);

/// The Hamilton quaternion of the w x y z numbers of `row` starting at `at`.
Quat quat_at(const std::vector<double>& row, size_t at = 0);

/// "quat=w,x,y,z" with every digit.
std::string literal(const Quat& q);
/// "pose=tx,ty,tz,w,x,y,z" with every digit.
std::string literal(const Pose& p);

}  // namespace rotkit::testing
