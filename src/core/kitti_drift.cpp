#include "kitti_drift.hpp"

#include <algorithm>
#include <cmath>

#include "pose.hpp"
#include "pose_error.hpp"

namespace rotkit {

std::vector<DriftSegment> kitti_segments(std::span<const Pose> world_T_ref,
                                         std::span<const Pose> world_T_est,
                                         std::span<const double> lengths_m,
                                         std::size_t first_frame_step) {
  const std::size_t n = std::min(world_T_ref.size(), world_T_est.size());
  // dist[k]: the path length along REF from frame 0 to frame k (the devkit's trajectoryDistances).
  std::vector<double> dist(n, 0.0);
  for (std::size_t k = 1; k < n; ++k)
    dist[k] = dist[k - 1] + (world_T_ref[k].translation - world_T_ref[k - 1].translation).norm();
  std::vector<DriftSegment> segments;
  // The devkit's lastFrameFromSegmentLength (the first frame beyond the length) searches from
  // the first frame each time; dist[first] + length only grows with first, so one cursor per
  // length moving forward finds the same frames in O(n) per length.
  std::vector<std::size_t> cursor(lengths_m.size(), 0);
  for (std::size_t first = 0; first < n; first += first_frame_step) {
    for (std::size_t li = 0; li < lengths_m.size(); ++li) {
      const double length_m = lengths_m[li];
      std::size_t& last = cursor[li];
      last = std::max(last, first);
      while (last < n && !(dist[last] > dist[first] + length_m))
        ++last;
      if (last == n) continue;
      const Pose delta_ref = between(world_T_ref[first], world_T_ref[last]);
      const Pose delta_est = between(world_T_est[first], world_T_est[last]);
      const Pose error = between(delta_est, delta_ref);
      segments.push_back({first, last, length_m, error.translation.norm() / length_m,
                          trace_angle_rad(error.rotation) / length_m});
    }
  }
  return segments;
}

DriftAverage average_drift(std::span<const DriftSegment> segments) {
  DriftAverage out;
  out.count = segments.size();
  if (segments.empty()) return out;
  for (const DriftSegment& s : segments) {
    out.translation_per_m += s.translation_per_m;
    out.rotation_rad_per_m += s.rotation_rad_per_m;
  }
  out.translation_per_m /= static_cast<double>(segments.size());
  out.rotation_rad_per_m /= static_cast<double>(segments.size());
  return out;
}

}  // namespace rotkit
