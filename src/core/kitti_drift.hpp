#pragma once
/// The KITTI odometry benchmark's drift (Geiger et al. 2012; the devkit's evaluate_odometry.cpp):
/// the relative error of an estimate over segments of the reference's path, in % of the segment
/// length and in degrees per 100 m, averaged over all segments.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "types.hpp"

namespace rotkit {

/// The devkit's segment lengths, metres of the reference's path.
inline constexpr std::array<double, 8> kKittiSegmentLengthsM = {100, 200, 300, 400,
                                                                500, 600, 700, 800};
/// The devkit's spacing of the segments' first frames (10 frames: one second at 10 Hz).
inline constexpr std::size_t kKittiFirstFrameStep = 10;

/// One segment: frames first < last of the matched sequence, its nominal length, and its errors
/// per metre of that length.
struct DriftSegment {
  std::size_t first = 0;
  std::size_t last = 0;
  double length_m = 0.0;
  double translation_per_m = 0.0;   ///< |t(E)| / length_m
  double rotation_rad_per_m = 0.0;  ///< acos(clamp((tr R(E) - 1) / 2, -1, 1)) / length_m
};

/// The devkit's calcSequenceErrors on paired poses world_T_ref[k], world_T_est[k]: for every
/// first frame 0, 10, 20, ... and every length L of `lengths_m`, the last frame is the first
/// whose path length along REF's positions from the first frame exceeds L (a segment without one
/// is left out), and the error pose is E = (EST_first^-1 EST_last)^-1 (REF_first^-1 REF_last).
/// The rotation error is the devkit's acos of the trace, from R(E)'s matrix. The path is summed
/// in double (the devkit sums it in float, which can move a segment's last frame where a path
/// length lands within float rounding of L). Segments in order of first frame, then length.
/// Precondition: world_T_ref.size() == world_T_est.size(), unit quaternions, lengths > 0.
std::vector<DriftSegment> kitti_segments(std::span<const Pose> world_T_ref,
                                         std::span<const Pose> world_T_est,
                                         std::span<const double> lengths_m = kKittiSegmentLengthsM,
                                         std::size_t first_frame_step = kKittiFirstFrameStep);

/// The mean of translation_per_m and of rotation_rad_per_m over `segments` (the devkit's
/// average over all segments of all lengths); zeros for none.
struct DriftAverage {
  std::size_t count = 0;
  double translation_per_m = 0.0;
  double rotation_rad_per_m = 0.0;
};
DriftAverage average_drift(std::span<const DriftSegment> segments);

}  // namespace rotkit
