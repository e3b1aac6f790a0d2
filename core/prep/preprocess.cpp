#include "core/prep/preprocess.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/motion/pose_distance.h"
#include "core/prep/body_root.h"
#include "core/prep/common_frame.h"
#include "core/prep/cycle.h"
#include "core/prep/time_warp.h"
#include "core/prep/warp_fit.h"

namespace manimo {

namespace {

std::string label(const SourceClip& c) { return c.file.empty() ? c.name : c.file; }

Status validate(const std::vector<SourceClip>& clips, const PreprocessOptions& options) {
  if (clips.size() < 3)
    return Error{"preprocessing needs at least 3 clips, got " + std::to_string(clips.size())};
  for (const SourceClip& c : clips) {
    const Motion& m = c.motion;
    if (m.frame_count < 2)
      return Error{label(c) + ": clip has " + std::to_string(m.frame_count) +
                   (m.frame_count == 1 ? " frame" : " frames") +
                   "; preprocessing needs at least 2"};
    const size_t expected = static_cast<size_t>(m.frame_count) * m.joint_count();
    if (m.rotations.size() != expected || m.translations.size() != expected)
      return Error{label(c) + ": motion data does not match its " + std::to_string(m.frame_count) +
                   " frames"};
  }
  for (size_t i = 1; i < clips.size(); ++i) {
    const std::string diff =
        skeleton_difference(clips[0].motion.skeleton(), clips[i].motion.skeleton());
    if (!diff.empty())
      return Error{"skeletons differ between " + label(clips[0]) + " and " + label(clips[i]) +
                   ": " + diff};
  }
  if (options.frames < 0 || options.frames == 1)
    return Error{"the common length (--frames) must be at least 2, got " +
                 std::to_string(options.frames)};
  return ok_status();
}

// Pose-based phase for a clip whose feet gave no phase events: the cycle start whose pose
// (and half-cycle pose) best matches the anchor clip's cycle.
int match_phase(const PoseTrack& track, int period, const PoseTrack& anchor, int anchor_begin,
                int anchor_period) {
  int best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int b = 0; b + period < track.frame_count(); ++b) {
    const double c =
        pose_distance_sq(track, b, anchor, anchor_begin) +
        pose_distance_sq(track, b + period / 2, anchor, anchor_begin + anchor_period / 2);
    if (c < best_cost) best_cost = c, best = b;
  }
  return best;
}

// Index of the clip with the smallest sum of distances to all others.
int medoid(const std::vector<PoseTrack>& samples) {
  const int n = static_cast<int>(samples.size());
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      d(a, b) = d(b, a) = (samples[a].frames - samples[b].frames).norm();
  int best = 0;
  for (int a = 1; a < n; ++a)
    if (d.row(a).sum() < d.row(best).sum()) best = a;
  return best;
}

// The cycle of one clip in a cyclic set: [begin, end) of its source frames, false when none.
bool usable_cycle(const CycleSearch& c, int frame_count) {
  return c.period_frames > 0 && c.end < frame_count && c.end - c.begin >= 2;
}

// The clips with the set's body root chosen by majority (body_root.h). A clip whose own
// topmost moving joint lies above it is copied into `storage` with that motion folded into
// the body root; every disagreeing clip gets a note. Returns `clips` when none needed it.
const std::vector<SourceClip>& with_majority_body_root(const std::vector<SourceClip>& clips,
                                                       std::vector<SourceClip>& storage,
                                                       std::vector<std::string>& notes) {
  if (clips.empty()) return clips;
  std::vector<const Motion*> motions;
  for (const SourceClip& c : clips) motions.push_back(&c.motion);
  const BodyRootVote vote = vote_body_root(motions);
  const Skeleton& s = clips[0].motion.skeleton();
  const std::string root_name = s.joints[vote.body_root].name;
  bool any = false;
  for (size_t i = 0; i < clips.size(); ++i) {
    const int own = vote.per_clip[i];
    if (own == vote.body_root) continue;
    bool above = false;
    for (int p = s.joints[vote.body_root].parent; p >= 0; p = s.joints[p].parent) above |= p == own;
    if (above) {
      if (!any) storage = clips, any = true;
      fold_into_body_root(storage[i].motion, vote.body_root);
      notes.push_back(clips[i].name + ": moves '" + s.joints[own].name + "' above the body root '" +
                      root_name + "' (most clips move only '" + root_name +
                      "'); that motion was moved into '" + root_name + "'");
    } else {
      notes.push_back(clips[i].name + ": its topmost moving joint is '" + s.joints[own].name +
                      "', not the body root '" + root_name + "' most clips share");
    }
  }
  return any ? storage : clips;
}

}  // namespace

Result<PreparedSet> preprocess(const std::vector<SourceClip>& input_clips,
                               const PreprocessOptions& options, const ProgressFn& progress) {
  std::vector<std::string> body_notes;
  std::vector<SourceClip> folded;
  const std::vector<SourceClip>& clips = with_majority_body_root(input_clips, folded, body_notes);
  auto report = [&](double fraction, const char* stage) {
    if (progress) progress(fraction, stage);
  };
  if (Status s = validate(clips, options); !s) return Error{s.error()};
  const int count = static_cast<int>(clips.size());

  report(0.0, "analysing the skeleton");
  std::vector<const Motion*> motions;
  for (const SourceClip& c : clips) motions.push_back(&c.motion);
  const BodyLayout body = analyse_body(motions);
  const std::vector<double> weights =
      pose_joint_weights(clips[0].motion.skeleton(), body.body_root);
  const std::vector<Eigen::Quaterniond> refs = hemisphere_references(clips[0].motion, 0);
  std::vector<PoseTrack> tracks(count);
  for (int i = 0; i < count; ++i) {
    if (cancel_requested(options.cancel)) return Error{kCancelledError};
    tracks[i] = make_pose_track(clips[i].motion, weights, refs, 0, clips[i].motion.frame_count);
  }

  PreparedSet set;
  set.notes = body_notes;
  set.skeleton = clips[0].motion.skeleton();
  set.body_root = body.body_root;
  set.body_forward_local = body.forward_local;
  set.notes.push_back("body root '" + set.skeleton.joints[body.body_root].name +
                      "', forward from " + body.forward_source);

  // Cycles.
  report(0.1, "finding cycles");
  std::vector<CycleSearch> cycles(count);
  std::vector<int> begin(count, 0), end(count, 0);
  for (int i = 0; i < count; ++i) end[i] = clips[i].motion.frame_count;
  if (options.cycle == CycleMode::Auto) {
    int cyclic_count = 0;
    for (int i = 0; i < count; ++i) {
      if (cancel_requested(options.cancel)) return Error{kCancelledError};
      cycles[i] = find_cycle(clips[i].motion, body, tracks[i]);
      cyclic_count += cycles[i].cyclic ? 1 : 0;
    }
    set.cyclic = 2 * cyclic_count > count;
    if (!set.cyclic) {
      set.notes.push_back("kept whole clips: only " + std::to_string(cyclic_count) + " of " +
                          std::to_string(count) + " clips look cyclic");
    } else {
      int anchor = -1;
      for (int i = 0; i < count && anchor < 0; ++i)
        if (cycles[i].cyclic && cycles[i].phase_from_feet) anchor = i;
      for (int i = 0; i < count && anchor < 0; ++i)
        if (cycles[i].cyclic) anchor = i;
      for (int i = 0; i < count; ++i) {
        CycleSearch& c = cycles[i];
        if (!usable_cycle(c, clips[i].motion.frame_count)) {
          set.notes.push_back(clips[i].name + ": kept whole (" + c.reason + ")");
          continue;
        }
        if (!c.cyclic) set.notes.push_back(clips[i].name + ": cut a cycle although " + c.reason);
        if (!c.phase_from_feet && i != anchor) {
          const int len = static_cast<int>(std::lround(c.period_frames));
          const int a_len = cycles[anchor].end - cycles[anchor].begin;
          const int b = match_phase(tracks[i], len, tracks[anchor], cycles[anchor].begin, a_len);
          const int closing = closing_cycle_length(tracks[i], b, c.period_frames);
          if (closing > 0) c.begin = b, c.end = b + closing;
        }
        begin[i] = c.begin;
        end[i] = c.end;
      }
    }
  }
  auto is_cut = [&](int i) { return set.cyclic && end[i] < clips[i].motion.frame_count; };

  // Reference: the medoid under the pose distance, clips compared after uniform resampling.
  report(0.4, "choosing the reference clip");
  std::vector<PoseTrack> uniform(count);
  for (int i = 0; i < count; ++i) {
    PoseTrack seg;
    seg.frames = tracks[i].frames.middleCols(begin[i], end[i] - begin[i]);
    uniform[i] = resample_track_uniform(seg, 32, is_cut(i));
  }
  set.reference = medoid(uniform);
  const int r = set.reference;
  const bool ref_cut = is_cut(r);
  const int ref_len = end[r] - begin[r];
  const int frames = options.frames > 0 ? options.frames : ref_len;
  const double ref_ft = clips[r].motion.frame_time_s;
  set.frames = frames;
  set.frame_time_s = ref_cut ? ref_ft * ref_len / frames : ref_ft * (ref_len - 1) / (frames - 1);

  // A cut cycle is aligned including its closing frame (the next cycle's first frame), so both
  // ends of the loop are pinned.
  auto segment = [&](int i) {
    PoseTrack seg;
    const int extra = is_cut(i) ? 1 : 0;
    seg.frames = tracks[i].frames.middleCols(begin[i], end[i] - begin[i] + extra);
    return seg;
  };
  const PoseTrack ref_seg = segment(r);

  report(0.5, "time warping");
  std::vector<int> order(count);
  for (int i = 0; i < count; ++i) order[i] = i;
  std::swap(order[0], order[r]);  // the reference first: it fixes the quaternion hemispheres
  std::vector<Eigen::Quaterniond> hemisphere;
  set.clips.resize(count);
  for (int step = 0; step < count; ++step) {
    if (cancel_requested(options.cancel)) return Error{kCancelledError};
    const int i = order[step];
    // The reference keeps its own timing (DTW of a clip with itself can wander through
    // held poses, and the smooth fit would follow it).
    std::vector<double> warp_ref(ref_seg.frame_count());
    for (int k = 0; k < ref_seg.frame_count(); ++k) warp_ref[k] = k;
    if (i != r) {
      const PoseTrack seg = segment(i);
      const Eigen::MatrixXd dist = pose_distance_matrix(ref_seg, seg);
      WarpFitOptions fit;
      fit.loop = is_cut(i);
      warp_ref = fit_smooth_warp(warp_from_path(dtw_align(dist), ref_seg.frame_count()), fit);
    }
    PreparedClip& out = set.clips[i];
    out.name = clips[i].name;
    out.file = clips[i].file;
    out.cycle_begin = begin[i];
    out.cycle_end = end[i];
    out.cut_cycle = is_cut(i);
    out.period_s = out.cut_cycle ? cycles[i].period_frames * clips[i].motion.frame_time_s : 0.0;
    out.self_similarity = cycles[i].self_similarity;
    out.warp.resize(frames);
    for (int k = 0; k < frames; ++k) {
      const double u =
          ref_cut ? double(k) * ref_len / frames : double(k) * (ref_len - 1) / (frames - 1);
      out.warp[k] = begin[i] + sample_warp(warp_ref, u);
    }
    // Each clip keeps its own duration: L frames over its cycle (or whole clip).
    const double own_frame_time_s = clips[i].motion.frame_time_s *
                                    (out.cut_cycle ? double(end[i] - begin[i]) / frames
                                                   : double(end[i] - begin[i] - 1) / (frames - 1));
    out.motion = resample_motion(clips[i].motion, out.warp, own_frame_time_s);
    to_common_frame(out.motion, body, out.cut_cycle);
    if (hemisphere.empty()) hemisphere = hemisphere_references(out.motion, 0);
    make_hemisphere_consistent(out.motion, hemisphere);
    report(0.5 + 0.5 * (step + 1) / count, "time warping");
  }
  return set;
}

Result<PreparedClip> prepare_like(const SourceClip& clip, const Motion& reference, int body_root,
                                  const Eigen::Vector3d& body_forward_local, bool cyclic) {
  const Motion& src = clip.motion;
  if (src.frame_count < 2)
    return Error{label(clip) + ": clip has " + std::to_string(src.frame_count) +
                 (src.frame_count == 1 ? " frame" : " frames") +
                 "; preprocessing needs at least 2"};
  const std::string diff = skeleton_difference(reference.skeleton(), src.skeleton());
  if (!diff.empty()) return Error{label(clip) + ": its skeleton differs from the set's: " + diff};
  if (reference.frame_count < 2) return Error{"the set's reference motion has fewer than 2 frames"};

  SourceClip folded;  // a clip that moves a joint above the set's body root (body_root.h)
  const Motion* used = &clip.motion;
  if (find_body_root({&clip.motion}) != body_root) {
    folded = clip;
    if (fold_into_body_root(folded.motion, body_root)) used = &folded.motion;
  }
  const Motion& own = *used;
  BodyLayout body = analyse_body({&own});  // feet and sides of this clip...
  body.body_root = body_root;              // ...in the set's body frame
  body.forward_local = body_forward_local;
  const std::vector<double> weights = pose_joint_weights(own.skeleton(), body_root);
  const std::vector<Eigen::Quaterniond> refs = hemisphere_references(reference, 0);
  const PoseTrack track = make_pose_track(own, weights, refs, 0, own.frame_count);

  PreparedClip out;
  out.name = clip.name;
  out.file = clip.file;
  out.cycle_end = own.frame_count;
  if (cyclic) {
    const CycleSearch c = find_cycle(own, body, track);
    out.self_similarity = c.self_similarity;
    if (usable_cycle(c, own.frame_count)) {
      out.cut_cycle = true;
      out.cycle_begin = c.begin;
      out.cycle_end = c.end;
      out.period_s = c.period_frames * own.frame_time_s;
    }
  }
  // The prepared reference of a cyclic set is one loop: its frame 0 closes it.
  const int frames = reference.frame_count;
  PoseTrack ref_seg = make_pose_track(reference, weights, refs, 0, frames);
  if (cyclic) {
    ref_seg.frames.conservativeResize(Eigen::NoChange, frames + 1);
    ref_seg.frames.col(frames) = ref_seg.frames.col(0);
  }
  PoseTrack seg;
  seg.frames = track.frames.middleCols(out.cycle_begin,
                                       out.cycle_end - out.cycle_begin + (out.cut_cycle ? 1 : 0));
  WarpFitOptions fit;
  fit.loop = out.cut_cycle;
  const std::vector<double> warp_ref = fit_smooth_warp(
      warp_from_path(dtw_align(pose_distance_matrix(ref_seg, seg)), ref_seg.frame_count()), fit);
  out.warp.resize(frames);
  for (int k = 0; k < frames; ++k) out.warp[k] = out.cycle_begin + warp_ref[k];
  const double own_frame_time_s =
      own.frame_time_s * (out.cut_cycle ? double(out.cycle_end - out.cycle_begin) / frames
                                        : double(own.frame_count - 1) / std::max(1, frames - 1));
  out.motion = resample_motion(own, out.warp, own_frame_time_s);
  to_common_frame(out.motion, body, out.cut_cycle);
  make_hemisphere_consistent(out.motion, refs);
  return out;
}

}  // namespace manimo
