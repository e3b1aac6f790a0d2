# The layer rules are enforced by the build: each probe below is compiled as a part of the
# layer named, and the test checks that the compiler refuses the include that crosses a
# layer the wrong way (and that the allowed control compiles). A script check covers what
# the include roots cannot (system headers such as GLFW, "../" paths): scripts/check_layers.py.
function(layer_probe name library)
  add_executable(${name} EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/layers/${name}.cpp)
  target_link_libraries(${name} PRIVATE ${library})
endfunction()
layer_probe(core_includes_imgui manimo_motion)
layer_probe(render_includes_ui manimo_render)
layer_probe(space_includes_demo manimo_space)
layer_probe(allowed_includes manimo_render)

foreach(probe core_includes_imgui render_includes_ui space_includes_demo)
  add_test(NAME layer_${probe}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${probe})
  set_tests_properties(layer_${probe} PROPERTIES
    # gcc: "fatal error: imgui.h: No such file or directory"; clang: "fatal error: 'imgui.h' file not found".
    PASS_REGULAR_EXPRESSION "${probe}\\.cpp:[0-9]+:[0-9]+: fatal error: [^\n]*(imgui\\.h|ui/model/playback\\.h|core/demo/demo_library\\.h)('? file not found|: No such file)"
    RESOURCE_LOCK layer_build)
endforeach()
add_test(NAME layer_allowed_includes
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target allowed_includes)
set_tests_properties(layer_allowed_includes PROPERTIES RESOURCE_LOCK layer_build)

find_program(LAYER_PYTHON NAMES python3)
if(LAYER_PYTHON)
  add_test(NAME layer_script_check
           COMMAND ${LAYER_PYTHON} ${CMAKE_SOURCE_DIR}/scripts/check_layers.py --self-test
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endif()
