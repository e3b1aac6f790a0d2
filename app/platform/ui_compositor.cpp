#include "app/platform/ui_compositor.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace manimo::app {

namespace {
std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return h * 0xff51afd7ed558ccdull;
}

std::uint64_t hash_bytes(std::uint64_t h, const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  size_t i = 0;
  // Four independent lanes, folded at the end: a list of thousands of plot points is
  // hashed every frame, and one chain of dependent multiplies would be four times slower.
  std::uint64_t lane[4] = {h, h ^ 0x243f6a8885a308d3ull, h ^ 0x13198a2e03707344ull,
                           h ^ 0xa4093822299f31d0ull};
  for (; i + 32 <= n; i += 32) {
    for (int k = 0; k < 4; ++k) {
      std::uint64_t w;
      std::memcpy(&w, p + i + 8 * k, 8);
      lane[k] = mix(lane[k], w);
    }
  }
  if (i > 0) h = mix(mix(mix(mix(h, lane[0]), lane[1]), lane[2]), lane[3]);
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    h = mix(h, w);
  }
  std::uint64_t tail = 0;
  std::memcpy(&tail, p + i, n - i);
  return mix(h, tail ^ n);
}

std::uint64_t hash_list(const ImDrawList* list) {
  std::uint64_t h = 0x12345678;
  h = hash_bytes(h, list->VtxBuffer.Data, size_t(list->VtxBuffer.Size) * sizeof(ImDrawVert));
  h = hash_bytes(h, list->IdxBuffer.Data, size_t(list->IdxBuffer.Size) * sizeof(ImDrawIdx));
  for (const ImDrawCmd& cmd : list->CmdBuffer) {
    h = hash_bytes(h, &cmd.ClipRect, sizeof cmd.ClipRect);
    h = mix(h, reinterpret_cast<std::uintptr_t>(cmd.TextureId));
    h = mix(h, (std::uint64_t(cmd.VtxOffset) << 32) ^ cmd.IdxOffset ^
                   (std::uint64_t(cmd.ElemCount) << 16));
    h = mix(h, reinterpret_cast<std::uintptr_t>(cmd.UserCallback));
  }
  return h;
}

// The 3D view's commands: an image of its texture, or its draw callback (which paints all
// of its command's clip rectangle).
struct LiveView {
  std::uintptr_t texture = 0;  // 0: none
  ImDrawCallback callback = nullptr;
  bool is_image(const ImDrawCmd& cmd) const {
    return texture != 0 && !cmd.UserCallback &&
           reinterpret_cast<std::uintptr_t>(cmd.TextureId) == texture;
  }
  bool is_callback(const ImDrawCmd& cmd) const { return callback && cmd.UserCallback == callback; }
};

// What damage tracking needs of a list: its hash, owner, whether it shows the live
// view (and its pixels changed: `live_changed`), and where it can have drawn (in
// framebuffer pixels).
// `before` is the list in the same place last frame (or null): when its contents and the
// display are unchanged its bounds are too, and the walk over every index is skipped.
render::DrawListSummary summarize(const ImDrawList* list, const ImDrawData* dd,
                                  const LiveView& live_view, bool live_changed, int w, int h,
                                  const render::DrawListSummary* before, bool same_display) {
  render::DrawListSummary s;
  s.content_hash = hash_list(list);
  s.owner = list->_OwnerName ? list->_OwnerName : "";
  if (live_changed)
    for (const ImDrawCmd& cmd : list->CmdBuffer)
      s.shows_live_texture |= live_view.is_image(cmd) || live_view.is_callback(cmd);
  if (before && same_display && before->content_hash == s.content_hash &&
      before->owner == s.owner) {
    s.bounds_px = before->bounds_px;
    s.live_bounds_px = before->live_bounds_px;
    return s;
  }
  render::DirtyRect live;  // display units: what the live texture or callback paints
  std::vector<render::DrawCommandExtent> extents;
  extents.reserve(size_t(list->CmdBuffer.Size));
  for (const ImDrawCmd& cmd : list->CmdBuffer) {
    if (live_view.is_callback(cmd)) {
      const render::DirtyRect clip{cmd.ClipRect.x, cmd.ClipRect.y, cmd.ClipRect.z, cmd.ClipRect.w};
      extents.push_back({clip, clip});
      live = render::rect_union(live, clip);
      continue;
    }
    if (cmd.ElemCount == 0 || cmd.UserCallback) continue;
    render::DirtyRect v{1e30f, 1e30f, -1e30f, -1e30f};
    const ImDrawVert* vtx = list->VtxBuffer.Data + cmd.VtxOffset;
    const ImDrawIdx* idx = list->IdxBuffer.Data + cmd.IdxOffset;
    for (unsigned k = 0; k < cmd.ElemCount; ++k) {
      const ImVec2 p = vtx[idx[k]].pos;
      v.x0 = std::min(v.x0, p.x), v.y0 = std::min(v.y0, p.y), v.x1 = std::max(v.x1, p.x),
      v.y1 = std::max(v.y1, p.y);
    }
    const render::DirtyRect clip{cmd.ClipRect.x, cmd.ClipRect.y, cmd.ClipRect.z, cmd.ClipRect.w};
    extents.push_back({v, clip});
    if (live_view.is_image(cmd))
      live = render::rect_union(live, render::rect_intersection(v, clip));
  }
  const ImVec2 o = dd->DisplayPos, size = dd->DisplaySize, scale = dd->FramebufferScale;
  const render::DirtyRect display{o.x, o.y, o.x + size.x, o.y + size.y};
  const render::DirtyRect bounds = render::draw_list_bounds(extents, display);
  s.bounds_px = render::rect_display_to_pixels(bounds, o.x, o.y, scale.x, scale.y, w, h);
  // An image or a callback has no anti-aliased edge: its own rectangle, not grown.
  s.live_bounds_px = render::rect_display_to_pixels(render::rect_intersection(live, display), o.x,
                                                    o.y, scale.x, scale.y, w, h);
  return s;
}

// An opaque image's draw command: its quad and clip rectangle in display units.
struct OpaqueQuad {
  render::DirtyRect quad, clip;
};

// The commands drawing `texture` as an axis-aligned quad of full vertex alpha (as
// ImDrawList::AddImage makes it: corners a, b, c, d, indices 0 1 2 0 2 3). With an opaque
// texture they paint every pixel they cover, whatever lay under it. So does `callback`
// over its clip rectangle.
std::vector<OpaqueQuad> opaque_quads(const ImDrawData* dd, const LiveView& live_view) {
  std::vector<OpaqueQuad> out;
  if (!live_view.texture && !live_view.callback) return out;
  for (int l = 0; l < dd->CmdListsCount; ++l) {
    const ImDrawList* list = dd->CmdLists[l];
    for (const ImDrawCmd& cmd : list->CmdBuffer) {
      if (live_view.is_callback(cmd)) {
        const render::DirtyRect clip{cmd.ClipRect.x, cmd.ClipRect.y, cmd.ClipRect.z,
                                     cmd.ClipRect.w};
        out.push_back({clip, clip});
        continue;
      }
      if (!live_view.is_image(cmd) || cmd.ElemCount != 6) continue;
      const ImDrawIdx* i = list->IdxBuffer.Data + cmd.IdxOffset;
      const ImDrawVert* v = list->VtxBuffer.Data + cmd.VtxOffset;
      if (i[3] != i[0] || i[4] != i[2]) continue;
      const ImDrawVert &a = v[i[0]], &b = v[i[1]], &c = v[i[2]], &d = v[i[5]];
      bool opaque = true;
      for (const ImDrawVert* p : {&a, &b, &c, &d})
        opaque &= (p->col & IM_COL32_A_MASK) == IM_COL32_A_MASK;
      if (!opaque || b.pos.x != c.pos.x || b.pos.y != a.pos.y || d.pos.x != a.pos.x ||
          d.pos.y != c.pos.y || !(a.pos.x < c.pos.x && a.pos.y < c.pos.y))
        continue;
      out.push_back({{a.pos.x, a.pos.y, c.pos.x, c.pos.y},
                     {cmd.ClipRect.x, cmd.ClipRect.y, cmd.ClipRect.z, cmd.ClipRect.w}});
    }
  }
  return out;
}

void ensure_canvas(UiCompositor& c, int w, int h) {
  if (c.framebuffer && c.width_px == w && c.height_px == h) return;
  if (!c.framebuffer) {
    glGenFramebuffers(1, &c.framebuffer);
    glGenTextures(1, &c.color_texture);
    glGenRenderbuffers(1, &c.depth_buffer);
  }
  glBindTexture(GL_TEXTURE_2D, c.color_texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glBindFramebuffer(GL_FRAMEBUFFER, c.framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, c.color_texture, 0);
  // The 3D view drawn into the canvas (app/platform/direct_view.h) needs a depth buffer.
  glBindRenderbuffer(GL_RENDERBUFFER, c.depth_buffer);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, c.depth_buffer);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  c.width_px = w;
  c.height_px = h;
  c.history.force_full = true;  // the new texture's pixels are undefined
}
}  // namespace

void ui_compositor_draw(UiCompositor& c, ImDrawData* dd, std::uintptr_t live_texture,
                        bool live_changed) {
  const int w = int(dd->DisplaySize.x * dd->FramebufferScale.x),
            h = int(dd->DisplaySize.y * dd->FramebufferScale.y);
  if (w <= 0 || h <= 0) return;
  if (!c.direct) ensure_canvas(c, w, h);
  const float sx = dd->FramebufferScale.x, sy = dd->FramebufferScale.y;
  const ImVec2 off = dd->DisplayPos;

  const LiveView live_view{live_texture, c.live_callback};
  std::vector<render::DrawListSummary> lists;
  lists.reserve(size_t(dd->CmdListsCount));
  const bool same_display =
      dd->DisplayPos.x == c.display_pos[0] && dd->DisplayPos.y == c.display_pos[1] &&
      dd->DisplaySize.x == c.display_size[0] && dd->DisplaySize.y == c.display_size[1] &&
      dd->FramebufferScale.x == c.display_scale[0] && dd->FramebufferScale.y == c.display_scale[1];
  c.display_pos[0] = dd->DisplayPos.x, c.display_pos[1] = dd->DisplayPos.y;
  c.display_size[0] = dd->DisplaySize.x, c.display_size[1] = dd->DisplaySize.y;
  c.display_scale[0] = dd->FramebufferScale.x, c.display_scale[1] = dd->FramebufferScale.y;
  for (int i = 0; i < dd->CmdListsCount; ++i) {
    const size_t k = size_t(i);
    const render::DrawListSummary* before =
        k < c.history.lists.size() ? &c.history.lists[k] : nullptr;
    lists.push_back(
        summarize(dd->CmdLists[i], dd, live_view, live_changed, w, h, before, same_display));
  }
  const render::FrameDamage damage = render::frame_damage_next(c.history, std::move(lists), w, h);
  const std::vector<DirtyRect>& dirty = damage.dirty_px;
  c.dirty = dirty;
  ++c.frames;
  c.full_frames += damage.full;
  c.redrawn_fraction_sum += damage.redrawn_fraction;

  glBindFramebuffer(GL_FRAMEBUFFER, c.direct ? 0 : c.framebuffer);
  glViewport(0, 0, w, h);
  if (!dirty.empty()) {
    // Keep each command's own clip rectangle to intersect with every dirty rectangle.
    std::vector<ImVec4> clips;
    for (int i = 0; i < dd->CmdListsCount; ++i)
      for (const ImDrawCmd& cmd : dd->CmdLists[i]->CmdBuffer) clips.push_back(cmd.ClipRect);
    const std::vector<OpaqueQuad> opaque = opaque_quads(dd, live_view);
    struct CutList {
      ImDrawList* list;
      int commands, vertices, indices;  // its sizes before the cut
    };
    std::vector<ImDrawList*> touching;
    std::vector<CutList> cut;
    auto to_px = [&](const DirtyRect& u) {
      return DirtyRect{(u.x0 - off.x) * sx, (u.y0 - off.y) * sy, (u.x1 - off.x) * sx,
                       (u.y1 - off.y) * sy};
    };
    for (const DirtyRect& r : dirty) {
      // The dirty rectangle in ImGui's coordinates.
      const DirtyRect d{r.x0 / sx + off.x, r.y0 / sy + off.y, r.x1 / sx + off.x, r.y1 / sy + off.y};
      // What the 3D view's image paints anyway needs no clear: on a software rasteriser a
      // scissored clear is a pass over every pixel of it.
      std::vector<DirtyRect> to_clear{r};
      if (!opaque.empty()) {
        const OpaqueQuad& q = opaque.front();
        const DirtyRect covered = render::quad_covered_pixels(
            to_px(q.quad), to_px(render::rect_intersection(q.clip, d)), h);
        to_clear = render::rect_subtract(r, covered);
      }
      glEnable(GL_SCISSOR_TEST);
      glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
      for (const DirtyRect& part : to_clear) {
        const render::ScissorBox box = render::scissor_box(part, h);
        glScissor(box.x, box.y, box.width, box.height);
        glClear(GL_COLOR_BUFFER_BIT);
      }
      glDisable(GL_SCISSOR_TEST);
      // The backend uploads every vertex of every list it is given: it gets only the lists
      // with a command reaching into d, each cut after the last such command (the plot's
      // thousands of points stay home while only the 3D view beside it is redrawn).
      touching.clear();
      cut.clear();
      size_t k = 0;
      for (int i = 0; i < dd->CmdListsCount; ++i) {
        ImDrawList* list = dd->CmdLists[i];
        int last = -1;
        for (int j = 0; j < list->CmdBuffer.Size; ++j) {
          ImDrawCmd& cmd = list->CmdBuffer[j];
          const ImVec4& o = clips[k++];
          // An empty rectangle (all zero) makes the backend skip the command entirely.
          const DirtyRect clip = render::rect_intersection({o.x, o.y, o.z, o.w}, d);
          cmd.ClipRect = {clip.x0, clip.y0, clip.x1, clip.y1};
          if (!render::rect_is_empty(clip)) last = j;
        }
        if (last < 0) continue;
        touching.push_back(list);
        if (last + 1 == list->CmdBuffer.Size) continue;
        // Vertices are shared by the commands in any order: keep up to the highest one a
        // drawn command uses.
        unsigned vertices = 0;
        for (int j = 0; j <= last; ++j) {
          const ImDrawCmd& cmd = list->CmdBuffer[j];
          if (cmd.UserCallback || cmd.ElemCount == 0 || cmd.ClipRect.z <= cmd.ClipRect.x) continue;
          const ImDrawIdx* idx = list->IdxBuffer.Data + cmd.IdxOffset;
          for (unsigned e = 0; e < cmd.ElemCount; ++e)
            vertices = std::max(vertices, cmd.VtxOffset + unsigned(idx[e]) + 1);
        }
        const ImDrawCmd& end = list->CmdBuffer[last];
        cut.push_back({list, list->CmdBuffer.Size, list->VtxBuffer.Size, list->IdxBuffer.Size});
        list->CmdBuffer.Size = last + 1;
        list->IdxBuffer.Size = std::min(list->IdxBuffer.Size, int(end.IdxOffset + end.ElemCount));
        list->VtxBuffer.Size = std::min(list->VtxBuffer.Size, int(vertices));
      }
      if (!touching.empty()) {
        ImDrawData part = *dd;
        part.CmdLists = touching.data();
        part.CmdListsCount = int(touching.size());
        ImGui_ImplOpenGL3_RenderDrawData(&part);
      }
      for (const CutList& l : cut) {
        l.list->CmdBuffer.Size = l.commands;
        l.list->VtxBuffer.Size = l.vertices;
        l.list->IdxBuffer.Size = l.indices;
      }
    }
    size_t k = 0;
    for (int i = 0; i < dd->CmdListsCount; ++i)
      for (ImDrawCmd& cmd : dd->CmdLists[i]->CmdBuffer) cmd.ClipRect = clips[k++];
  }
  if (!c.direct) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, c.framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

bool back_buffer_is_preserved(const std::function<void()>& swap) {
  // Marks one pixel with a different colour before each swap and reads it back after: if
  // the back buffer still holds the colour just drawn, its contents survive a swap.
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 1, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  bool preserved = true;
  const unsigned char marks[3] = {40, 160, 250};
  for (unsigned char m : marks) {
    glClearColor(m / 255.0f, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    swap();
    unsigned char px[4] = {0, 0, 0, 0};
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    preserved &= std::abs(int(px[0]) - int(m)) <= 1;
  }
  glDisable(GL_SCISSOR_TEST);
  return preserved;
}

void ui_compositor_destroy(UiCompositor& c) {
  if (c.framebuffer) glDeleteFramebuffers(1, &c.framebuffer);
  if (c.color_texture) glDeleteTextures(1, &c.color_texture);
  if (c.depth_buffer) glDeleteRenderbuffers(1, &c.depth_buffer);
  c = UiCompositor{};
}

}  // namespace manimo::app
