# libFuzzer targets (clang; configured by scripts/sanitize_configure.sh, run by
# scripts/fuzz.sh). The code under test is compiled with -fsanitize=fuzzer-no-link (see the
# MANIMO_FUZZ option); the harnesses link libFuzzer's main.
add_executable(fuzz_bvh fuzz_bvh.cpp)
target_link_libraries(fuzz_bvh PRIVATE manimo_bvh)

add_executable(fuzz_space fuzz_space.cpp)
target_link_libraries(fuzz_space PRIVATE manimo_space)

# The command line's parser: the files of app/ without main and the editor (the window, its
# platform layer and the editor's benchmark scene).
file(GLOB FUZZ_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
list(REMOVE_ITEM FUZZ_CLI_SOURCES ${CMAKE_SOURCE_DIR}/app/main.cpp
     ${CMAKE_SOURCE_DIR}/app/cmd_editor.cpp ${CMAKE_SOURCE_DIR}/app/bench_scene.cpp)
add_executable(fuzz_cli fuzz_cli.cpp ${FUZZ_CLI_SOURCES})
target_include_directories(fuzz_cli PRIVATE ${CMAKE_BINARY_DIR}/include/manimo)
target_link_libraries(fuzz_cli PRIVATE manimo_core CLI11::CLI11)
target_compile_definitions(fuzz_cli PRIVATE MANIMO_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")

foreach(t fuzz_bvh fuzz_space fuzz_cli)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
