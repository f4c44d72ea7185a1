# sim: synthetic sessions (synth/) and the headless renderer (render/), two
# libraries behind one module target c3d::sim.
file(GLOB C3D_SIM_SYNTH_SOURCES CONFIGURE_DEPENDS src/synth/*.cpp)
file(GLOB C3D_SIM_RENDER_SOURCES CONFIGURE_DEPENDS src/render/*.cpp)

add_library(c3d_sim INTERFACE)
add_library(c3d::sim ALIAS c3d_sim)
target_include_directories(c3d_sim INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(c3d_sim INTERFACE c3d::core)

if(C3D_SIM_SYNTH_SOURCES)
  c3d_add_library(sim_synth SOURCES ${C3D_SIM_SYNTH_SOURCES})
  target_link_libraries(c3d_sim_synth PUBLIC c3d::core)
  target_link_libraries(c3d_sim INTERFACE c3d::sim_synth)
endif()
if(C3D_SIM_RENDER_SOURCES)
  include(render.cmake)  # OSMesa, FreeType, OpenCV's image and video writers
endif()

file(GLOB C3D_SIM_TOOLS CONFIGURE_DEPENDS tools/*.cpp)
if(C3D_SIM_TOOLS)
  find_package(CLI11 REQUIRED)
  c3d_add_executable(c3d-sim ${C3D_SIM_TOOLS})
  target_link_libraries(c3d-sim PRIVATE c3d::sim CLI11::CLI11)
  # Each subcommand registers itself only once its file exists.
  foreach(tool IN LISTS C3D_SIM_TOOLS)
    get_filename_component(stem ${tool} NAME_WE)
    string(TOUPPER ${stem} stem)
    target_compile_definitions(c3d-sim PRIVATE C3D_SIM_HAS_${stem})
  endforeach()
endif()
