cmake_minimum_required(VERSION 3.22)
project(manimo VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spectra REQUIRED)
find_package(nanoflann REQUIRED)
find_package(xtensor REQUIRED)  # header-only; its .npy reader for `manimo embed --from-distances`
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(doctest REQUIRED)
find_package(Threads REQUIRED)
find_package(assimp 5 REQUIRED)    # FBX, glTF and Collada import
find_package(TinyGLTF REQUIRED)    # glTF export
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)

add_compile_options(-Wall -Wextra)

# Reliability builds (docs/RELIABILITY.md; scripts/sanitize_configure.sh makes build-asan with
# both): everything under AddressSanitizer + UndefinedBehaviorSanitizer, any report fatal;
# and libFuzzer coverage on everything plus the fuzz targets of tests/fuzz (clang only).
option(MANIMO_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(MANIMO_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(MANIMO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MANIMO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MANIMO_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# --- glad: the OpenGL 3.3 core loader, generated at build time (never committed).
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND glad --api gl:core=3.3 --out-path ${GLAD_DIR} --reproducible --quiet c
  COMMENT "Generating the glad OpenGL 3.3 core loader"
  VERBATIM)
add_library(glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(glad SYSTEM PUBLIC ${GLAD_DIR}/include)
target_compile_options(glad PRIVATE -w)

# --- Libraries: one folder, one target. Each target sees only its own folder and the folders
# of the targets it links: its include root (build/include/<target>/) holds a link to its folder
# alone, so including a header of a library that is not linked is a compile error. The layers,
# lowest first (docs/architecture.md): base <- motion <- bvh, prep <- embed <- space <- demo;
# scene <- render; ui_model <- ui_engine <- ui_actions <- ui_panels; platform; app.
function(manimo_library name dir)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  set(root ${CMAKE_BINARY_DIR}/include/${name})
  get_filename_component(parent ${root}/${dir} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${dir} ${root}/${dir} SYMBOLIC)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*.cpp)
  if(sources)
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC ${root})
    target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${root})
    target_link_libraries(${name} INTERFACE ${ARG_DEPS})
  endif()
endfunction()

# core/: the motion library. No GL, GLFW or ImGui here.
manimo_library(manimo_base core/base DEPS Threads::Threads)
manimo_library(manimo_motion core/motion DEPS manimo_base Eigen3::Eigen)
manimo_library(manimo_bvh core/bvh DEPS manimo_motion assimp::assimp TinyGLTF::TinyGLTF)
manimo_library(manimo_prep core/prep DEPS manimo_motion)
manimo_library(manimo_embed core/embed DEPS manimo_prep Spectra::Spectra nanoflann::nanoflann xtensor)
manimo_library(manimo_space core/space DEPS manimo_embed manimo_bvh)
manimo_library(manimo_demo core/demo DEPS manimo_space nlohmann_json::nlohmann_json)
# core/eval/: `manimo eval`'s measurement, report and PNG chart (stb).
manimo_library(manimo_eval core/eval DEPS manimo_control nlohmann_json::nlohmann_json PkgConfig::STB)
# Physical quantities of motions and solving a space for targets (docs/control.md).
manimo_library(manimo_control core/control DEPS manimo_space PkgConfig::NLOPT)
add_library(manimo_core INTERFACE)  # all of core/, for the command line, tests and benchmarks
target_link_libraries(manimo_core INTERFACE manimo_demo manimo_control manimo_eval)

# render/: OpenGL 3.3 drawing of the scene contract (render/scene/, header-only). No ImGui.
manimo_library(manimo_scene render/scene DEPS manimo_motion)
manimo_library(manimo_render render DEPS manimo_scene glad glm::glm)

# ui/: plain UI state (model), the engine seam's adapter and jobs (engine), the actions on the
# editor state (actions), and the ImGui panels (panels). No raw GL.
manimo_library(manimo_ui_model ui/model DEPS manimo_space manimo_scene nlohmann_json::nlohmann_json)
manimo_library(manimo_ui_engine ui/engine DEPS manimo_ui_model manimo_space manimo_control)
manimo_library(manimo_ui_actions ui/actions DEPS manimo_ui_engine manimo_scene manimo_demo)
manimo_library(manimo_ui_panels ui/panels DEPS manimo_ui_actions PkgConfig::IMGUI)

# app/platform/: the GLFW window, the ImGui backends and compositor, screenshots.
manimo_library(manimo_platform app/platform DEPS manimo_render PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})

# app/: the manimo executable (editor and command-line subcommands).
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
add_executable(manimo ${APP_SOURCES})
set(root ${CMAKE_BINARY_DIR}/include/manimo)
file(MAKE_DIRECTORY ${root})
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/app ${root}/app SYMBOLIC)
target_include_directories(manimo PRIVATE ${root})
target_link_libraries(manimo PRIVATE manimo_core manimo_ui_panels manimo_platform CLI11::CLI11)
target_compile_definitions(manimo PRIVATE MANIMO_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
# `cmake --install build --prefix P`: P/bin/manimo and P/share/manimo/assets, which the
# installed binary finds next to itself (app/cli_support.h: assets_dir).
include(GNUInstallDirs)
install(TARGETS manimo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/manimo/assets)

enable_testing()
add_subdirectory(tests)
if(MANIMO_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
