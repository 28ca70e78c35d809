# accentpencil-benchmark: per-stage times and throughput (see README, "Speed").
add_executable(accentpencil-benchmark BenchmarkAccentPencil.cxx)
target_link_libraries(accentpencil-benchmark PRIVATE
  AccentPencil::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::ImagingCore)
target_compile_definitions(accentpencil-benchmark PRIVATE
  "ACCENTPENCIL_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
