// Turns the editor state (synthesised motion, previewed sample, playback time, options)
// into the world-space skeletons and trails render/ draws.
#pragma once
#include <string>

#include "core/motion/body_joints.h"  // moving_root_joint, right_wrist_joint
#include "core/motion/motion.h"
#include "render/scene/scene.h"
#include "ui/actions/editor_state.h"

namespace manimo::ui {

// The pose of `motion` at the playback position (joint and End Site positions linearly
// blended between the two nearest frames), moved by `offset`. A cyclic motion is carried
// forward by one cycle's root displacement per completed loop, so a looping walk keeps
// walking without a jump. Bones follow render::make_skeleton_pose's rule.
render::SkeletonPose pose_at(const Motion& motion, const Playback& playback, render::Rgba color,
                             bool ghost, const Eigen::Vector3d& offset = Eigen::Vector3d::Zero());
// The same with what is derived from the motion given, as fill_scene passes it from its
// cache: the cycle's root displacement (used only when playback is cyclic), the floating
// joints (no bone to their parent) and the root joint the camera follows.
render::SkeletonPose pose_at(const Motion& motion, const Playback& playback, render::Rgba color,
                             bool ghost, const Eigen::Vector3d& offset,
                             const MotionSceneCache& derived);

// The skeletons and trails for this frame (camera input and viewport size are left to the caller).
// What is derived from each motion (root joint, cycle displacement, trail tracks, the
// side-by-side offset) comes from SynthesisState::scene / PreviewState::scene, refreshed
// here when the motion's revision changes, so a frame costs two poses, not a pass of
// forward kinematics over every frame of both clips.
void fill_scene(EditorState& state, render::ViewRequest& request);
// The same without touching the caches: everything is derived afresh (the reference the
// cached path must equal).
void fill_scene(const EditorState& state, render::ViewRequest& request);

}  // namespace manimo::ui
