# accentpencil-benchmark: per-stage times and throughput (see README, "Speed"), with
# OpenCV's pencilSketch beside the drawing.
find_package(OpenCV 4 REQUIRED COMPONENTS core photo)
add_executable(accentpencil-benchmark BenchmarkAccentPencil.cxx)
target_link_libraries(accentpencil-benchmark PRIVATE
  AccentPencil::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::ImagingCore
  opencv_core opencv_photo)
target_compile_definitions(accentpencil-benchmark PRIVATE
  "ACCENTPENCIL_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
