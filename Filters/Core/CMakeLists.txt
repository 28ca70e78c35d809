# The VTK-free kernels: plain C++ on raw buffers and cv::Mat, unit-tested on their own
# and linked into the VTK module.
add_library(AccentPencilCore STATIC
  ContrastEnhancement.cxx
  DrawMap.cxx
  Drawing.cxx
  LineIntegralConvolution.cxx
  Noise.cxx
  Composite.cxx
  Edges.cxx
  MultiResolution.cxx
  OrientationField.cxx
  Strokes.cxx
  Pyramid.cxx
  Saliency.cxx
  Attention.cxx
  Photograph.cxx)
add_library(AccentPencil::Core ALIAS AccentPencilCore)
set_target_properties(AccentPencilCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(AccentPencilCore
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(AccentPencilCore PUBLIC ${OpenCV_LIBS})
target_compile_features(AccentPencilCore PUBLIC cxx_std_17)
set_source_files_properties(Attention.cxx PROPERTIES COMPILE_DEFINITIONS
  "ACCENTPENCIL_OPENCV_DATA_DIR=\"${ACCENTPENCIL_OPENCV_DATA_DIR_DEFAULT}\"")

# The LIC tracer's AVX2 and AVX-512 twins: only these files are built for those
# instruction sets, and the library picks one at run time, so the build still runs on
# any x86-64. All tracers must round the same: no FMA contraction in any. No errno from
# sqrt either (its argument is never negative): no call and test around each square root.
include(CheckCXXCompilerFlag)
set(accentpencil_fp_options "-ffp-contract=off;-fno-math-errno")
set_source_files_properties(LineIntegralConvolution.cxx PROPERTIES COMPILE_OPTIONS
  "$<$<CXX_COMPILER_ID:GNU,Clang>:${accentpencil_fp_options}>")
if (CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  check_cxx_compiler_flag(-mavx2 ACCENTPENCIL_COMPILER_HAS_AVX2)
  check_cxx_compiler_flag("-mavx512f -mavx512dq" ACCENTPENCIL_COMPILER_HAS_AVX512)
  if (ACCENTPENCIL_COMPILER_HAS_AVX2)
    target_sources(AccentPencilCore PRIVATE LineIntegralConvolutionAVX2.cxx)
    set_source_files_properties(LineIntegralConvolutionAVX2.cxx PROPERTIES COMPILE_OPTIONS
      "-mavx2;${accentpencil_fp_options}")
    target_compile_definitions(AccentPencilCore PRIVATE ACCENTPENCIL_HAVE_AVX2_TRACER)
  endif ()
  if (ACCENTPENCIL_COMPILER_HAS_AVX512)
    target_sources(AccentPencilCore PRIVATE LineIntegralConvolutionAVX512.cxx)
    set_source_files_properties(LineIntegralConvolutionAVX512.cxx PROPERTIES COMPILE_OPTIONS
      "-mavx512f;-mavx512dq;${accentpencil_fp_options}")
    target_compile_definitions(AccentPencilCore PRIVATE ACCENTPENCIL_HAVE_AVX512_TRACER)
  endif ()
endif ()
