# The LIC's VTK-free kernels (plain C++ on raw buffers): the LIC, its contrast
# enhancement and the seeded noise it convolves. The pencil core builds on them.
add_library(AccentPencilLICCore STATIC
  ContrastEnhancement.cxx
  LineIntegralConvolution.cxx
  Noise.cxx)
add_library(AccentPencil::LICCore ALIAS AccentPencilLICCore)
set_target_properties(AccentPencilLICCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(AccentPencilLICCore
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(AccentPencilLICCore PUBLIC opencv_core opencv_imgproc)
target_compile_features(AccentPencilLICCore PUBLIC cxx_std_17)

# The LIC tracer's SSE4.1, AVX2 and AVX-512 twins: only these files are built for those
# instruction sets, and the library picks one at run time, so the build still runs on
# any x86-64. All tracers must round the same: no FMA contraction in any. No errno from
# sqrt either (its argument is never negative): no call and test around each square root.
include(CheckCXXCompilerFlag)
set(accentpencil_fp_options "-ffp-contract=off;-fno-math-errno")
# The same for the rest of the core: its x86-64-v4 clones (TargetClones.h) have FMA.
target_compile_options(AccentPencilLICCore PRIVATE "$<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>")
set_source_files_properties(LineIntegralConvolution.cxx PROPERTIES COMPILE_OPTIONS
  "$<$<CXX_COMPILER_ID:GNU,Clang>:${accentpencil_fp_options}>")
# One tracer file: LineIntegralConvolution<name>.cxx, built with `flags` (one string, as
# the compiler check takes it) if the compiler has them; ACCENTPENCIL_HAVE_<name>_TRACER
# tells the library it is there.
function(accentpencil_add_lic_tracer name flags)
  check_cxx_compiler_flag("${flags}" ACCENTPENCIL_COMPILER_HAS_${name})
  if (ACCENTPENCIL_COMPILER_HAS_${name})
    separate_arguments(options UNIX_COMMAND "${flags}")
    target_sources(AccentPencilLICCore PRIVATE LineIntegralConvolution${name}.cxx)
    set_source_files_properties(LineIntegralConvolution${name}.cxx PROPERTIES COMPILE_OPTIONS
      "${options};${accentpencil_fp_options}")
    target_compile_definitions(AccentPencilLICCore PRIVATE ACCENTPENCIL_HAVE_${name}_TRACER)
  endif ()
endfunction()
if (CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  accentpencil_add_lic_tracer(SSE41 "-msse4.1")
  accentpencil_add_lic_tracer(AVX2 "-mavx2")
  accentpencil_add_lic_tracer(AVX512 "-mavx512f -mavx512dq")
endif ()
