#pragma once
/// The reference vectors of tests/reference/*.json (scipy, transforms3d; made by
/// gen_reference.py), read once per test process by this library's one reader of JSON files.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/types.hpp"

namespace rotkit::testing {

/// The document tests/reference/<file>, parsed on first use and kept. Throws
/// std::runtime_error naming the path when the file cannot be read.
const nlohmann::json& reference(const std::string& file);
/// The text of tests/reference/`file` (a log or trajectory the reference vectors were made from).
std::string reference_text(const std::string& file);

/// One row of a generated IMU log (fuse/imu.csv, vqf/imu.csv): time (s), gyroscope (rad/s),
/// accelerometer (m/s^2), magnetometer.
struct ImuSample {
  double t = 0.0;
  Vec3 gyro, accel, mag;
};
/// The rows of the IMU log tests/reference/`file` (a header line, then 10 numbers a row).
/// Throws std::runtime_error for a row of another length.
std::vector<ImuSample> reference_imu_log(const std::string& file);

/// The cases of operation `op` in operations.json (scipy's compose, inverse, apply, slerp, mean,
/// se3). Throws std::runtime_error when there are fewer than `at_least`.
const nlohmann::json& operation_cases(const std::string& op, size_t at_least);

/// The Hamilton quaternion of a reference array [w, x, y, z].
Quat quat_wxyz(const nlohmann::json& wxyz);

}  // namespace rotkit::testing
