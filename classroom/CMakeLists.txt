# classroom: the server a teacher runs in class (docs/classroom.md). Rooms run
# core's interaction layer and journal; task statuses come from the grader;
# HTTP and WebSocket on Boost.Beast, TLS through OpenSSL.
find_package(Boost 1.81 REQUIRED CONFIG)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)
file(GLOB C3D_CLASSROOM_SOURCES CONFIGURE_DEPENDS src/*.cpp)
c3d_add_library(classroom SOURCES ${C3D_CLASSROOM_SOURCES})
target_link_libraries(c3d_classroom
  PUBLIC c3d::core c3d::grader
  PRIVATE c3d::sim_render Boost::headers OpenSSL::SSL OpenSSL::Crypto Threads::Threads)
target_compile_definitions(c3d_classroom PRIVATE
  C3D_WEB_ROOT="${CMAKE_SOURCE_DIR}/classroom/web/dist")

find_package(CLI11 REQUIRED)
c3d_add_executable(c3d-class tools/c3d_class_main.cpp)
target_link_libraries(c3d-class PRIVATE c3d::classroom CLI11::CLI11)
