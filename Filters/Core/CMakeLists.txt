# The VTK-free kernels: plain C++ on raw buffers and cv::Mat, unit-tested on their own
# and linked into the VTK module.
add_library(AccentPencilCore STATIC
  ContrastEnhancement.cxx
  DrawMap.cxx
  LineIntegralConvolution.cxx
  Noise.cxx
  Pencil.cxx
  Pyramid.cxx
  Saliency.cxx)
add_library(AccentPencil::Core ALIAS AccentPencilCore)
set_target_properties(AccentPencilCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(AccentPencilCore
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(AccentPencilCore PUBLIC ${OpenCV_LIBS})
target_compile_features(AccentPencilCore PUBLIC cxx_std_17)
