# One doctest executable per tests/<folder>/test_*.cpp (the folders mirror the libraries),
# each registered with CTest under its file name. Support code is in tests/support/.
add_library(test_main STATIC support/doctest_main.cpp support/test_support.cpp)
target_link_libraries(test_main PUBLIC manimo_core doctest::doctest)
target_compile_definitions(test_main PUBLIC
  MANIMO_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  MANIMO_BANDAI_DIR="${CMAKE_SOURCE_DIR}/../shared/data/bandai"
  MANIMO_EXE="$<TARGET_FILE:manimo>")
target_include_directories(test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)

# The libraries a test folder links besides all of core/.
set(TEST_LIBS_render manimo_render)
set(TEST_LIBS_ui manimo_ui_panels manimo_render)  # render: the camera the view requests drive
set(TEST_LIBS_platform manimo_platform)

file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(folder ${src} DIRECTORY)
  get_filename_component(folder ${folder} NAME)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE test_main ${TEST_LIBS_${folder}})
  add_dependencies(${name} manimo)  # tests that run the command line need it built
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

include(${CMAKE_CURRENT_SOURCE_DIR}/layers/layer_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/gui/gui_tests.cmake)

# Sources follow the committed .clang-format.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME format_check COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check_format.sh
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endif()
