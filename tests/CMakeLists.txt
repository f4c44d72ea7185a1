find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB C3D_UNIT_TESTS CONFIGURE_DEPENDS unit/*.cpp)
c3d_add_executable(c3d_unit_tests ${C3D_UNIT_TESTS})
target_link_libraries(c3d_unit_tests PRIVATE c3d::core GTest::gtest_main)
add_dependencies(c3d_unit_tests c3d)  # tests run the c3d executable
target_compile_definitions(c3d_unit_tests PRIVATE
  C3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  C3D_REFERENCE_DIR="${CMAKE_SOURCE_DIR}/tests/reference/eval"
  C3D_BINARY="$<TARGET_FILE:c3d>")
gtest_discover_tests(c3d_unit_tests DISCOVERY_TIMEOUT 60)
# The journal tests edit SQLite files directly and reach the sample codec.
find_package(SQLite3 REQUIRED)
target_link_libraries(c3d_unit_tests PRIVATE SQLite::SQLite3)
target_include_directories(c3d_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/core/src)
# The recording process that the crash tests SIGKILL.
c3d_add_executable(journal_crash_child long/journal_crash_child.cpp)
target_link_libraries(journal_crash_child PRIVATE c3d::core)
add_dependencies(c3d_unit_tests journal_crash_child)
target_compile_definitions(c3d_unit_tests PRIVATE
  C3D_JOURNAL_CRASH_CHILD="$<TARGET_FILE:journal_crash_child>")
# Long tests (ctest -L long): the journal's crash loop.
file(GLOB C3D_LONG_TESTS CONFIGURE_DEPENDS long/test_*.cpp)
c3d_add_executable(c3d_long_tests ${C3D_LONG_TESTS})
target_link_libraries(c3d_long_tests PRIVATE c3d::core SQLite::SQLite3 GTest::gtest_main)
target_include_directories(c3d_long_tests PRIVATE ${CMAKE_SOURCE_DIR}/core/src unit)
add_dependencies(c3d_long_tests journal_crash_child)
target_compile_definitions(c3d_long_tests PRIVATE
  C3D_JOURNAL_CRASH_CHILD="$<TARGET_FILE:journal_crash_child>")
gtest_discover_tests(c3d_long_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS long TIMEOUT 900)
add_subdirectory(fuzz)  # the journal readers' fuzz targets (ctest -L long)

# One test program per module (tests/<dir>/<prefix>*.cpp), so each builds and
# fails on its own. A suite exists once its first test file does. TOOLS are the
# executables its tests run: built with it, their paths as C3D_<TOOL>_BINARY.
function(c3d_add_module_tests target pattern)
  cmake_parse_arguments(ARG "" "" "LIBS;TOOLS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${pattern})
  if(NOT sources)
    return()
  endif()
  c3d_add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit)
  target_compile_definitions(${target} PRIVATE
    C3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}" C3D_BINARY="$<TARGET_FILE:c3d>"
    C3D_BINARY_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(${target} c3d)
  foreach(tool IN LISTS ARG_TOOLS)
    if(TARGET ${tool})
      add_dependencies(${target} ${tool})
      string(REGEX REPLACE "^c3d-" "" stem ${tool})
      string(TOUPPER ${stem} stem)
      target_compile_definitions(${target} PRIVATE C3D_${stem}_BINARY="$<TARGET_FILE:${tool}>")
    endif()
  endforeach()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
endfunction()
if(TARGET c3d_sim_synth)
  c3d_add_module_tests(c3d_synth_tests sim/synth_*.cpp LIBS c3d::sim_synth TOOLS c3d-sim)
endif()
if(TARGET c3d_sim_render)
  c3d_add_module_tests(c3d_render_tests sim/render_*.cpp LIBS c3d::sim_render TOOLS c3d-sim)
endif()
if(TARGET c3d_grader)
  c3d_add_module_tests(c3d_grader_tests grader/*.cpp LIBS c3d::grader TOOLS c3d-grade)
  # The integrity tests forge journals with raw SQL (journal_test_support.h's RawDb).
  target_include_directories(c3d_grader_tests PRIVATE ${CMAKE_SOURCE_DIR}/core/src)
endif()
# User tools: define_tool and applications in the kernel and at the PIP, performed by the
# synthesizer, and exercises that ship or forbid them.
c3d_add_module_tests(c3d_user_tools_tests user_tools/test_*.cpp LIBS c3d::core)
if(TARGET c3d_sim_synth)
  c3d_add_module_tests(c3d_user_tools_synth_tests user_tools/synth_*.cpp LIBS c3d::sim_synth)
endif()
if(TARGET c3d_grader)
  c3d_add_module_tests(c3d_user_tools_grader_tests user_tools/grader_*.cpp LIBS c3d::grader)
endif()
if(TARGET c3d_ar_runtime)
  c3d_add_module_tests(c3d_ar_tests ar_runtime/*.cpp LIBS c3d::ar_runtime TOOLS c3d-ar c3d-grade)
endif()
if(TARGET c3d_classroom)
  c3d_add_module_tests(c3d_classroom_tests classroom/*.cpp LIBS c3d::classroom TOOLS c3d-class c3d-grade)
  find_package(Boost 1.81 REQUIRED CONFIG)
  find_package(OpenSSL REQUIRED)
  find_package(Threads REQUIRED)
  target_link_libraries(c3d_classroom_tests PRIVATE Boost::headers OpenSSL::SSL Threads::Threads)
endif()

if(C3D_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB C3D_BENCHES CONFIGURE_DEPENDS bench/*.cpp)
  if(C3D_BENCHES)
    c3d_add_executable(c3d_bench ${C3D_BENCHES})
    target_link_libraries(c3d_bench PRIVATE c3d::core benchmark::benchmark)
    target_link_libraries(c3d_bench PRIVATE SQLite::SQLite3)  # the journal's raw-insert baseline
    target_include_directories(c3d_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit)  # scenes shared with the tests
  endif()
endif()

# One benchmark program per module (tests/bench/<module>/*.cpp, with its own
# BENCHMARK_MAIN), so a module's figures are measured by its own binary.
if(C3D_BUILD_BENCHMARKS)
  foreach(module IN ITEMS sim grader ar_runtime)
    file(GLOB sources CONFIGURE_DEPENDS bench/${module}/*.cpp)
    if(sources AND TARGET c3d::${module})
      c3d_add_executable(c3d_${module}_bench ${sources})
      target_link_libraries(c3d_${module}_bench PRIVATE c3d::${module} benchmark::benchmark)
      target_include_directories(c3d_${module}_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit)
      target_compile_definitions(c3d_${module}_bench PRIVATE C3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    endif()
  endforeach()
endif()

# The classroom's load benchmark: a program of its own that starts the server
# and drives a class over loopback (docs/benchmarks.md "Classroom").
if(C3D_BUILD_BENCHMARKS AND TARGET c3d-class)
  c3d_add_executable(c3d_class_load bench/classroom/class_load.cpp)
  find_package(Boost 1.81 REQUIRED CONFIG)
  find_package(Threads REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  target_link_libraries(c3d_class_load PRIVATE nlohmann_json::nlohmann_json Boost::headers Threads::Threads)
  add_dependencies(c3d_class_load c3d-class)
  target_compile_definitions(c3d_class_load PRIVATE C3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    C3D_CLASS_BINARY="$<TARGET_FILE:c3d-class>")
endif()

# The classroom's pages in headless Chromium (tests/classroom/web/README.md):
# plain node scripts that start the real server and drive Debian's Chromium.
# scripts/setup.sh installs the npm packages and builds the pages first.
find_program(C3D_NODE node)
if(C3D_NODE AND TARGET c3d-class)
  file(GLOB C3D_WEB_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/classroom/web/*.test.mjs)
  foreach(test_file IN LISTS C3D_WEB_TESTS)
    get_filename_component(stem ${test_file} NAME_WE)
    add_test(NAME classroom_web_${stem} COMMAND ${C3D_NODE} ${test_file})
    set_tests_properties(classroom_web_${stem} PROPERTIES TIMEOUT 300 LABELS browser ENVIRONMENT
      "C3D_CLASS_BINARY=$<TARGET_FILE:c3d-class>;C3D_GRADE_BINARY=$<TARGET_FILE:c3d-grade>;C3D_BINARY=$<TARGET_FILE:c3d>;C3D_SIM_BINARY=$<TARGET_FILE:c3d-sim>;C3D_WEB_ROOT=${CMAKE_SOURCE_DIR}/classroom/web/dist")
  endforeach()
  # The headset's whole task (place, build, grade, replay, render) takes about a minute on a quiet
  # machine and four on one loaded by parallel builds.
  set_tests_properties(classroom_web_xr_helix_task PROPERTIES TIMEOUT 600)
endif()
