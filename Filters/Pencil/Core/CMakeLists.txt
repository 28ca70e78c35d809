# The pencil drawing's VTK-free kernels: plain C++ on cv::Mat, unit-tested on their own
# and linked into the VTK module; the LIC's core underneath.
add_library(AccentPencilCore STATIC
  ColorPencil.cxx
  DrawMap.cxx
  Drawing.cxx
  Composite.cxx
  Edges.cxx
  MultiResolution.cxx
  OrientationField.cxx
  Strokes.cxx
  Pyramid.cxx
  RowBands.cxx
  GaborEnergy.cxx
  Saliency.cxx
  Attention.cxx
  Photograph.cxx)
add_library(AccentPencil::Core ALIAS AccentPencilCore)
set_target_properties(AccentPencilCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(AccentPencilCore
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(AccentPencilCore PUBLIC AccentPencil::LICCore ${OpenCV_LIBS})
target_compile_features(AccentPencilCore PUBLIC cxx_std_17)
set_source_files_properties(Attention.cxx PROPERTIES COMPILE_DEFINITIONS
  "ACCENTPENCIL_OPENCV_DATA_DIR=\"${ACCENTPENCIL_OPENCV_DATA_DIR_DEFAULT}\"")
# Per-pixel loops with float comparisons (clamps, thresholds, the blend's weights)
# vectorise only if the comparisons may not trap. No value changes: traps are never
# enabled, and nothing is reassociated. Nothing is contracted either: the x86-64-v4
# clones (TargetClones.h) have FMA, and a multiply-add fused in one clone only would
# give AVX-512 hosts other bits than the rest (the stroke noise's threshold did). No
# errno from the math functions either (as in the LIC core): a square root that may set
# errno is a call and a test, and keeps its loop (the field's angle conversions) scalar.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(AccentPencilCore PRIVATE -fno-trapping-math -ffp-contract=off -fno-math-errno)
endif()
