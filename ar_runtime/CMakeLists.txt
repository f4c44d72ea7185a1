# ar_runtime: camera capture, AprilTag tracking, calibration and the live loop
# over the same core. Uses sim's renderer for the overlay and the synthetic
# camera of the closed loop.
file(GLOB C3D_AR_SOURCES CONFIGURE_DEPENDS src/*.cpp)
if(C3D_AR_SOURCES)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d highgui)
  find_package(apriltag 3 REQUIRED CONFIG)
  find_package(Threads REQUIRED)
  c3d_add_library(ar_runtime SOURCES ${C3D_AR_SOURCES})
  target_include_directories(c3d_ar_runtime SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
  # apriltag is public: the benchmark compares against raw apriltag_detector_detect.
  target_link_libraries(c3d_ar_runtime PUBLIC c3d::core c3d::sim ${OpenCV_LIBS}
                        apriltag::apriltag apriltag::apriltag-utils Threads::Threads)
  file(GLOB C3D_AR_TOOLS CONFIGURE_DEPENDS tools/*.cpp)
  if(C3D_AR_TOOLS)
    find_package(CLI11 REQUIRED)
    c3d_add_executable(c3d-ar ${C3D_AR_TOOLS})
    target_link_libraries(c3d-ar PRIVATE c3d::ar_runtime CLI11::CLI11)
  endif()
endif()
