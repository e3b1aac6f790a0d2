// The editor's window: GLFW with an OpenGL 3.3 core (forward-compatible) context loaded
// by glad, and a Dear ImGui context on the GLFW/OpenGL3 backends. Paths dropped onto the
// window are queued for the ui.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/base/result.h"

struct GLFWwindow;

namespace manimo::app {

struct KeyLatch;
struct MouseLatch;

struct WindowOptions {
  int width_px = 1280, height_px = 720;
  bool vsync = true;
  std::string title = "Manimo";
  std::string imgui_ini_path;  // "" disables ImGui's layout file
};

// Valid between window_create (succeeded) and window_destroy; one per process.
struct Window {
  GLFWwindow* handle = nullptr;
  std::vector<std::string> dropped_paths;  // filled by the drop callback, drained by the app
  std::string imgui_ini_path;              // kept alive: ImGui holds a pointer to it
  std::shared_ptr<KeyLatch> keys;          // taps shorter than a frame (app/platform/key_latch.h)
  std::shared_ptr<MouseLatch> mouse;       // a drag's tail on a slow frame (mouse_latch.h)
};

Status window_create(Window& w, const WindowOptions& options);
void window_destroy(Window& w);

bool window_should_close(const Window& w);
// Polls events and starts an ImGui frame.
void window_begin_frame(Window& w);
// Draws ImGui's draw data (after the caller's ImGui::Render()) into the default
// framebuffer, cleared first, redrawing everything. Call
// window_swap afterwards; a screenshot reads the back buffer in between.
void window_render_imgui(Window& w);
void window_swap(Window& w);

void window_framebuffer_size(const Window& w, int& width_px, int& height_px);
void window_size(const Window& w, int& width_px, int& height_px);

}  // namespace manimo::app
