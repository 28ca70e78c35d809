# Installing like a Debian package: `cpack -G DEB` in a build folder configured with
# -DCMAKE_INSTALL_PREFIX=/usr (Utilities/Scripts/build-deb.sh does both) makes
# accentpencil_<version>_amd64.deb. README, "Install", says what goes where.

set(_doc "${CMAKE_INSTALL_DATADIR}/doc/accentpencil")

# Gzipped as Debian wants them (-n: no name or time stamp, so the bytes are the same
# on every build).
find_program(ACCENTPENCIL_GZIP gzip REQUIRED)
function (accentpencil_gzip source output)
  add_custom_command(OUTPUT "${output}"
    COMMAND "${ACCENTPENCIL_GZIP}" -9nc "${source}" > "${output}"
    DEPENDS "${source}"
    COMMENT "Compressing ${source}")
endfunction ()
set(_man "${CMAKE_CURRENT_BINARY_DIR}/accent-pencil.1.gz")
set(_changelog "${CMAKE_CURRENT_BINARY_DIR}/changelog.gz")
accentpencil_gzip("${CMAKE_CURRENT_SOURCE_DIR}/changelog" "${_changelog}")
set(_compressed "${_changelog}")
if (ACCENTPENCIL_BUILD_PENCIL)
  accentpencil_gzip("${CMAKE_CURRENT_SOURCE_DIR}/accent-pencil.1" "${_man}")
  list(APPEND _compressed "${_man}")
  install(FILES "${_man}" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
  # The sample photographs, with the licence of each beside them.
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/Data/Photographs"
    DESTINATION "${CMAKE_INSTALL_DATADIR}/accentpencil/Data")
endif ()
add_custom_target(AccentPencilCompressedDocs ALL DEPENDS ${_compressed})
install(FILES copyright "${_changelog}" DESTINATION "${_doc}")

# ParaView 5.11 loads plugins at start from three places only: PV_PLUGIN_PATH,
# PV_PLUGIN_CONFIG_FILE, and the configuration files listed in <its bin folder>/
# paraview.conf (vtkPVPluginTracker::LoadPluginConfigurationXMLs, read by paraview,
# pvpython, pvbatch and pvserver). Debian's ParaView has no paraview.conf, so this one
# lists ParaView's own paraview.plugins.xml first (when that file is present, the
# conf replaces the built-in list of ParaView's plugins, which must stay listed) and
# then the plugin's accentpencil.plugins.xml, which marks it auto_load.
if (CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_conf_default ON)
else ()
  set(_conf_default OFF)
endif ()
option(ACCENTPENCIL_INSTALL_PARAVIEW_CONF
  "Install <prefix>/bin/paraview.conf so that ParaView in that folder loads the plugin at start"
  ${_conf_default})
if (ACCENTPENCIL_BUILD_PLUGIN AND ACCENTPENCIL_INSTALL_PARAVIEW_CONF)
  get_filename_component(_paraview_libdir "${ParaView_DIR}/../.." ABSOLUTE)
  set(_paraview_plugins_xml "${_paraview_libdir}/${PARAVIEW_PLUGIN_SUBDIR}/paraview.plugins.xml")
  set(_conf_lines "")
  if (EXISTS "${_paraview_plugins_xml}")
    string(APPEND _conf_lines "${_paraview_plugins_xml}\n")
  endif ()
  string(APPEND _conf_lines
    "${CMAKE_INSTALL_FULL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/accentpencil.plugins.xml\n")
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/paraview.conf" "${_conf_lines}")
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/paraview.conf" DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif ()

# The package.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME accentpencil)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "the AccentPencil authors")
set(CPACK_PACKAGE_CONTACT "AccentPencil developers <accentpencil@example.org>")
set(CPACK_PACKAGING_INSTALL_PREFIX "${CMAKE_INSTALL_PREFIX}")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "accentuated pencil drawings and line integral convolution for ParaView")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
"Turns photographs into accentuated pencil drawings (Hata, Toyoura and Mao
2012): a saliency map predicts where a viewer looks, and the focus is drawn
with fine, dense strokes and sharp edges, the surround with rough, sparse
ones. Also a CPU line integral convolution for flow visualization.

The package holds the ParaView plugin (loaded at start by paraview, pvpython
and pvbatch), the accentpencil Python package, the accent-pencil command and
sample photographs.")
# The libraries' dependencies from dpkg-shlibdeps: OpenCV's runtime, libstdc++, and
# ParaView to the exact upstream version the plugin was built against (its shlibs say
# so); besides those, the face cascades and Python.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), opencv-data")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# The libraries sit in the linker's folder: its cache is refreshed by the ldconfig
# trigger (no shlibs file: nothing outside the package links to them).
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA "${CMAKE_CURRENT_SOURCE_DIR}/triggers")
if (ACCENTPENCIL_WRAP_PYTHON)
  set(_python_dir "${CMAKE_INSTALL_PREFIX}/${ACCENTPENCIL_PYTHON_DESTINATION}")
  configure_file(prerm.in "${CMAKE_CURRENT_BINARY_DIR}/prerm" @ONLY)
  list(APPEND CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA "${CMAKE_CURRENT_BINARY_DIR}/prerm")
endif ()
if (ACCENTPENCIL_BUILD_PLUGIN AND ACCENTPENCIL_INSTALL_PARAVIEW_CONF)
  list(APPEND CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA "${CMAKE_CURRENT_SOURCE_DIR}/preinst")
endif ()
include(CPack)
