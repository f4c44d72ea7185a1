# sim: synthetic sessions (synth/) and the headless renderer (render/), two
# libraries behind one module target c3d::sim.
file(GLOB C3D_SIM_SYNTH_SOURCES CONFIGURE_DEPENDS src/synth/*.cpp)
file(GLOB C3D_SIM_RENDER_SOURCES CONFIGURE_DEPENDS src/render/*.cpp)

add_library(c3d_sim INTERFACE)
add_library(c3d::sim ALIAS c3d_sim)
target_include_directories(c3d_sim INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(c3d_sim INTERFACE c3d::core)

c3d_add_library(sim_synth SOURCES ${C3D_SIM_SYNTH_SOURCES})
target_link_libraries(c3d_sim_synth PUBLIC c3d::core)
target_link_libraries(c3d_sim INTERFACE c3d::sim_synth)
include(render.cmake)  # OSMesa, FreeType, OpenCV's image and video writers

find_package(CLI11 REQUIRED)
c3d_add_executable(c3d-sim tools/c3d_sim_main.cpp tools/synth_command.cpp tools/replay_command.cpp)
target_link_libraries(c3d-sim PRIVATE c3d::sim CLI11::CLI11)
