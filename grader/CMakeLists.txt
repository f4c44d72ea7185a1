# grader: exercises, dynamic checking, gradebook and reports. Uses core and
# sim's renderer; never a camera.
file(GLOB C3D_GRADER_SOURCES CONFIGURE_DEPENDS src/*.cpp)
c3d_add_library(grader SOURCES ${C3D_GRADER_SOURCES})
# c3d::sqlite is the gradebook's store (public: its tests read the file directly).
target_link_libraries(c3d_grader PUBLIC c3d::core c3d::sim c3d::sqlite)

find_package(CLI11 REQUIRED)
file(GLOB C3D_GRADER_TOOLS CONFIGURE_DEPENDS tools/*.cpp)
c3d_add_executable(c3d-grade ${C3D_GRADER_TOOLS})
target_link_libraries(c3d-grade PRIVATE c3d::grader CLI11::CLI11)
