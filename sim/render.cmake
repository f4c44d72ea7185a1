# The renderer's dependencies: OSMesa only (never libGL beside it), FreeType
# for text, OpenCV for PNG and video output.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Freetype REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
c3d_add_library(sim_render SOURCES ${C3D_SIM_RENDER_SOURCES})
target_compile_definitions(c3d_sim_render PRIVATE GL_GLEXT_PROTOTYPES)
target_link_libraries(c3d_sim_render PUBLIC c3d::core PRIVATE PkgConfig::OSMESA Freetype::Freetype ${OpenCV_LIBS})
target_include_directories(c3d_sim_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(c3d_sim INTERFACE c3d::sim_render)
