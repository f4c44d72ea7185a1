# grader: exercises, dynamic checking, gradebook and reports. Uses core and
# sim's renderer; never a camera.
file(GLOB C3D_GRADER_SOURCES CONFIGURE_DEPENDS src/*.cpp)
if(C3D_GRADER_SOURCES)
  find_package(SQLite3 REQUIRED)  # the gradebook (its tests read it directly)
  c3d_add_library(grader SOURCES ${C3D_GRADER_SOURCES})
  target_link_libraries(c3d_grader PUBLIC c3d::core c3d::sim SQLite::SQLite3)
  file(GLOB C3D_GRADER_TOOLS CONFIGURE_DEPENDS tools/*.cpp)
  if(C3D_GRADER_TOOLS)
    find_package(CLI11 REQUIRED)
    c3d_add_executable(c3d-grade ${C3D_GRADER_TOOLS})
    target_link_libraries(c3d-grade PRIVATE c3d::grader CLI11::CLI11)
    # The grader's tests run c3d-grade; tests/ is configured after this
    # directory, so the dependency is added once everything is defined.
    function(c3d_grader_test_dependencies)
      if(TARGET c3d_grader_tests)
        add_dependencies(c3d_grader_tests c3d-grade)
      endif()
    endfunction()
    cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL c3d_grader_test_dependencies)
  endif()
endif()
