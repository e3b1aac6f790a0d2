# Real-window editor tests: they run the built editor under Xvfb (Mesa llvmpipe) and check
# its screenshots and its --log output. Not registered when xvfb-run is absent.
find_program(XVFB_RUN xvfb-run)
find_program(XDOTOOL xdotool)

# Reads a PNG with stb_image and checks that regions hold content.
add_executable(gui_png_check ${CMAKE_CURRENT_SOURCE_DIR}/gui/gui_png_check.cpp)
target_link_libraries(gui_png_check PRIVATE PkgConfig::IMGUI)  # brings libstb's include path and -lstb

if(XVFB_RUN)
  set(XVFB_ARGS -a -s "-screen 0 1280x800x24")
  add_test(NAME gui_editor_screenshot
           COMMAND ${XVFB_RUN} ${XVFB_ARGS} bash ${CMAKE_SOURCE_DIR}/scripts/gui_test_screenshot.sh
                   $<TARGET_FILE:manimo> $<TARGET_FILE:gui_png_check> ${CMAKE_CURRENT_BINARY_DIR}/gui_screenshot)
  # xvfb-run -a races when two start at once: run the window tests one at a time.
  set_tests_properties(gui_editor_screenshot PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 120)
  # The 3D view drawn straight into the window looks as it does through a texture.
  add_test(NAME gui_editor_view_paths
           COMMAND ${XVFB_RUN} ${XVFB_ARGS} bash ${CMAKE_SOURCE_DIR}/scripts/gui_test_view_paths.sh
                   $<TARGET_FILE:manimo> $<TARGET_FILE:gui_png_check> ${CMAKE_CURRENT_BINARY_DIR}/gui_view_paths)
  set_tests_properties(gui_editor_view_paths PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 120)
  # The real data in a real window: a Bandai walk space previews with its skeleton drawn.
  add_test(NAME gui_editor_bandai
           COMMAND ${XVFB_RUN} ${XVFB_ARGS} bash ${CMAKE_SOURCE_DIR}/scripts/gui_test_bandai.sh
                   $<TARGET_FILE:manimo> $<TARGET_FILE:gui_png_check> ${CMAKE_CURRENT_BINARY_DIR}/gui_bandai
                   ${CMAKE_SOURCE_DIR}/../shared/data/bandai)
  set_tests_properties(gui_editor_bandai PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 120 SKIP_RETURN_CODE 77)
  # An installed copy (cmake --install into a temporary prefix) finds its own assets.
  add_test(NAME gui_editor_install
           COMMAND ${XVFB_RUN} ${XVFB_ARGS} bash ${CMAKE_SOURCE_DIR}/scripts/gui_test_install.sh
                   ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gui_install)
  set_tests_properties(gui_editor_install PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 180)
  if(XDOTOOL)
    add_test(NAME gui_editor_click
             COMMAND ${XVFB_RUN} ${XVFB_ARGS} bash ${CMAKE_SOURCE_DIR}/scripts/gui_test_click.sh
                     $<TARGET_FILE:manimo> $<TARGET_FILE:gui_png_check> ${CMAKE_CURRENT_BINARY_DIR}/gui_click)
    set_tests_properties(gui_editor_click PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 120)
    # Pins persist per space file across two editor sessions.
    add_test(NAME gui_editor_pins
             COMMAND ${XVFB_RUN} ${XVFB_ARGS} bash ${CMAKE_SOURCE_DIR}/scripts/gui_test_pins.sh
                     $<TARGET_FILE:manimo> ${CMAKE_CURRENT_BINARY_DIR}/gui_pins)
    set_tests_properties(gui_editor_pins PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 120)
    # The wrist target: real mouse drags on its fields re-solve; the log and a screenshot.
    add_test(NAME gui_editor_target
             COMMAND ${XVFB_RUN} ${XVFB_ARGS} bash ${CMAKE_SOURCE_DIR}/scripts/gui_test_target.sh
                     $<TARGET_FILE:manimo> $<TARGET_FILE:gui_png_check> ${CMAKE_CURRENT_BINARY_DIR}/gui_target
                     ${CMAKE_SOURCE_DIR})
    set_tests_properties(gui_editor_target PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 120)
    # A real shift-drag across the plot makes a strip: the log line and a screenshot.
    add_test(NAME gui_editor_strip
             COMMAND ${XVFB_RUN} ${XVFB_ARGS} bash ${CMAKE_SOURCE_DIR}/scripts/gui_test_strip.sh
                     $<TARGET_FILE:manimo> $<TARGET_FILE:gui_png_check> ${CMAKE_CURRENT_BINARY_DIR}/gui_strip
                     ${CMAKE_SOURCE_DIR})
    set_tests_properties(gui_editor_strip PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 120)
    # Keys tapped faster than a frame still act (Ctrl+O, Enter, keypad Enter in the path fields).
    add_test(NAME gui_editor_keys
             COMMAND ${XVFB_RUN} ${XVFB_ARGS} bash ${CMAKE_SOURCE_DIR}/scripts/gui_test_keys.sh
                     $<TARGET_FILE:manimo> ${CMAKE_CURRENT_BINARY_DIR}/gui_keys ${CMAKE_SOURCE_DIR}/assets)
    set_tests_properties(gui_editor_keys PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 120)
    # The first-use tour: eight screenshots into docs/tour/, shown in docs/editor.md.
    add_test(NAME gui_editor_tour
             COMMAND ${XVFB_RUN} ${XVFB_ARGS} bash ${CMAKE_SOURCE_DIR}/scripts/gui_test_tour.sh
                     $<TARGET_FILE:manimo> $<TARGET_FILE:gui_png_check> ${CMAKE_CURRENT_BINARY_DIR}/gui_tour
                     ${CMAKE_SOURCE_DIR}/docs/tour ${CMAKE_SOURCE_DIR}/../shared/data/bandai
                     ${CMAKE_SOURCE_DIR}/assets)
    set_tests_properties(gui_editor_tour PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 400)
  endif()
else()
  message(STATUS "xvfb-run not found: the real-window editor tests are not registered")
endif()
