cmake_minimum_required(VERSION 3.16)
project(AccentPencil VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# ParaView's VTK and Python modules live with Debian's /usr/bin/python3; a python3
# found first on PATH (pyenv, conda) would not see them.
if (NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter")
endif ()

find_package(ParaView 5.11 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs objdetect)
# The face cascades of the attention model (Debian: opencv-data). Found at configure
# time; a build without them still works, and the face cue warns at run time.
find_path(ACCENTPENCIL_OPENCV_DATA_DIR haarcascades/haarcascade_frontalface_alt2.xml
  PATHS "${OpenCV_INSTALL_PATH}/share/opencv4" /usr/share/opencv4 /usr/local/share/opencv4
  DOC "Folder with OpenCV's haarcascades/ and lbpcascades/")
if (NOT ACCENTPENCIL_OPENCV_DATA_DIR)
  message(WARNING "OpenCV's face cascades were not found (Debian: apt-get install opencv-data); "
    "the attention model's face cue will warn and be left out until they are installed.")
  set(ACCENTPENCIL_OPENCV_DATA_DIR_DEFAULT /usr/share/opencv4)
else ()
  set(ACCENTPENCIL_OPENCV_DATA_DIR_DEFAULT "${ACCENTPENCIL_OPENCV_DATA_DIR}")
endif ()
find_package(Python3 3.8 REQUIRED COMPONENTS Interpreter)
# The command line's option parsing (Debian: libcli11-dev, header-only).
find_package(CLI11 2 REQUIRED)

# What to build besides the LIC (its core and its VTK module, always built).
option(ACCENTPENCIL_BUILD_PENCIL
  "Build the pencil drawing (its core, filters, command line); OFF: the LIC alone" ON)
option(ACCENTPENCIL_BUILD_PLUGIN "Build the ParaView plugin" ON)
option(ACCENTPENCIL_WRAP_PYTHON "Build the Python package (accentpencil)" ON)
option(ACCENTPENCIL_BUILD_BENCHMARKS "Build the benchmark programs (Benchmarks/)" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer over the core, the filters, the command
# line and the C++ tests (CMakePresets.json: the "sanitize" preset). The plugin and the
# Python package are left out: they load into ParaView's and Python's own processes.
option(ACCENTPENCIL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if (ACCENTPENCIL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Tests that limit the address space (ASan reserves terabytes of it) read this.
  set(ACCENTPENCIL_TEST_SANITIZED 1)
endif ()

# One shared module library serves C++, Python, pvpython and the ParaView GUI.
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
include(GNUInstallDirs)
include(CTest)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# A system install (-DCMAKE_INSTALL_PREFIX=/usr, as the .deb is built, Packaging/) puts
# the libraries in the linker's own folders and the Python package in Debian's; any
# other prefix gets an RPATH to its libraries and the python3.X folder Debian's python3
# reads under it (/usr/local/lib/python3.X/dist-packages).
if (CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_accentpencil_python_destination "lib/python3/dist-packages")
else ()
  set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
  set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
  set(_accentpencil_python_destination
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
endif ()
set(ACCENTPENCIL_PYTHON_DESTINATION "${_accentpencil_python_destination}"
  CACHE STRING "Where the accentpencil Python package goes, relative to the prefix")

add_subdirectory(Filters/LIC/Core)
set(accentpencil_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters/LIC/vtk.module")
set(accentpencil_requested AccentPencil::LIC)
if (ACCENTPENCIL_BUILD_PENCIL)
  add_subdirectory(Filters/Pencil/Core)
  list(APPEND accentpencil_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Pencil/vtk.module")
  list(APPEND accentpencil_requested AccentPencil::Filters)
endif ()

vtk_module_scan(
  MODULE_FILES     ${accentpencil_module_files}
  REQUEST_MODULES  ${accentpencil_requested}
  PROVIDES_MODULES accentpencil_modules
  ENABLE_TESTS     OFF)
vtk_module_build(
  MODULES             ${accentpencil_modules}
  INSTALL_EXPORT      AccentPencil
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/accentpencil"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/accentpencil")
install(TARGETS AccentPencilLICCore EXPORT AccentPencil
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
if (ACCENTPENCIL_BUILD_PENCIL)
  install(TARGETS AccentPencilCore EXPORT AccentPencil
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
endif ()

# Python: the package `accentpencil` (import it in /usr/bin/python3, pvpython, pvbatch).
if (ACCENTPENCIL_WRAP_PYTHON)
  vtk_module_wrap_python(
    MODULES             ${accentpencil_modules}
    PYTHON_PACKAGE      "accentpencil"
    MODULE_DESTINATION  "${ACCENTPENCIL_PYTHON_DESTINATION}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    INSTALL_HEADERS     OFF
    BUILD_STATIC        OFF
    TARGET              AccentPencil::Python)
  add_subdirectory(Wrapping/Python)
endif ()

# ParaView: the plugin AccentPencil.
if (ACCENTPENCIL_BUILD_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    ENABLE_BY_DEFAULT ON
    PROVIDES_PLUGINS  accentpencil_plugins)
  paraview_plugin_build(
    PLUGINS              ${accentpencil_plugins}
    RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
    PLUGINS_FILE_NAME    "accentpencil.plugins.xml"
    AUTOLOAD             AccentPencil)
endif ()

if (ACCENTPENCIL_BUILD_PENCIL)
  add_subdirectory(Applications/accent-pencil)
  add_subdirectory(Benchmarks)
endif ()
# The man page, the Debian copyright and changelog, the sample photos, the file that
# makes ParaView load the plugin at start, and CPack's DEB generator.
add_subdirectory(Packaging)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
