// Rectangle maths of the UI compositor's damage: every expectation below is computed by hand.
#include <doctest/doctest.h>

#include "dirty_rect_print.h"
#include "render/dirty_rects.h"

using namespace manimo::render;

using manimo::test::Rects;

TEST_CASE("empty rectangles and areas") {
  CHECK(rect_is_empty(DirtyRect{}));
  CHECK(rect_is_empty({5, 5, 5, 10}));   // zero width
  CHECK(rect_is_empty({5, 5, 10, 5}));   // zero height
  CHECK(rect_is_empty({10, 0, 5, 10}));  // inverted
  CHECK_FALSE(rect_is_empty({0, 0, 1, 1}));
  CHECK(rect_area({0, 0, 10, 20}) == 200);
  CHECK(rect_area({2.5f, 1, 4, 3}) == 3);
  CHECK(rect_area({10, 0, 5, 10}) == 0);  // never negative
}

TEST_CASE("union is the bounding box; an empty operand is ignored") {
  CHECK(rect_union({0, 0, 10, 10}, {5, 5, 20, 15}) == DirtyRect{0, 0, 20, 15});
  CHECK(rect_union({0, 0, 10, 10}, {2, 2, 4, 4}) == DirtyRect{0, 0, 10, 10});      // contained
  CHECK(rect_union({30, 30, 40, 40}, {0, 0, 10, 10}) == DirtyRect{0, 0, 40, 40});  // disjoint
  // An empty rectangle at (100, 100) must not stretch the box to it.
  CHECK(rect_union({0, 0, 10, 10}, {100, 100, 100, 120}) == DirtyRect{0, 0, 10, 10});
  CHECK(rect_union({100, 100, 90, 90}, {1, 2, 3, 4}) == DirtyRect{1, 2, 3, 4});
  CHECK(rect_union({5, 5, 5, 5}, {7, 7, 6, 6}) == DirtyRect{});
}

TEST_CASE("intersection: overlap, containment, edge contact, disjoint") {
  CHECK(rect_intersection({0, 0, 10, 10}, {5, 5, 20, 15}) == DirtyRect{5, 5, 10, 10});
  CHECK(rect_intersection({0, 0, 10, 10}, {2, 3, 4, 5}) == DirtyRect{2, 3, 4, 5});
  CHECK(rect_intersection({0, 0, 10, 10}, {10, 0, 20, 10}) == DirtyRect{});  // shared edge only
  CHECK(rect_intersection({0, 0, 10, 10}, {30, 30, 40, 40}) == DirtyRect{});
  CHECK(rect_intersection({0, 0, 10, 10}, {}) == DirtyRect{});
}

TEST_CASE("touching includes shared edges and corners, not gaps") {
  CHECK(rects_touch({0, 0, 10, 10}, {5, 5, 15, 15}));
  CHECK(rects_touch({0, 0, 10, 10}, {10, 0, 20, 10}));        // edge
  CHECK(rects_touch({0, 0, 10, 10}, {10, 10, 20, 20}));       // corner
  CHECK(rects_touch({0, 0, 10, 10}, {2, 2, 3, 3}));           // contained
  CHECK_FALSE(rects_touch({0, 0, 10, 10}, {11, 0, 20, 10}));  // a one-pixel gap
  CHECK_FALSE(rects_touch({0, 0, 10, 10}, {0, 10.5f, 10, 20}));
}

TEST_CASE("merging: no damage, empties dropped") {
  CHECK(merge_dirty_rects({}, 3).empty());
  CHECK(merge_dirty_rects({{}, {4, 4, 4, 9}, {9, 9, 1, 1}}, 3).empty());
  CHECK(merge_dirty_rects({{}, {1, 2, 3, 4}, {}}, 3) == Rects{{1, 2, 3, 4}});
}

TEST_CASE("merging: overlapping, adjacent and contained rectangles become one") {
  CHECK(merge_dirty_rects({{0, 0, 10, 10}, {5, 5, 20, 15}}, 3) == Rects{{0, 0, 20, 15}});
  CHECK(merge_dirty_rects({{0, 0, 10, 10}, {10, 0, 20, 10}}, 3) == Rects{{0, 0, 20, 10}});
  CHECK(merge_dirty_rects({{0, 0, 10, 10}, {10, 10, 20, 20}}, 3) == Rects{{0, 0, 20, 20}});
  CHECK(merge_dirty_rects({{2, 2, 4, 4}, {0, 0, 10, 10}}, 3) == Rects{{0, 0, 10, 10}});
  // The same rectangle twice (a list that changed in place: new and old bounds agree).
  CHECK(merge_dirty_rects({{3, 3, 8, 8}, {3, 3, 8, 8}}, 3) == Rects{{3, 3, 8, 8}});
}

TEST_CASE("merging: a union that reaches a third rectangle takes it in too") {
  // B touches neither A nor C, but A's union with C, {0,0,20,10}, reaches it.
  const DirtyRect A{0, 0, 10, 10}, B{15, 5, 25, 10}, C{8, 0, 20, 2}, D{100, 100, 110, 110};
  CHECK_FALSE(rects_touch(A, B));
  CHECK_FALSE(rects_touch(C, B));
  CHECK(merge_dirty_rects({A, B, C, D}, 3) == Rects{{0, 0, 25, 10}, D});
}

TEST_CASE("merging: disjoint rectangles within the cap stay apart, in order") {
  const Rects in{{0, 0, 10, 10}, {100, 0, 110, 10}, {0, 100, 10, 110}};
  CHECK(merge_dirty_rects(in, 3) == in);
}

TEST_CASE("merging: over the cap, the pair wasting the least area merges first") {
  // Areas 100 each. Bounding-box waste: A+B 300-200 = 100, B+D 1900-200 = 1700,
  // A+D 2100-200 = 1900, anything with C (far away) > 9000. So A and B merge.
  const DirtyRect A{0, 0, 10, 10}, B{20, 0, 30, 10}, C{100, 100, 110, 110}, D{200, 0, 210, 10};
  CHECK(merge_dirty_rects({A, B, C, D}, 3) == Rects{{0, 0, 30, 10}, C, D});
  // Cap 2: then {0,0,30,10} + D wastes 2100 - 400 = 1700, less than anything with C.
  CHECK(merge_dirty_rects({A, B, C, D}, 2) == Rects{{0, 0, 210, 10}, C});
  CHECK(merge_dirty_rects({A, B, C, D}, 1) == Rects{{0, 0, 210, 110}});
}

TEST_CASE("merging: a forced merge that overlaps another rectangle absorbs it") {
  // Four apart, cap 3. A+B wastes 400 - 200 = 200; E (10 x 110) with A or B wastes
  // 2750 - 1200 = 1550; anything with F far more. A+B's box {0,100,40,110} then crosses E,
  // so the two merge as well, leaving two rectangles (fewer than the cap).
  const DirtyRect A{0, 100, 10, 110}, B{30, 100, 40, 110}, E{15, 50, 25, 160},
      F{500, 500, 510, 510};
  CHECK(merge_dirty_rects({A, B, E, F}, 3) == Rects{{0, 50, 40, 160}, F});
}

TEST_CASE("merging: results are disjoint and cover every input") {
  const Rects in{{0, 0, 30, 30},     {25, 25, 60, 40},  {200, 10, 220, 30}, {400, 400, 420, 420},
                 {10, 300, 40, 330}, {600, 0, 640, 20}, {610, 10, 700, 15}};
  const Rects out = merge_dirty_rects(in, 3);
  CHECK(out.size() == 3);
  for (size_t i = 0; i < out.size(); ++i)
    for (size_t j = i + 1; j < out.size(); ++j) CHECK_FALSE(rects_touch(out[i], out[j]));
  for (const DirtyRect& r : in) {
    bool covered = false;
    for (const DirtyRect& o : out) covered |= rect_intersection(r, o) == r;
    CHECK(covered);
  }
}

TEST_CASE("merging with a cap below one behaves as a cap of one (was out of bounds)") {
  CHECK(merge_dirty_rects({{0, 0, 10, 10}}, 0) == Rects{{0, 0, 10, 10}});
  CHECK(merge_dirty_rects({{0, 0, 10, 10}, {20, 20, 30, 30}}, -5) == Rects{{0, 0, 30, 30}});
}

TEST_CASE("display units to framebuffer pixels") {
  // Scale 1, origin 0: whole numbers pass through; clipped to the framebuffer.
  CHECK(rect_display_to_pixels({10, 20, 30, 40}, 0, 0, 1, 1, 100, 100) ==
        DirtyRect{10, 20, 30, 40});
  CHECK(rect_display_to_pixels({-5, 90, 30, 140}, 0, 0, 1, 1, 100, 100) ==
        DirtyRect{0, 90, 30, 100});
  // A display whose origin is not (0, 0) (ImGui's DisplayPos).
  CHECK(rect_display_to_pixels({110, 60, 130, 80}, 100, 50, 1, 1, 640, 480) ==
        DirtyRect{10, 10, 30, 30});
  // Scale 2 (a HiDPI display).
  CHECK(rect_display_to_pixels({10, 20, 30, 40}, 0, 0, 2, 2, 200, 200) ==
        DirtyRect{20, 40, 60, 80});
  // Scale 1.5: {1,1,3,3} covers [1.5, 4.5) pixels, i.e. parts of pixels 1 to 4.
  CHECK(rect_display_to_pixels({1, 1, 3, 3}, 0, 0, 1.5f, 1.5f, 100, 100) == DirtyRect{1, 1, 5, 5});
  // Entirely off the framebuffer, or empty.
  CHECK(rect_display_to_pixels({200, 0, 300, 10}, 0, 0, 1, 1, 100, 100) == DirtyRect{});
  CHECK(rect_display_to_pixels({}, 0, 0, 1, 1, 100, 100) == DirtyRect{});
}

TEST_CASE("scissor boxes count y from the bottom") {
  const ScissorBox s = scissor_box({10, 20, 30, 50}, 100);
  CHECK(s.x == 10);
  CHECK(s.y == 50);  // the rectangle's bottom edge y1 = 50 is 100 - 50 up from the bottom
  CHECK(s.width == 20);
  CHECK(s.height == 30);
  const ScissorBox whole = scissor_box({0, 0, 1280, 720}, 720);
  CHECK((whole.x == 0 && whole.y == 0 && whole.width == 1280 && whole.height == 720));
  const ScissorBox none = scissor_box({5, 5, 5, 9}, 720);
  CHECK((none.width == 0 && none.height == 0));
}

TEST_CASE("subtracting: the bands above, below, left and right of the hole") {
  // A 100 x 100 rectangle with a hole at (20..60, 30..70).
  CHECK(rect_subtract({0, 0, 100, 100}, {20, 30, 60, 70}) ==
        Rects{{0, 0, 100, 30}, {0, 70, 100, 100}, {0, 30, 20, 70}, {60, 30, 100, 70}});
  // The hole reaching three edges leaves one band.
  CHECK(rect_subtract({0, 0, 100, 100}, {-5, 40, 105, 120}) == Rects{{0, 0, 100, 40}});
  // A hole larger than the rectangle leaves nothing; one that misses it leaves it whole.
  CHECK(rect_subtract({10, 10, 20, 20}, {0, 0, 50, 50}).empty());
  CHECK(rect_subtract({10, 10, 20, 20}, {30, 30, 50, 50}) == Rects{{10, 10, 20, 20}});
  CHECK(rect_subtract({10, 10, 20, 20}, DirtyRect{}) == Rects{{10, 10, 20, 20}});
  CHECK(rect_subtract(DirtyRect{}, {0, 0, 5, 5}).empty());
}

TEST_CASE("subtracting: the pieces are disjoint and with the hole make up the rectangle") {
  const DirtyRect a{3, 4, 97, 61}, hole{40, 0, 55, 30};
  const Rects parts = rect_subtract(a, hole);
  float area = rect_area(rect_intersection(a, hole));
  for (size_t i = 0; i < parts.size(); ++i) {
    area += rect_area(parts[i]);
    CHECK(rect_is_empty(rect_intersection(parts[i], hole)));
    for (size_t j = i + 1; j < parts.size(); ++j)
      CHECK(rect_is_empty(rect_intersection(parts[i], parts[j])));
  }
  CHECK(area == rect_area(a));
}

TEST_CASE("a quad's surely painted pixels: rounded inwards and cut to the backend's scissor") {
  // Whole-pixel quad and clip: exactly their intersection.
  CHECK(quad_covered_pixels({100, 50, 500, 350}, {0, 0, 1280, 720}, 720) ==
        DirtyRect{100, 50, 500, 350});
  CHECK(quad_covered_pixels({100, 50, 500, 350}, {200, 100, 300, 200}, 720) ==
        DirtyRect{200, 100, 300, 200});
  // A quad on half pixels paints only the pixels wholly inside it.
  CHECK(quad_covered_pixels({10.5f, 20.5f, 30.5f, 40.5f}, {0, 0, 1280, 720}, 720) ==
        DirtyRect{11, 21, 30, 40});
  // Clip (10.7, 30.5)-(20.2, 40.9): the backend's scissor is x = int(10.7) = 10, width
  // int(9.5) = 9, so columns 10..19; GL y = int(720 - 40.9) = 679, height int(10.4) = 10,
  // so rows 720 - 689 = 31 up to 720 - 679 = 41 counted from the top.
  CHECK(quad_covered_pixels({0, 0, 400, 300}, {10.7f, 30.5f, 20.2f, 40.9f}, 720) ==
        DirtyRect{10, 31, 19, 41});
  CHECK(quad_covered_pixels({0, 0, 400, 300}, {500, 0, 600, 100}, 720) == DirtyRect{});
  CHECK(quad_covered_pixels({0, 0, 400, 300}, DirtyRect{}, 720) == DirtyRect{});
}
