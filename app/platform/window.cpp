#include "app/platform/window.h"

#include <glad/gl.h>
// glad first: GLFW must not pull in the system GL header.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdio>

#include "app/platform/key_latch.h"
#include "app/platform/mouse_latch.h"

namespace manimo::app {

namespace {
std::string g_glfw_error;

void on_glfw_error(int code, const char* description) {
  g_glfw_error = "GLFW error " + std::to_string(code) + ": " + (description ? description : "?");
}

void on_drop(GLFWwindow* handle, int count, const char** paths) {
  auto* w = static_cast<Window*>(glfwGetWindowUserPointer(handle));
  if (!w) return;
  for (int i = 0; i < count; ++i) w->dropped_paths.emplace_back(paths[i]);
}

// Installed before ImGui's backend, which calls it first and then sets io.KeysDown.
void on_key(GLFWwindow* handle, int key, int, int action, int) {
  auto* w = static_cast<Window*>(glfwGetWindowUserPointer(handle));
  if (w && action != GLFW_REPEAT) key_latch_event(*w->keys, key, action == GLFW_PRESS);
}

// Installed before ImGui's backend too: the latch sees each cursor and button event in order.
void on_mouse_button(GLFWwindow* handle, int button, int action, int) {
  auto* w = static_cast<Window*>(glfwGetWindowUserPointer(handle));
  if (w) mouse_latch_button(*w->mouse, button, action == GLFW_PRESS);
}

void on_cursor(GLFWwindow* handle, double x, double y) {
  auto* w = static_cast<Window*>(glfwGetWindowUserPointer(handle));
  if (w) mouse_latch_move(*w->mouse, static_cast<float>(x), static_cast<float>(y));
}

// ImGui 1.86's GLFW backend derives the modifiers from io.KeysDown in its key callback.
void update_modifiers(ImGuiIO& io) {
  const bool* k = io.KeysDown;
  io.KeyCtrl = k[GLFW_KEY_LEFT_CONTROL] || k[GLFW_KEY_RIGHT_CONTROL];
  io.KeyShift = k[GLFW_KEY_LEFT_SHIFT] || k[GLFW_KEY_RIGHT_SHIFT];
  io.KeyAlt = k[GLFW_KEY_LEFT_ALT] || k[GLFW_KEY_RIGHT_ALT];
  io.KeySuper = k[GLFW_KEY_LEFT_SUPER] || k[GLFW_KEY_RIGHT_SUPER];
}
}  // namespace

Status window_create(Window& w, const WindowOptions& options) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit())
    return Error{"cannot open a window (" +
                 (g_glfw_error.empty() ? std::string("no display?") : g_glfw_error) +
                 "); is DISPLAY set? For a headless machine run under xvfb-run"};
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  w.handle = glfwCreateWindow(options.width_px, options.height_px, options.title.c_str(), nullptr,
                              nullptr);
  if (!w.handle) {
    glfwTerminate();
    return Error{"cannot create an OpenGL 3.3 core window (" + g_glfw_error + ")"};
  }
  glfwMakeContextCurrent(w.handle);
  if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress))) {
    window_destroy(w);
    return Error{"cannot load OpenGL 3.3 core functions through glad"};
  }
  glfwSwapInterval(options.vsync ? 1 : 0);
  glfwSetWindowUserPointer(w.handle, &w);
  glfwSetDropCallback(w.handle, on_drop);
  w.keys = std::make_shared<KeyLatch>();
  w.mouse = std::make_shared<MouseLatch>();
  glfwSetMouseButtonCallback(w.handle, on_mouse_button);
  glfwSetCursorPosCallback(w.handle, on_cursor);
  glfwSetKeyCallback(w.handle, on_key);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  w.imgui_ini_path = options.imgui_ini_path;
  io.IniFilename = w.imgui_ini_path.empty() ? nullptr : w.imgui_ini_path.c_str();
  // No keyboard navigation: the editor's arrows and Space are its own (ui/panels/editor.cpp).
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(w.handle, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  return ok_status();
}

void window_destroy(Window& w) {
  if (ImGui::GetCurrentContext()) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  if (w.handle) glfwDestroyWindow(w.handle);
  glfwTerminate();
  w.handle = nullptr;
}

bool window_should_close(const Window& w) { return glfwWindowShouldClose(w.handle); }

void window_begin_frame(Window& w) {
  ImGuiIO& io = ImGui::GetIO();
  key_latch_begin_poll(*w.keys, io.KeysDown);
  update_modifiers(io);
  glfwPollEvents();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  key_latch_end_poll(*w.keys, io.KeysDown);  // a key tapped since the last frame is seen
  // The mouse one change a frame, and a drag's tail before its release.
  mouse_latch_apply(*w.mouse, io.MouseDown, &io.MousePos.x, &io.MousePos.y);
  update_modifiers(io);
  ImGui::NewFrame();
}

void window_render_imgui(Window& w) {
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(w.handle, &fb_w, &fb_h);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fb_w, fb_h);
  glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void window_swap(Window& w) { glfwSwapBuffers(w.handle); }

void window_framebuffer_size(const Window& w, int& width_px, int& height_px) {
  glfwGetFramebufferSize(w.handle, &width_px, &height_px);
}

void window_size(const Window& w, int& width_px, int& height_px) {
  glfwGetWindowSize(w.handle, &width_px, &height_px);
}

}  // namespace manimo::app
