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

if(C3D_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB C3D_BENCHES CONFIGURE_DEPENDS bench/*.cpp)
  if(C3D_BENCHES)
    c3d_add_executable(c3d_bench ${C3D_BENCHES})
    target_link_libraries(c3d_bench PRIVATE c3d::core benchmark::benchmark)
  endif()
endif()
