// What the 3D skeleton view draws in one frame: plain data that ui/ fills and render/
// draws. No GL and no GLM here, so ui/ and its headless tests can include it freely.
//
// The handshake each frame (app/cmd_editor.cpp):
//   1. app passes the ui the viewport texture of the previous size (ViewportImage);
//   2. the ui draws its panels, shows the texture with
//        ImGui::Image(image.texture_id, size, image.uv0, image.uv1)
//      and fills a ViewRequest (the size it wants, poses, trails, camera input);
//   3. app renders the request into the viewport texture (same GL name, resized in place),
//      then renders ImGui's draw data, so the image shows this frame's scene.
// By default the app instead draws the view straight into the window where the image would
// be, from an ImGui draw callback the ui adds there (ui::EditorState::view_draw).
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/motion/kinematics.h"
#include "core/motion/skeleton.h"

namespace manimo::render {

// Linear RGBA in [0, 1].
struct Rgba {
  float r = 1, g = 1, b = 1, a = 1;
};

// Colours the view uses by convention, so the synthesised motion and a previewed sample
// are told apart at a glance.
inline constexpr Rgba kSynthesisedColor{0.93f, 0.55f, 0.20f, 1.0f};  // warm orange
inline constexpr Rgba kPreviewColor{0.25f, 0.60f, 0.95f, 1.0f};      // cool blue
inline constexpr Rgba kGhostColor{0.80f, 0.80f, 0.85f, 0.35f};       // translucent grey

// One posed skeleton in world space (file units; the Bandai data is in cm, Y up).
// Valid when parents.size() == joint_positions.size() and every parent index is -1 or
// smaller than its child's. A bone is drawn from each joint to its parent (none where
// parents[j] == -1), and from each joint to its End Site where end_sites[j] differs from
// joint_positions[j]. A joint sphere is drawn where at least one bone meets the joint.
struct SkeletonPose {
  std::vector<Eigen::Vector3d> joint_positions;
  std::vector<int> parents;
  std::vector<Eigen::Vector3d> end_sites;  // optional: empty, or one per joint (WorldPose layout)
  Rgba color = kSynthesisedColor;
  bool ghost = false;    // drawn translucent after the opaque skeletons, casts no shadow
  std::string label;     // for logs and debugging only
  int follow_joint = 0;  // the joint the FollowRoot camera tracks (the body's moving root)
  // Head joints with no bone beyond them (a zero-length End Site, as in the Bandai clips):
  // each is drawn as a head sphere past the joint, along the bone that reaches it.
  std::vector<int> heads;
};

// A polyline in world space, e.g. the root trajectory or a wrist path.
struct Trail {
  std::vector<Eigen::Vector3d> points;
  Rgba color{1, 1, 1, 0.8f};
};

// Mouse gestures over the viewport image this frame, in pixels (the ui reads ImGui's
// mouse state while the image is hovered/dragged and fills these; zero means none).
// Axis views (keys 1, 3, 7 as in Blender's numpad): the figures face +Z, so Front looks at
// them along -Z, Side from +X (screen right is -Z there), Top from above.
enum class ViewPreset { None, Front, Side, Top };

struct CameraInput {
  float orbit_dx_px = 0, orbit_dy_px = 0;  // left drag
  float pan_dx_px = 0, pan_dy_px = 0;      // middle or right drag (or shift+left)
  float zoom_steps = 0;                    // mouse wheel; positive zooms in
  bool frame_requested = false;            // F: frame the drawn skeletons
  bool reset_requested = false;            // a new clip/space loaded: sensible default view
  ViewPreset preset = ViewPreset::None;    // 1 / 3 / 7: look along an axis, framing the skeletons
};

enum class CameraMode { Free, FollowRoot };

// Everything the ui asks of the 3D view for one frame.
struct ViewRequest {
  int width_px = 0, height_px = 0;  // the size the ui shows the image at; <= 0 skips rendering
  // Where the ui shows it: its top-left corner in the window, ImGui display units (for
  // drawing the view straight into the window).
  float x = 0, y = 0;
  std::vector<SkeletonPose> skeletons;
  std::vector<Trail> trails;
  CameraInput camera;
  CameraMode camera_mode = CameraMode::Free;
  bool show_ground = true;
};

// The rendered view as the ui shows it. texture_id is an OpenGL texture name cast for
// ImGui::Image (ImTextureID is void* in ImGui 1.86: pass (ImTextureID)(intptr_t)texture_id).
// GL textures start at the bottom row, hence the flipped v coordinates.
struct ViewportImage {
  std::uintptr_t texture_id = 0;  // 0 before the first frame: show a placeholder
  int width_px = 0, height_px = 0;
  float uv0[2] = {0, 1};
  float uv1[2] = {1, 0};
  // The camera the image was drawn with (projection * view, column-major, world cm to clip
  // space), so the ui can place and drag things drawn in it (the target gizmo).
  bool has_camera = false;
  float view_projection[16] = {};
};

// A SkeletonPose from a skeleton and its forward-kinematics pose (copies positions).
// A floating joint (its translation moves relative to its parent: the Bandai clips' Hips
// under a ground-level joint_Root) gets no bone: its parent is set to -1. `floating` has
// one entry per joint (core/motion/root_motion.h translating_joints); a joint without an entry
// does not float.
inline SkeletonPose make_skeleton_pose(const Skeleton& skeleton, const WorldPose& pose, Rgba color,
                                       bool ghost, const std::vector<bool>& floating,
                                       int follow_joint = 0) {
  SkeletonPose out;
  out.joint_positions = pose.positions;
  out.end_sites = pose.end_sites;
  out.parents.reserve(skeleton.joints.size());
  for (size_t j = 0; j < skeleton.joints.size(); ++j)
    out.parents.push_back(j < floating.size() && floating[j] ? -1 : skeleton.joints[j].parent);
  for (size_t j = 0; j < skeleton.joints.size() && j < pose.positions.size(); ++j) {
    const Joint& joint = skeleton.joints[j];
    std::string name = joint.name;
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    bool leaf = true;
    for (const Joint& other : skeleton.joints) leaf &= other.parent != static_cast<int>(j);
    const bool no_end_bone = !joint.has_end_site || joint.end_site_offset.norm() < 1e-6;
    if (name.find("head") != std::string::npos && leaf && no_end_bone && joint.parent >= 0)
      out.heads.push_back(static_cast<int>(j));
  }
  out.color = color;
  out.ghost = ghost;
  out.follow_joint = follow_joint >= 0 && follow_joint < static_cast<int>(pose.positions.size())
                         ? follow_joint
                         : 0;
  return out;
}

}  // namespace manimo::render
