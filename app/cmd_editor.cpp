// `manimo [PATHS...] [--log] [--screenshot PATH] [--bench-frames N [--bench-step S]
//  [--bench-build]] [--width W --height H]`:
// the editor's window and main loop. Each frame: poll events, let the ui draw its panels
// and say what the 3D view shows, update the view renderer with that, render ImGui (which
// draws the view straight into the window from a draw callback, or shows the offscreen
// texture it was rendered into with --view-texture), write a screenshot if one was asked
// for (F12 or --screenshot), swap.
#include <imgui.h>
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/bench_scene.h"
#include "app/cli_support.h"
#include "app/commands.h"
#include "app/platform/direct_view.h"
#include "app/platform/screenshot.h"
#include "app/platform/ui_compositor.h"
#include "app/platform/window.h"
#include "core/control/target.h"
#include "render/view_renderer.h"
#include "ui/actions/editor_actions.h"
#include "ui/actions/space_cache.h"
#include "ui/engine/engine_core.h"
#include "ui/model/settings.h"
#include "ui/panels/editor.h"

namespace manimo::app {

namespace {
// SIGTERM/SIGINT end the main loop cleanly, so settings are still saved (tests stop the
// editor this way).
std::atomic<bool> g_stop_requested{false};
void on_stop_signal(int) { g_stop_requested = true; }

struct EditorOptions {
  std::vector<std::string> paths;
  bool log = false;
  std::string screenshot_path;
  std::string target;  // --target wrist_end=X,Y,Z: the wrist target, solved on opening
  int screenshot_frames =
      10;  // frames after start-up builds finish: the layout settles, the plot fits
  int bench_frames = 0;
  int bench_points = 5000;
  bool bench_build = false;  // keep a space building on the worker while frames are timed
  // The skeletons' clip advances by this each frame (0: by the wall clock). One clip frame
  // (1/60 s) makes every frame draw the 3D view anew, whatever the frame rate.
  double bench_step_s = 0;
  int width_px = 1280, height_px = 720;
  bool size_given = false;
  bool vsync = true;
  bool full_redraw = false;   // redraw the whole ImGui frame every frame (for comparison)
  bool view_texture = false;  // render the 3D view into a texture shown as an image (comparison)
  bool ui_canvas = false;     // composite through the canvas even if the back buffer survives
};

constexpr int kBenchWarmupFrames = 10;  // shader compiles and first allocations are not measured
// A screenshot is taken even if a build hangs; well below the CTest TIMEOUT (120 s) of the
// gui tests in tests/gui/gui_tests.cmake, so this fallback can fire before CTest kills us.
constexpr double kScreenshotWaitLimit_s = 60;

double process_cpu_ms() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
         (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

// Frame-time statistics over the measured frames; cpu_ms is this process's CPU time per
// frame (all threads, llvmpipe's included), which is less sensitive to other load.
void print_bench(const std::vector<double>& frame_ms, double cpu_ms_total) {
  std::vector<double> sorted = frame_ms;
  std::sort(sorted.begin(), sorted.end());
  double sum = 0;
  for (double ms : frame_ms) sum += ms;
  const double mean = sum / double(frame_ms.size());
  const size_t p95_index = std::min(sorted.size() - 1, size_t(0.95 * double(sorted.size())));
  std::printf("frames=%zu mean_ms=%.3f p95_ms=%.3f fps=%.1f cpu_ms=%.3f\n", frame_ms.size(), mean,
              sorted[p95_index], 1000.0 / mean, cpu_ms_total / double(frame_ms.size()));
  std::fflush(stdout);
}

// ui::EditorState::opaque_image_begin: the 3D view's image is opaque, so it is drawn without
// blending; the ImDrawCallback_ResetRenderState the editor adds after it turns blending back on.
void opaque_image_begin(const ImDrawList*, const ImDrawCmd*) { glDisable(GL_BLEND); }

std::string demo_dir() { return assets_dir() + "/demo"; }

// --bench-build's workload: the demo grabs built in the background (the editor's demo
// parameters), started again whenever the last one finished.
ui::BuildRequest bench_build_request() {
  ui::BuildRequest r;
  r.name = "bench grabs";
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(demo_dir() + "/grab", ec))
    if (e.path().extension() == ".bvh") r.files.push_back(e.path().string());
  std::sort(r.files.begin(), r.files.end());
  r.params.samples = 600;
  r.params.cycle = CycleMode::None;
  r.activate = false;
  return r;
}

int run(const EditorOptions& o) {
  const bool scripted = o.bench_frames > 0 || !o.screenshot_path.empty();
  // Scripted runs use the default layout and leave the user's settings alone.
  ui::Settings settings;
  std::string settings_message;
  std::error_code ec;
  if (!scripted && !ui::settings_path().empty() &&
      std::filesystem::exists(ui::settings_path(), ec)) {
    if (Result<ui::Settings> loaded = ui::load_settings(ui::settings_path()))
      settings = *loaded;
    else
      settings_message = loaded.error();
  }
  Window window;
  WindowOptions wo;
  wo.width_px = o.size_given || scripted ? o.width_px : settings.window_width;
  wo.height_px = o.size_given || scripted ? o.height_px : settings.window_height;
  wo.vsync = o.vsync && !scripted;
  if (Status s = window_create(window, wo); !s) {
    std::fprintf(stderr, "manimo: %s\n", s.error().c_str());
    return 1;
  }
  render::ViewRenderer view;
  if (Status s = render::view_renderer_create(view, 640, 480); !s) {
    std::fprintf(stderr, "manimo: %s\n", s.error().c_str());
    window_destroy(window);
    return 1;
  }

  UiCompositor compositor;
  compositor.direct =
      !o.full_redraw && !o.ui_canvas && back_buffer_is_preserved([&] { window_swap(window); });
  ui::EditorState state;
  ui::editor_init(state, settings, o.log);
  state.opaque_image_begin = opaque_image_begin;
  // The view goes straight into the window (or the compositor's canvas, which has a depth
  // buffer and alpha) unless the window lacks either.
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  const bool direct_view = !o.view_texture && ((!compositor.direct && !o.full_redraw) ||
                                               bound_framebuffer_can_show_view());
  DirectView direct;
  direct.renderer = &view;
  if (direct_view) {
    state.view_draw = direct_view_draw;
    state.view_draw_data = &direct;
    compositor.live_callback = direct_view_draw;
  }
  if (!o.target.empty()) {
    Result<QuantityTarget> t = parse_quantity_target(o.target);
    if (!t || (t->id != QuantityId::wrist_peak && t->id != QuantityId::wrist_end) ||
        t->component >= 0) {
      std::fprintf(stderr, "manimo: %s\n",
                   t ? "--target takes wrist_peak=X,Y,Z or wrist_end=X,Y,Z in the editor"
                     : t.error().c_str());
      window_destroy(window);
      return 1;
    }
    state.target.enabled = true;
    state.target.quantity = t->id == QuantityId::wrist_peak ? 0 : 1;
    state.target.value = {t->value[0], t->value[1], t->value[2]};
  }
  if (!scripted) {
    state.pins_path = ui::pins_path();                // scripted runs leave saved pins alone too
    state.built_spaces_dir = ui::built_spaces_dir();  // and keep no builds
  }
  const ui::Engine engine = ui::make_core_engine();
  if (!settings_message.empty()) ui::editor_error(state, settings_message);  // defaults are in use
  BenchScene bench;
  if (o.bench_frames > 0) {
    ui::editor_add_space(state, ui::make_benchmark_space(o.bench_points), true);
    Result<BenchScene> loaded = load_bench_scene(demo_dir() + "/walk/walk_normal_1.bvh");
    if (!loaded) {
      std::fprintf(stderr, "manimo: %s\n", loaded.error().c_str());
      return 1;
    }
    bench = std::move(*loaded);
  } else {
    ui::editor_open_paths(state, engine,
                          o.paths.empty() ? std::vector<std::string>{demo_dir()} : o.paths);
  }

  std::vector<double> frame_ms;
  frame_ms.reserve(size_t(std::max(o.bench_frames, 0)));
  double cpu_at_start = 0;
  int exit_code = 0;
  using Clock = std::chrono::steady_clock;
  const Clock::time_point started = Clock::now();
  Clock::time_point last = started;
  int settled_frames = 0;
  int bench_builds = 0;
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGINT, on_stop_signal);
  for (int frame = 0; !window_should_close(window) && !g_stop_requested; ++frame) {
    window_begin_frame(window);
    if (!window.dropped_paths.empty()) {
      ui::editor_open_paths(state, engine, window.dropped_paths);
      window.dropped_paths.clear();
    }
    const Clock::time_point now = Clock::now();
    const double dt_s = std::chrono::duration<double>(now - last).count();
    last = now;
    if (o.bench_frames > 0 && frame == kBenchWarmupFrames) cpu_at_start = process_cpu_ms();
    if (o.bench_frames > 0 && frame > kBenchWarmupFrames) frame_ms.push_back(dt_s * 1000.0);
    if (o.bench_build && o.bench_frames > 0 && frame >= kBenchWarmupFrames &&
        !ui::editor_builds_pending(state) &&
        ui::editor_start_build(state, engine, bench_build_request()))
      ++bench_builds;

    ui::SceneRequest request =
        ui::editor_frame(state, engine, render::view_renderer_image(view), dt_s);
    if (o.bench_frames > 0 && request.view.skeletons.size() < 2)
      bench_scene_fill(bench, o.bench_step_s > 0 ? o.bench_step_s : dt_s, request.view);
    direct.x = request.view.x, direct.y = request.view.y;
    const bool view_changed = direct_view ? render::view_renderer_update(view, request.view)
                                          : render::view_renderer_draw(view, request.view);
    ImGui::Render();
    if (o.full_redraw) {
      window_render_imgui(window);
    } else {
      // A view texture that was not rendered again shows what the window already holds.
      ui_compositor_draw(compositor, ImGui::GetDrawData(),
                         render::view_renderer_image(view).texture_id, view_changed);
    }

    // --screenshot waits for the start-up builds (the plot would be empty), then lets the
    // layout settle for screenshot_frames frames.
    if (!o.screenshot_path.empty() && ui::editor_builds_pending(state) &&
        std::chrono::duration<double>(now - started).count() < kScreenshotWaitLimit_s)
      settled_frames = 0;
    else
      ++settled_frames;
    const bool auto_shot = !o.screenshot_path.empty() && settled_frames == o.screenshot_frames;
    const std::string shot = auto_shot ? o.screenshot_path : request.screenshot_path;
    if (!shot.empty()) {
      int w = 0, h = 0;
      window_framebuffer_size(window, w, h);
      const Status written = screenshot_write_png(shot, w, h);
      ui::editor_report_screenshot(state, shot, written);
      if (!written) {
        std::fprintf(stderr, "manimo: %s\n", written.error().c_str());
        if (auto_shot) exit_code = 1;
      }
    }
    window_swap(window);
    if (auto_shot || request.quit) break;
    if (o.bench_frames > 0 && int(frame_ms.size()) >= o.bench_frames) {
      print_bench(frame_ms, process_cpu_ms() - cpu_at_start);
      if (o.bench_build) std::printf("builds_started=%d\n", bench_builds);
      if (!o.full_redraw)
        std::printf(
            "ui_redrawn_fraction=%.3f full_redraws=%ld direct_to_back_buffer=%d view_drawn=%s\n",
            compositor.redrawn_fraction_sum / double(std::max(compositor.frames, 1L)),
            compositor.full_frames, int(compositor.direct),
            direct_view ? "into_window" : "texture");
      break;
    }
  }
  ui::editor_stop_jobs(state);  // no worker may outlive the window and engine below
  ui::editor_save_pins(state);  // normally a no-op: every frame already wrote its pin changes
  if (!scripted && !ui::settings_path().empty()) {
    int w = 0, h = 0;
    window_size(window, w, h);
    if (Status s =
            ui::save_settings(ui::settings_path(), ui::editor_settings_for_save(state, w, h));
        !s)
      std::fprintf(stderr, "manimo: %s\n", s.error().c_str());
  }
  ui_compositor_destroy(compositor);
  render::view_renderer_destroy(view);
  window_destroy(window);
  return exit_code;
}
}  // namespace

int run_editor(int argc, char** argv) {
  CLI::App cli{
      "Manimo editor: open a space file, or BVH files/folders of one motion type.\n"
      "With no paths it opens the demo library."};
  EditorOptions o;
  cli.add_option("paths", o.paths, "a space file, or BVH files and folders");
  cli.add_flag("--log", o.log, "print each user action as one line on stdout");
  cli.add_option("--target", o.target,
                 "a wrist target to solve for on opening: wrist_peak=X,Y,Z or wrist_end=X,Y,Z "
                 "(cm, the body frame at the motion's start)");
  cli.add_option("--screenshot", o.screenshot_path,
                 "draw the first frames, save the window as PNG, exit");
  cli.add_option("--screenshot-frames", o.screenshot_frames,
                 "frames drawn after the start-up builds before --screenshot saves")
      ->check(CLI::Range(1, 100000));
  cli.add_option(
         "--bench-frames", o.bench_frames,
         "draw N frames (vsync off) with the plot full and two skeletons, print frame times, exit")
      ->check(CLI::Range(1, 10000000));
  cli.add_option("--bench-points", o.bench_points, "plot points for --bench-frames")
      ->check(CLI::Range(1, 1000000));
  cli.add_option("--bench-step", o.bench_step_s,
                 "with --bench-frames: advance the skeletons by S seconds a frame, not by the "
                 "clock (1/60 s: every frame draws the 3D view anew)")
      ->check(CLI::Range(0.0, 10.0));
  cli.add_flag("--bench-build", o.bench_build,
               "with --bench-frames: keep a space building in the background while timing");
  auto* w = cli.add_option("--width", o.width_px, "window width in pixels")
                ->check(CLI::Range(320, 16384));
  auto* h = cli.add_option("--height", o.height_px, "window height in pixels")
                ->check(CLI::Range(240, 16384));
  cli.add_flag("!--no-vsync", o.vsync, "do not wait for the display's refresh");
  cli.add_flag("--full-redraw", o.full_redraw,
               "redraw every panel every frame (no damage tracking)");
  cli.add_flag("--view-texture", o.view_texture,
               "render the 3D view into a texture the ui shows as an image, not straight into "
               "the window (for comparison)");
  cli.add_flag("--ui-canvas", o.ui_canvas,
               "composite the ui through an offscreen canvas even where the window's back "
               "buffer survives a swap (for comparison)");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }
  o.size_given = w->count() > 0 || h->count() > 0;
  return run(o);
}

}  // namespace manimo::app
