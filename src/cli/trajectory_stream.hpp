#pragma once
/// ape's streaming path: REF and EST read row by row, each pair's error written as soon as the
/// pair is known (core's NearestMatcher and InterpolationMatcher), in constant memory (two rows
/// of each input), for the runs that need no pair after it: --align none or origin (the first
/// pair's), no --summary, --plot or --plot-map. The bytes written and the messages are those of
/// reading both inputs whole (read_trajectories, associate_and_align, write_errors) when the run
/// succeeds; an error found in a later row comes after the rows before it were written.
#include <functional>
#include <string>

#include "cli/common.hpp"
#include "cli/trajectory_eval.hpp"
#include "core/types.hpp"

namespace rotkit::cli {

/// The error of one pair of poses: REF's and EST's (aligned).
using PairError = std::function<double(const Pose& world_T_ref, const Pose& world_T_est)>;

/// The options allow the streaming path (--align none or origin; no --summary, --plot,
/// --plot-map, --downsample or --motion-filter: those read both inputs whole).
bool streamable(const TrajectoryOptions& o);

/// Writes one row per pair, REF's time and error_of(REF, EST) named `error_name`, while REF and
/// EST are read. --by-index reads them in lockstep; --assoc interpolate reads REF and as much of
/// EST as brackets each REF time. Nearest (evo's) needs both row counts for its direction:
/// counted first by a cheap pass when both inputs are regular files; when one is not (stdin, a
/// pipe), nothing is read and false is returned (the caller reads whole). Messages come in the
/// order of reading REF whole, then EST; an error in both inputs reports REF's. Throws as
/// read_trajectories and associate_and_align (no pair at all; --by-index row counts).
/// Precondition: streamable(o).
bool stream_errors(const TrajectoryOptions& o, Context& ctx, const PairError& error_of,
                   const std::string& error_name);

}  // namespace rotkit::cli
