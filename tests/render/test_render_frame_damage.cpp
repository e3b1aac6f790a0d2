// Frame-to-frame damage decisions of the UI compositor, driven with plain draw-list
// summaries (no window, no GL); expectations computed by hand.
#include <doctest/doctest.h>

#include "dirty_rect_print.h"
#include "render/frame_damage.h"

using namespace manimo::render;

using manimo::test::Rects;

namespace {

DrawListSummary list(std::uint64_t hash, const char* owner, DirtyRect bounds, bool live = false) {
  return {hash, owner, bounds, live, {}};
}

// A 1280 x 720 window with a background list, a plot and a 3D view, after its first frame.
struct ThreeLists {
  std::vector<DrawListSummary> lists{list(1, "Background", {0, 0, 1280, 720}),
                                     list(2, "Plot", {10, 10, 410, 310}),
                                     list(3, "View", {700, 100, 1100, 500})};
  DamageHistory history;
  ThreeLists() { frame_damage_next(history, lists, 1280, 720); }
};
}  // namespace

TEST_CASE("draw list bounds: vertices cut by the clip, one unit of anti-aliasing, whole units") {
  const DirtyRect display{0, 0, 1280, 720};
  CHECK(draw_list_bounds({{{10.2f, 20.7f, 30.5f, 40}, display}}, display) ==
        DirtyRect{9, 19, 32, 41});
  CHECK(draw_list_bounds({{{10.2f, 20.7f, 30.5f, 40}, {0, 0, 25, 100}}}, display) ==
        DirtyRect{9, 19, 26, 41});
  CHECK(draw_list_bounds({{{10, 10, 20, 20}, display}, {{50, 50, 60, 60}, display}}, display) ==
        DirtyRect{9, 9, 61, 61});
  // Clipped to the display, including a display whose origin is not (0, 0).
  CHECK(draw_list_bounds({{{-3, -3, 1279.5f, 10}, display}}, display) == DirtyRect{0, 0, 1280, 11});
  const DirtyRect moved{100, 50, 740, 530};
  CHECK(draw_list_bounds({{{90, 60, 120, 70}, moved}}, moved) == DirtyRect{100, 59, 121, 71});
  CHECK(draw_list_bounds({}, display) == DirtyRect{});
  CHECK(draw_list_bounds({{{5, 5, 5, 5}, display}}, display) == DirtyRect{});
}

TEST_CASE("draw list bounds: a command clipped away entirely adds nothing") {
  // The second command's triangles lie outside its clip, so it draws nothing. (Before the
  // pure module, its inverted cut rectangle was folded in coordinate by coordinate and
  // stretched the bounds to {9, 9, 51, 51}: correct but needlessly large damage.)
  const DirtyRect display{0, 0, 1280, 720};
  const std::vector<DrawCommandExtent> cmds{{{10, 10, 20, 20}, display},
                                            {{100, 100, 200, 200}, {0, 0, 50, 50}}};
  CHECK(draw_list_bounds(cmds, display) == DirtyRect{9, 9, 21, 21});
  CHECK(draw_list_bounds({cmds[1]}, display) == DirtyRect{});
}

TEST_CASE("the first frame redraws the whole window") {
  DamageHistory history;
  const FrameDamage d = frame_damage_next(history, {list(1, "A", {10, 10, 20, 20})}, 640, 480);
  CHECK(d.full);
  CHECK(d.dirty_px == Rects{{0, 0, 640, 480}});
  CHECK(d.redrawn_fraction == 1.0f);
  CHECK(history.lists.size() == 1);
  CHECK(history.width_px == 640);
  CHECK(history.height_px == 480);
  CHECK_FALSE(history.force_full);
}

TEST_CASE("an unchanged frame has no damage") {
  ThreeLists s;
  const FrameDamage d = frame_damage_next(s.history, s.lists, 1280, 720);
  CHECK_FALSE(d.full);
  CHECK(d.dirty_px.empty());
  CHECK(d.redrawn_fraction == 0.0f);
}

TEST_CASE("a list that changed in place dirties its bounds only") {
  ThreeLists s;
  s.lists[1].content_hash = 20;
  const FrameDamage d = frame_damage_next(s.history, s.lists, 1280, 720);
  CHECK_FALSE(d.full);
  CHECK(d.dirty_px == Rects{{10, 10, 410, 310}});
  CHECK(d.redrawn_fraction == doctest::Approx(400.0 * 300.0 / (1280.0 * 720.0)));
  // The next, unchanged frame is clean again: the history took the new hash.
  CHECK(frame_damage_next(s.history, s.lists, 1280, 720).dirty_px.empty());
}

TEST_CASE("a window that moved dirties where it is and where it was") {
  ThreeLists s;
  s.lists[1] = list(21, "Plot", {500, 400, 900, 700});
  const FrameDamage d = frame_damage_next(s.history, s.lists, 1280, 720);
  CHECK_FALSE(d.full);
  // New {500,400,900,700} and old {10,10,410,310} are apart: two passes, new first.
  CHECK(d.dirty_px == Rects{{500, 400, 900, 700}, {10, 10, 410, 310}});
  // A small move overlaps the old place: one pass over the union.
  s.lists[1] = list(22, "Plot", {520, 400, 920, 700});
  CHECK(frame_damage_next(s.history, s.lists, 1280, 720).dirty_px == Rects{{500, 400, 920, 700}});
}

TEST_CASE("a list showing the live texture is redrawn every frame, unchanged or not") {
  ThreeLists s;
  s.lists[2].shows_live_texture = true;
  for (int frame = 0; frame < 3; ++frame) {
    const FrameDamage d = frame_damage_next(s.history, s.lists, 1280, 720);
    CHECK_FALSE(d.full);
    CHECK(d.dirty_px == Rects{{700, 100, 1100, 500}});
  }
}

TEST_CASE("an unchanged list redraws only where its live texture is, a changed one all of it") {
  ThreeLists s;
  s.lists[2].shows_live_texture = true;
  s.lists[2].live_bounds_px = {720, 130, 1080, 490};  // the view, inside the window's frame
  CHECK(frame_damage_next(s.history, s.lists, 1280, 720).dirty_px == Rects{{720, 130, 1080, 490}});
  s.lists[2].content_hash = 33;  // its title or its size changed too
  CHECK(frame_damage_next(s.history, s.lists, 1280, 720).dirty_px == Rects{{700, 100, 1100, 500}});
  s.lists[2].shows_live_texture = false;  // a view not drawn again: nothing
  CHECK(frame_damage_next(s.history, s.lists, 1280, 720).dirty_px.empty());
}

TEST_CASE("reordered, added or removed lists redraw everything") {
  SUBCASE("reordered (a window brought to the front)") {
    ThreeLists s;
    std::swap(s.lists[1], s.lists[2]);
    CHECK(frame_damage_next(s.history, s.lists, 1280, 720).full);
  }
  SUBCASE("renamed owner at the same place") {
    ThreeLists s;
    s.lists[1].owner = "Tooltip";
    CHECK(frame_damage_next(s.history, s.lists, 1280, 720).full);
  }
  SUBCASE("a popup appears") {
    ThreeLists s;
    s.lists.push_back(list(4, "Popup", {100, 100, 120, 120}));
    const FrameDamage d = frame_damage_next(s.history, s.lists, 1280, 720);
    CHECK(d.full);
    CHECK(d.dirty_px == Rects{{0, 0, 1280, 720}});
  }
  SUBCASE("a popup closes") {
    ThreeLists s;
    s.lists.pop_back();
    CHECK(frame_damage_next(s.history, s.lists, 1280, 720).full);
  }
}

TEST_CASE("a resized window redraws everything once, at its new size") {
  ThreeLists s;
  const FrameDamage d = frame_damage_next(s.history, s.lists, 1024, 768);
  CHECK(d.full);
  CHECK(d.dirty_px == Rects{{0, 0, 1024, 768}});
  CHECK(s.history.width_px == 1024);
  CHECK(s.history.height_px == 768);
  CHECK_FALSE(frame_damage_next(s.history, s.lists, 1024, 768).full);
}

TEST_CASE("force_full (a new canvas) redraws everything once") {
  ThreeLists s;
  s.history.force_full = true;
  CHECK(frame_damage_next(s.history, s.lists, 1280, 720).full);
  CHECK(frame_damage_next(s.history, s.lists, 1280, 720).dirty_px.empty());
}

TEST_CASE("damage above 85% of the window becomes one full pass") {
  DamageHistory history;
  std::vector<DrawListSummary> lists{list(1, "A", {0, 0, 85, 100})};
  frame_damage_next(history, lists, 100, 100);
  lists[0].content_hash = 2;  // 85 x 100 = 8500: exactly 85%, not above
  FrameDamage d = frame_damage_next(history, lists, 100, 100);
  CHECK_FALSE(d.full);
  CHECK(d.dirty_px == Rects{{0, 0, 85, 100}});
  CHECK(d.redrawn_fraction == doctest::Approx(0.85));
  lists[0] = list(3, "A", {0, 0, 86, 100});  // old 85 x 100 and new 86 x 100: 8600 > 8500
  d = frame_damage_next(history, lists, 100, 100);
  CHECK(d.full);
  CHECK(d.dirty_px == Rects{{0, 0, 100, 100}});
  CHECK(d.redrawn_fraction == 1.0f);
}

TEST_CASE("many changed lists are merged to at most three passes") {
  DamageHistory history;
  std::vector<DrawListSummary> lists{list(1, "A", {0, 0, 10, 10}), list(2, "B", {20, 0, 30, 10}),
                                     list(3, "C", {100, 100, 110, 110}),
                                     list(4, "D", {200, 0, 210, 10})};
  frame_damage_next(history, lists, 640, 480);
  for (DrawListSummary& l : lists) l.content_hash += 10;
  const FrameDamage d = frame_damage_next(history, lists, 640, 480);
  CHECK(int(d.dirty_px.size()) == kMaxDirtyRects);
  CHECK(d.dirty_px == Rects{{0, 0, 30, 10}, {100, 100, 110, 110}, {200, 0, 210, 10}});
  CHECK(d.redrawn_fraction == doctest::Approx(500.0 / (640.0 * 480.0)));
}

TEST_CASE("a changed list that shows nothing, before or now, dirties nothing") {
  DamageHistory history;
  std::vector<DrawListSummary> lists{list(1, "Empty", {})};
  frame_damage_next(history, lists, 640, 480);
  lists[0].content_hash = 2;
  const FrameDamage d = frame_damage_next(history, lists, 640, 480);
  CHECK_FALSE(d.full);
  CHECK(d.dirty_px.empty());
}

TEST_CASE("a list that disappears from view dirties where it was") {
  ThreeLists s;
  s.lists[1] = list(99, "Plot", {});  // collapsed: draws nothing now
  CHECK(frame_damage_next(s.history, s.lists, 1280, 720).dirty_px == Rects{{10, 10, 410, 310}});
}

TEST_CASE("no frame without area: no damage, history kept") {
  ThreeLists s;
  s.lists[1].content_hash = 50;
  const FrameDamage d = frame_damage_next(s.history, s.lists, 0, 720);
  CHECK(d.dirty_px.empty());
  CHECK_FALSE(d.full);
  CHECK(s.history.width_px == 1280);
  CHECK(s.history.lists[1].content_hash == 2);
  // Back at full size, the change is still seen.
  CHECK(frame_damage_next(s.history, s.lists, 1280, 720).dirty_px == Rects{{10, 10, 410, 310}});
}
