// The orbit camera's math, checked against independent projections of known points.
#include <doctest/doctest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "render/camera.h"
#include "render/ground.h"
#include "render/view_renderer.h"

using namespace manimo::render;

namespace {
// Window pixels (x right, y down) of a world point seen by `cam` in a w x h viewport.
glm::vec2 to_pixels(const OrbitCamera& cam, glm::vec3 p, float w, float h) {
  const glm::vec4 clip = camera_projection(cam, w / h) * camera_view(cam) * glm::vec4(p, 1);
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return {(ndc.x * 0.5f + 0.5f) * w, (0.5f - ndc.y * 0.5f) * h};
}

SkeletonPose two_joint_pose(Eigen::Vector3d a, Eigen::Vector3d b) {
  SkeletonPose s;
  s.joint_positions = {a, b};
  s.parents = {-1, 0};
  return s;
}
}  // namespace

TEST_CASE("the eye sits at distance along the yaw/pitch direction") {
  OrbitCamera cam;
  cam.target = {1, 2, 3};
  cam.distance = 10;
  cam.yaw_rad = 0;
  cam.pitch_rad = 0;
  glm::vec3 eye = camera_eye(cam);
  CHECK(eye.x == doctest::Approx(1));
  CHECK(eye.y == doctest::Approx(2));
  CHECK(eye.z == doctest::Approx(13));
  cam.yaw_rad = 3.14159265f / 2;    // a quarter turn puts the camera on +X
  cam.pitch_rad = 3.14159265f / 6;  // 30 degrees up: height = d/2
  eye = camera_eye(cam);
  CHECK(eye.x == doctest::Approx(1 + 10 * std::cos(3.14159265 / 6)).epsilon(1e-5));
  CHECK(eye.y == doctest::Approx(2 + 5).epsilon(1e-5));
  CHECK(eye.z == doctest::Approx(3).epsilon(1e-5));
  // The view matrix puts the target straight ahead at the camera's distance.
  const glm::vec4 t = camera_view(cam) * glm::vec4(cam.target, 1);
  CHECK(t.x == doctest::Approx(0).epsilon(1e-4));
  CHECK(t.y == doctest::Approx(0).epsilon(1e-4));
  CHECK(t.z == doctest::Approx(-10).epsilon(1e-4));
}

TEST_CASE("orbit turns by the sensitivity and clamps the pitch short of the poles") {
  OrbitCamera cam;
  cam.yaw_rad = 0.5f;
  cam.pitch_rad = 0.2f;
  camera_orbit(cam, 10, -5);
  CHECK(cam.yaw_rad == doctest::Approx(0.5 - 10 * cam.orbit_rad_per_px));
  CHECK(cam.pitch_rad == doctest::Approx(0.2 - 5 * cam.orbit_rad_per_px));
  camera_orbit(cam, 0, 100000);
  CHECK(cam.pitch_rad == doctest::Approx(1.5));
  // Looking up from below stops with the eye just above the floor (y = 1), not under it.
  camera_orbit(cam, 0, -100000);
  CHECK(cam.pitch_rad == doctest::Approx(std::asin((1 - cam.target.y) / cam.distance)));
  CHECK(camera_eye(cam).y == doctest::Approx(1).epsilon(1e-3));
  cam.target.y = 1e5f;  // far above the floor the pitch clamp short of the pole applies
  camera_orbit(cam, 0, -100000);
  CHECK(cam.pitch_rad == doctest::Approx(-1.5));
  // Yaw stays bounded however far the user drags.
  camera_orbit(cam, 1e6f, 0);
  CHECK(std::abs(cam.yaw_rad) <= 3.1416f);
}

TEST_CASE("pan moves the point at the target by exactly the dragged pixels") {
  OrbitCamera cam;
  cam.target = {10, 90, -20};
  cam.distance = 400;
  const float w = 800, h = 600;
  const glm::vec3 p = cam.target;
  const glm::vec2 before = to_pixels(cam, p, w, h);
  CHECK(before.x == doctest::Approx(400));
  CHECK(before.y == doctest::Approx(300));
  camera_pan(cam, 37, -22, h);
  const glm::vec2 after = to_pixels(cam, p, w, h);
  CHECK(after.x - before.x == doctest::Approx(37).epsilon(1e-3));
  CHECK(after.y - before.y == doctest::Approx(-22).epsilon(1e-3));
  CHECK(cam.distance == doctest::Approx(400));  // pan does not zoom
}

TEST_CASE("zoom scales the distance per wheel step and stays in range") {
  OrbitCamera cam;
  cam.distance = 100;
  camera_zoom(cam, 2);
  CHECK(cam.distance == doctest::Approx(100 * 0.88 * 0.88));
  camera_zoom(cam, -2);
  CHECK(cam.distance == doctest::Approx(100));
  camera_zoom(cam, 1000);
  CHECK(cam.distance == doctest::Approx(1.0));
  camera_zoom(cam, -100000);
  CHECK(cam.distance == doctest::Approx(15000));
}

TEST_CASE("framing a box keeps all its corners inside the view, wide or tall") {
  Bounds box;
  bounds_add(box, {-30, 0, -10});
  bounds_add(box, {50, 175, 25});
  for (float aspect : {0.5f, 1.0f, 16.0f / 9.0f}) {
    OrbitCamera cam;
    camera_frame(cam, box, aspect);
    CHECK(cam.target.x == doctest::Approx(10));
    CHECK(cam.target.y == doctest::Approx(87.5));
    CHECK(cam.target.z == doctest::Approx(7.5));
    const float h = 600, w = h * aspect;
    float max_extent_px = 0;
    for (int c = 0; c < 8; ++c) {
      const glm::vec3 corner{c & 1 ? box.max.x : box.min.x, c & 2 ? box.max.y : box.min.y,
                             c & 4 ? box.max.z : box.min.z};
      const glm::vec2 px = to_pixels(cam, corner, w, h);
      CHECK(px.x >= 0);
      CHECK(px.x <= w);
      CHECK(px.y >= 0);
      CHECK(px.y <= h);
      max_extent_px =
          std::max({max_extent_px, std::abs(px.x - w / 2) / w, std::abs(px.y - h / 2) / h});
    }
    CHECK(max_extent_px > 0.2f);  // framed, not lost in the distance
  }
  OrbitCamera untouched;
  const float d = untouched.distance;
  camera_frame(untouched, Bounds{}, 1.0f);  // an empty box changes nothing
  CHECK(untouched.distance == d);
}

TEST_CASE("follow moves the target over the root, keeping height and view") {
  OrbitCamera cam;
  cam.target = {0, 90, 0};
  const float yaw = cam.yaw_rad, dist = cam.distance;
  camera_follow(cam, {120, 40, -300});
  CHECK(cam.target.x == doctest::Approx(120));
  CHECK(cam.target.y == doctest::Approx(90));
  CHECK(cam.target.z == doctest::Approx(-300));
  CHECK(cam.yaw_rad == yaw);
  CHECK(cam.distance == dist);
}

TEST_CASE(
    "camera_apply: reset frames the skeletons, gestures act in order, follow tracks the root") {
  ViewRequest req;
  req.width_px = 640;
  req.height_px = 480;
  req.skeletons.push_back(two_joint_pose({200, 0, 0}, {200, 180, 0}));
  req.camera.reset_requested = true;
  OrbitCamera cam;
  cam.yaw_rad = 2.0f;
  camera_apply(cam, req);
  CHECK(cam.yaw_rad == doctest::Approx(OrbitCamera{}.yaw_rad));
  CHECK(cam.target.x == doctest::Approx(200));
  CHECK(cam.target.y == doctest::Approx(90));

  ViewRequest drag;
  drag.width_px = 640;
  drag.height_px = 480;
  drag.camera.zoom_steps = 1;
  const float d = cam.distance;
  camera_apply(cam, drag);
  CHECK(cam.distance == doctest::Approx(d * cam.zoom_factor_per_step));

  ViewRequest follow = req;
  follow.camera = CameraInput{};
  follow.camera_mode = CameraMode::FollowRoot;
  follow.skeletons[0].joint_positions[0] = {-50, 0, 75};
  camera_apply(cam, follow);
  CHECK(cam.target.x == doctest::Approx(-50));
  CHECK(cam.target.z == doctest::Approx(75));
  // The followed joint is the pose's follow_joint (the walking hips under a static root);
  // an index out of range leaves the target where it was.
  follow.skeletons[0].joint_positions[1] = {30, 90, -20};
  follow.skeletons[0].follow_joint = 1;
  camera_apply(cam, follow);
  CHECK(cam.target.x == doctest::Approx(30));
  CHECK(cam.target.z == doctest::Approx(-20));
  follow.skeletons[0].follow_joint = 7;
  camera_apply(cam, follow);
  CHECK(cam.target.x == doctest::Approx(30));
}

TEST_CASE("view presets look along the axes and frame the skeletons") {
  ViewRequest req;
  req.width_px = 640;
  req.height_px = 480;
  req.skeletons.push_back(two_joint_pose({0, 0, 0}, {0, 180, 0}));
  OrbitCamera cam;
  req.camera.preset = ViewPreset::Side;
  camera_apply(cam, req);
  glm::vec3 eye = camera_eye(cam);
  CHECK(eye.x - cam.target.x > 0.99f * cam.distance * std::cos(cam.pitch_rad));  // from +X
  CHECK(std::abs(eye.z - cam.target.z) < 1e-3f * cam.distance);
  CHECK(cam.target.y == doctest::Approx(90));  // framed: the box centre
  // Seen from the side, -Z is to the right of the target on screen.
  const glm::vec2 centre = to_pixels(cam, cam.target, 640, 480);
  CHECK(to_pixels(cam, cam.target + glm::vec3(0, 0, -50), 640, 480).x > centre.x + 10);

  req.camera.preset = ViewPreset::Front;
  camera_apply(cam, req);
  eye = camera_eye(cam);
  CHECK(eye.z - cam.target.z > 0.99f * cam.distance * std::cos(cam.pitch_rad));  // from +Z
  CHECK(to_pixels(cam, cam.target + glm::vec3(50, 0, 0), 640, 480).x >
        to_pixels(cam, cam.target, 640, 480).x + 10);  // +X to the right

  req.camera.preset = ViewPreset::Top;
  camera_apply(cam, req);
  CHECK(cam.pitch_rad >= 1.49f);      // as steep as orbiting allows (86 degrees)
  CHECK(cam.pitch_rad < 1.5707964f);  // stays a valid camera
  CHECK(camera_eye(cam).y > cam.target.y + 0.99f * cam.distance);

  // No preset: the camera stays where it is.
  const float yaw = cam.yaw_rad;
  req.camera.preset = ViewPreset::None;
  cam.yaw_rad = yaw + 0.3f;
  camera_apply(cam, req);
  CHECK(cam.yaw_rad == doctest::Approx(yaw + 0.3f));
}

TEST_CASE("skeleton bounds cover joints and end sites of every pose") {
  std::vector<SkeletonPose> poses{two_joint_pose({0, 0, 0}, {0, 10, 0}),
                                  two_joint_pose({5, 1, -3}, {6, 2, 4})};
  poses[0].end_sites = {{0, 0, 0}, {0, 12, 0}};
  const Bounds b = skeleton_bounds(poses);
  CHECK(b.min.x == 0);
  CHECK(b.min.y == 0);
  CHECK(b.min.z == -3);
  CHECK(b.max.x == 6);
  CHECK(b.max.y == 12);
  CHECK(b.max.z == 4);
  CHECK(skeleton_bounds({}).empty());
}

TEST_CASE(
    "shadow rectangles: overlapping blobs share one, apart ones get their own, none overlap") {
  // Two characters' blobs, each a chain of overlapping squares, far apart.
  std::vector<BlobInstance> blobs{
      {0, 0, 1, 0.5f}, {1.5f, 0, 1, 0.5f}, {100, 50, 2, 0.5f}, {101, 50, 2, 0.5f}, {3, 0, 1, 0.5f}};
  std::vector<glm::vec4> r = shadow_rects(blobs);
  REQUIRE(r.size() == 2);
  CHECK(r[0] == glm::vec4(98, 48, 103, 52));
  CHECK(r[1] == glm::vec4(-1, -1, 4, 1));
  // A blob bridging both merges everything, and a growth that reaches a third merges it too.
  blobs.push_back({50, 25, 60, 0.5f});
  r = shadow_rects(blobs);
  REQUIRE(r.size() == 1);
  CHECK(r[0] == glm::vec4(-10, -35, 110, 85));
  CHECK(shadow_rects({}).empty());
}

TEST_CASE("grid spacing is a 1-2-5 number near a quarter of the character") {
  CHECK(grid_cell_for_scale(170) == doctest::Approx(50));
  CHECK(grid_cell_for_scale(1.7f) == doctest::Approx(0.5));
  CHECK(grid_cell_for_scale(80) == doctest::Approx(20));
  CHECK(grid_cell_for_scale(4000) == doctest::Approx(1000));
}

TEST_CASE("the sky starts at the row from which no ray meets the ground before the far plane") {
  // Looking level: the pixel at row y looks along (0, y t, 1); from 100 up it meets the
  // ground at depth 100 / (-y t), which is the far plane (1000) at y = -0.1 / t.
  const float t = 0.4f;
  const glm::vec3 forward(0, 0, 1), right(t * 1.5f, 0, 0), up(0, t, 0);
  CHECK(ground_far_row(forward, right, up, 100, 1000) == doctest::Approx(-0.1f / t));
  // Looking down, the far row moves up the view; beyond the top nothing is sky.
  const float a = 0.3f;
  const glm::vec3 down(0, -std::sin(a), std::cos(a)),
      tilted_up(0, t * std::cos(a), t * std::sin(a));
  const float row = ground_far_row(down, right, tilted_up, 100, 1000);
  for (float x : {-1.0f, 0.0f, 1.0f}) {
    const glm::vec3 above = down + x * right + (row + 0.01f) * tilted_up;
    const glm::vec3 below = down + x * right + (row - 0.01f) * tilted_up;
    CHECK((above.y >= 0 || 100 / -above.y > 1000));
    CHECK((below.y < 0 && 100 / -below.y < 1000));
  }
  // A rolled view (its right edge tilted) starts the sky where its lower corner is clear.
  const glm::vec3 rolled_right(t * 1.5f, 0.05f, 0);
  CHECK(ground_far_row(forward, rolled_right, up, 100, 1000) ==
        doctest::Approx((0.05f - 0.1f) / t));
  CHECK(ground_far_row(forward, right, glm::vec3(0, -t, 0), 100, 1000) == 1.0f);
}

TEST_CASE("a box's pixels in the view cover its projected corners, or all of the view") {
  OrbitCamera cam;
  cam.target = {0, 90, 0};
  cam.distance = 400;
  const int w = 640, h = 480;
  const glm::mat4 vp = camera_projection(cam, float(w) / float(h)) * camera_view(cam);
  const glm::vec3 lo(-20, 0, -20), hi(20, 170, 20);
  const DirtyRect r = view_box_pixels(vp, lo, hi, w, h);
  REQUIRE_FALSE(rect_is_empty(r));
  CHECK(rect_area(r) < 0.5f * float(w * h));
  for (int i = 0; i < 8; ++i) {
    const glm::vec2 p = to_pixels(
        cam, {i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z}, float(w), float(h));
    CHECK(p.x >= r.x0);
    CHECK(p.x <= r.x1);
    CHECK(p.y >= r.y0);
    CHECK(p.y <= r.y1);
  }
  // Reaching behind the eye: anywhere in the view.
  const glm::vec3 eye = camera_eye(cam);
  CHECK(view_box_pixels(vp, lo, eye + glm::vec3(1), w, h) == DirtyRect{0, 0, float(w), float(h)});
  CHECK(rect_is_empty(view_box_pixels(vp, glm::vec3(1), glm::vec3(-1), w, h)));  // nothing in it
}

TEST_CASE("the view is redrawn exactly when the scene, camera or size changes") {
  ViewRequest req;
  req.width_px = 320;
  req.height_px = 200;
  req.skeletons.push_back(two_joint_pose({0, 0, 0}, {0, 100, 0}));
  req.trails.push_back(Trail{{{0, 0, 0}, {1, 0, 1}}, {}});
  OrbitCamera cam;
  const int w = 320, h = 200;
  const std::uint64_t key = view_request_key(req, cam, w, h);
  CHECK(view_request_key(req, cam, w, h) == key);
  ViewRequest moved = req;
  moved.skeletons[0].joint_positions[1].x() += 1e-3;
  CHECK(view_request_key(moved, cam, w, h) != key);
  ViewRequest recoloured = req;
  recoloured.skeletons[0].color = kPreviewColor;
  CHECK(view_request_key(recoloured, cam, w, h) != key);
  ViewRequest longer_trail = req;
  longer_trail.trails[0].points.push_back({2, 0, 2});
  CHECK(view_request_key(longer_trail, cam, w, h) != key);
  ViewRequest no_ground = req;
  no_ground.show_ground = false;
  CHECK(view_request_key(no_ground, cam, w, h) != key);
  OrbitCamera turned = cam;
  camera_orbit(turned, 3, 0);
  CHECK(view_request_key(req, turned, w, h) != key);
  CHECK(view_request_key(req, cam, w + 1, h) != key);
  // The ui composites the view again only when the key changes (view_renderer_update's
  // result), so every other input that changes the image must change it too.
  ViewRequest ghosted = req;
  ghosted.skeletons[0].ghost = true;
  CHECK(view_request_key(ghosted, cam, w, h) != key);
  ViewRequest fewer = req;
  fewer.skeletons.clear();
  CHECK(view_request_key(fewer, cam, w, h) != key);
  OrbitCamera closer = cam;
  camera_zoom(closer, 1);
  CHECK(view_request_key(req, closer, w, h) != key);
  OrbitCamera panned = cam;
  camera_pan(panned, 5, 0, 200);
  CHECK(view_request_key(req, panned, w, h) != key);
}

TEST_CASE("follow with a preview beside the synthesis keeps both walkers in view") {
  OrbitCamera cam;
  ViewRequest req;
  req.width_px = 800, req.height_px = 600;
  req.camera_mode = CameraMode::FollowRoot;
  // Two walkers 150 cm apart that drift apart as they walk along +Z (different speeds).
  for (int step = 0; step < 40; ++step) {
    const double z_synth = 30.0 * step, z_preview = 45.0 * step;
    req.skeletons = {two_joint_pose({0, 90, z_synth}, {0, 170, z_synth}),
                     two_joint_pose({150, 90, z_preview}, {150, 170, z_preview})};
    camera_apply(cam, req);
    for (const SkeletonPose& s : req.skeletons)
      for (const Eigen::Vector3d& p : s.joint_positions) {
        const glm::vec2 px = to_pixels(cam, {float(p.x()), float(p.y()), float(p.z())}, 800, 600);
        CHECK(px.x >= 0);
        CHECK(px.x <= 800);
        CHECK(px.y >= 0);
        CHECK(px.y <= 600);
      }
  }
  CHECK(cam.target.x == doctest::Approx(75));  // between the two, not on the first only
}
