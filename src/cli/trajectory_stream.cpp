#include "cli/trajectory_stream.hpp"

#include <array>
#include <cstddef>
#include <exception>
#include <limits>
#include <optional>
#include <string_view>

#include "core/alignment.hpp"
#include "core/association.hpp"
#include "core/slerp.hpp"
#include "core/timestamp.hpp"
#include "io/errors.hpp"

namespace rotkit::cli {

bool streamable(const TrajectoryOptions& o) {
  return (o.align == "none" || o.align == "origin") && !o.summary && o.plot_path.empty() &&
         o.plot_map_path.empty() && o.downsample == 0 && !o.motion_filter &&
         (o.assoc != "tum" || o.by_index);  // tum chooses among all pairs at once
}

namespace {

/// EST failed (its error is kept): REF is read to its end first, whose error would come first.
struct EstFailed {};

/// One streamed run: both inputs open, each read by its TrajectoryReader; EST's messages
/// recorded until REF's end (then replayed: REF's messages first, as when REF is read whole),
/// the output's (a time name's unit warning) until the end.
class PairStream {
 public:
  PairStream(const TrajectoryOptions& o, Context& ctx, const PairError& error_of,
             const std::string& error_name)
      : o_(o),
        ctx_(ctx),
        plane_(projection_plane(o)),
        error_of_(error_of),
        error_name_(error_name),
        est_ctx_(open_trajectories(o, ctx, ref_, est_, true)),
        axis_(ref_.units_per_second),
        ref_reader_(ref_, axis_, ref_.units_per_second, !o.by_index),
        est_reader_(est_, axis_, ref_.units_per_second, !o.by_index) {}

  /// Reads both inputs to their ends, writing the rows; `ref_rows` and `est_rows` are their
  /// data rows (nearest's direction; not used by the others).
  void run(std::size_t ref_rows, std::size_t est_rows) {
    try {
      try {
        if (o_.by_index)
          by_index();
        else if (o_.assoc == "interpolate")
          by_interpolation();
        else
          nearest(est_rows > ref_rows);
        drain();
      } catch (const EstFailed&) {
        drain_ref();  // REF's error, if any, is thrown instead (EST's messages dropped)
        std::rethrow_exception(est_failure_);
      }
    } catch (...) {
      if (rows_ && rows_->is_open() && !output_failure_) rows_->finish();
      throw;
    }
    finish();
  }

 private:
  /// A row of the longer input kept while nearest may match it.
  struct KeptRow {
    std::size_t index = std::numeric_limits<std::size_t>::max();
    Pose pose;
    std::string time_field;  ///< REF's
  };

  bool next_ref(double& t_s) {
    if (ref_ended_) return false;
    if (ref_reader_.next(ctx_, t_s)) return true;
    ref_ended_ = true;
    replay_est_messages(est_, ctx_);  // EST's messages so far, then EST's as they come
    return false;
  }
  bool next_est(double& t_s) {
    if (est_ended_) return false;
    try {
      if (est_reader_.next(est_ctx_, t_s)) return true;
    } catch (...) {
      est_ended_ = true;
      est_failure_ = std::current_exception();
      throw EstFailed{};
    }
    est_ended_ = true;
    return false;
  }
  void drain_ref() {
    for (double t_s = 0.0; next_ref(t_s);) {
    }
  }
  void drain() {
    drain_ref();
    for (double t_s = 0.0; next_est(t_s);) {
    }
  }

  /// One pair: EST aligned (origin: on the first pair), its error written with REF's time.
  void pair(const Pose& world_T_ref, std::string_view ref_time_field, const Pose& world_T_est) {
    if (o_.align == "origin" && pairs_ == 0)
      alignment_ = origin_alignment(world_T_ref, world_T_est);
    const Pose aligned =
        o_.align == "none" ? world_T_est : apply_similarity(alignment_, world_T_est);
    ++pairs_;
    if (output_failure_) return;
    try {
      if (!rows_) rows_.emplace(o_, sink_ctx_, ref_, !o_.by_index, error_name_);
      if (plane_)
        rows_->write(ref_time_field, error_of_(project_to_plane(world_T_ref, *plane_),
                                               project_to_plane(aligned, *plane_)));
      else
        rows_->write(ref_time_field, error_of_(world_T_ref, aligned));
    } catch (const io::ParseError&) {
      // The output's own error (--strict: a time name's unit against --time-unit): thrown where
      // reading whole throws it, after both inputs and the notes; no row after it is written.
      output_failure_ = std::current_exception();
    }
  }

  void by_index() {
    for (double t_s = 0.0; next_ref(t_s) && next_est(t_s);)
      pair(ref_reader_.row().pose, {}, est_reader_.row().pose);
  }

  /// REF drives; EST's rows est0 and est0 + 1 are kept (slots by index parity).
  void by_interpolation() {
    InterpolationMatcher matcher(o_.offset_s);
    std::array<Pose, 2> est_poses;
    std::size_t est_index = 0;
    double t_s = 0.0, est_t_s = 0.0;
    for (std::size_t ref_index = 0; next_ref(t_s); ++ref_index) {
      while (matcher.needs_est(t_s)) {
        if (!next_est(est_t_s)) {
          matcher.end_est();
          continue;
        }
        est_poses[est_index++ % 2] = est_reader_.row().pose;
        matcher.push_est(est_t_s);
      }
      const std::optional<InterpolatedPair> p = matcher.match(ref_index, t_s);
      if (!p) {
        ++left_out_;
        continue;
      }
      pair(ref_reader_.row().pose, ref_reader_.row().fields[0],
           rotkit::interpolate(est_poses[p->est0 % 2], est_poses[p->est1 % 2], p->fraction));
    }
  }

  /// The input with fewer rows drives (EST when equal); the other's candidate and next rows are
  /// kept. REF's first row is read first: its time is the time line's origin.
  void nearest(bool ref_short) {
    TrajectoryReader& long_reader = ref_short ? est_reader_ : ref_reader_;
    const auto next_long = [&](double& t_s) { return ref_short ? next_est(t_s) : next_ref(t_s); };
    const auto next_short = [&](double& t_s) { return ref_short ? next_ref(t_s) : next_est(t_s); };
    NearestMatcher matcher(o_.max_dt_s, ref_short ? o_.offset_s : 0.0);
    std::array<KeptRow, 2> kept;
    std::size_t kept_count = 0, long_index = 0;
    const auto pull_long = [&] {
      double t_s = 0.0;
      if (!next_long(t_s)) return matcher.end_long();
      if (matcher.push_long(t_s)) {
        KeptRow& k = kept[kept_count++ % 2];
        k.index = long_index;
        k.pose = long_reader.row().pose;
        if (!ref_short) k.time_field.assign(long_reader.row().fields[0]);
      }
      ++long_index;
    };
    if (!ref_short) pull_long();
    const TrajectoryReader& short_reader = ref_short ? ref_reader_ : est_reader_;
    const double short_shift_s = ref_short ? 0.0 : o_.offset_s;
    for (double t_s = 0.0; next_short(t_s);) {
      const double t = t_s + short_shift_s;
      while (matcher.needs_long(t))
        pull_long();
      const std::optional<std::size_t> j = matcher.match(t);
      if (!j) continue;
      const KeptRow& l = kept[0].index == *j ? kept[0] : kept[1];
      const Row& s = short_reader.row();
      if (ref_short)
        pair(s.pose, s.fields[0], l.pose);
      else
        pair(l.pose, l.time_field, s.pose);
    }
  }

  /// After both ends: the errors and notes of reading whole, in its order, then the output's.
  void finish() {
    if (o_.by_index) check_row_counts(ref_, est_);
    if (pairs_ == 0) no_pair(o_, ref_, est_);
    if (left_out_ > 0) note_left_out(ctx_, ref_, left_out_, est_);
    const bool interpolated = o_.assoc == "interpolate" && !o_.by_index;
    if (o_.verbose)
      print_alignment(o_, ctx_, alignment_, pairs_, ref_.rows, interpolated ? pairs_ : est_.rows);
    if (output_failure_) std::rethrow_exception(output_failure_);
    sink_diag_.replay_into(ctx_.diag);
    rows_->finish();
  }

  const TrajectoryOptions& o_;
  Context& ctx_;
  const std::optional<ProjectionPlane> plane_;  // --project-to-plane
  const PairError& error_of_;
  const std::string& error_name_;
  Trajectory ref_, est_;
  Context& est_ctx_;
  TimeAxis axis_;
  TrajectoryReader ref_reader_, est_reader_;
  Diagnostics sink_diag_ = Diagnostics::recorder();
  Context sink_ctx_{ctx_.out, sink_diag_, ctx_.open};
  std::optional<ErrorRows> rows_;
  Similarity alignment_;
  std::size_t pairs_ = 0, left_out_ = 0;
  bool ref_ended_ = false, est_ended_ = false;
  std::exception_ptr est_failure_, output_failure_;
};

}  // namespace

bool stream_errors(const TrajectoryOptions& o, Context& ctx, const PairError& error_of,
                   const std::string& error_name) {
  std::size_t ref_rows = 0, est_rows = 0;
  if (!o.by_index && o.assoc != "interpolate") {
    // Nearest's direction needs both counts: a second pass over files that can be read twice.
    if (!regular_file(o.files[0]) || !regular_file(o.files[1])) return false;
    const std::optional<std::size_t> ref_count = count_data_rows(o, ctx, false);
    const std::optional<std::size_t> est_count =
        ref_count ? count_data_rows(o, ctx, true) : std::nullopt;
    if (!ref_count || !est_count) return false;  // reading whole reports the error
    ref_rows = *ref_count;
    est_rows = *est_count;
  }
  PairStream(o, ctx, error_of, error_name).run(ref_rows, est_rows);
  return true;
}

}  // namespace rotkit::cli
