# The grey "Pencil" preset, embedded so the plugin's initializer applies it by default,
# and installed beside the plugin so a user can import it (Choose Preset > Import).
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/Presets/AccentPencilPresets.json" accentpencil_presets)
configure_file(AccentPencilPresets.h.in "${CMAKE_CURRENT_BINARY_DIR}/AccentPencilPresets.h" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS Presets/AccentPencilPresets.json)

set(ui_interfaces)
set(ui_sources)
if (PARAVIEW_USE_QT)
  # In the GUI: on Apply, the drawing shows as a drawing (no colour legend, photos in
  # their own colours, a lone 2D image in 2D mode with the camera fitted).
  paraview_plugin_add_auto_start(
    CLASS_NAME pqAccentPencilBehavior
    INTERFACES ui_interfaces
    SOURCES ui_sources)
  list(APPEND ui_sources pqAccentPencilBehavior.cxx pqAccentPencilBehavior.h)
endif ()

# The module is built (and Python-wrapped) at the top level; naming it in MODULES
# gives it client-server wrapping, so one library serves C++, Python and ParaView.
# The LIC alone, or the LIC and the pencil drawing (ACCENTPENCIL_BUILD_PENCIL).
set(accentpencil_plugin_modules AccentPencil::LIC)
set(accentpencil_plugin_xml LineIntegralConvolution.xml)
if (ACCENTPENCIL_BUILD_PENCIL)
  list(APPEND accentpencil_plugin_modules AccentPencil::Filters)
  list(APPEND accentpencil_plugin_xml AccentPencilFilters.xml)
endif ()
paraview_add_plugin(AccentPencil
  VERSION "${PROJECT_VERSION}"
  MODULES ${accentpencil_plugin_modules}
  SERVER_MANAGER_XML ${accentpencil_plugin_xml}
  SOURCES AccentPencilDisplaySettings.cxx AccentPencilDisplaySettings.h ${ui_sources}
  UI_INTERFACES ${ui_interfaces}
  INITIALIZERS AccentPencilRegisterDisplaySettings
  EXTRA_INCLUDES AccentPencilDisplaySettings.h)
target_include_directories(AccentPencil PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(AccentPencil PRIVATE ParaView::RemotingServerManager VTK::jsoncpp)
if (PARAVIEW_USE_QT)
  target_link_libraries(AccentPencil PRIVATE ParaView::pqApplicationComponents
    ParaView::pqPython ParaView::RemotingViews ${CMAKE_DL_LIBS})
endif ()
install(FILES Presets/AccentPencilPresets.json
  DESTINATION "${CMAKE_INSTALL_DATADIR}/accentpencil")

# The macros, and the flow they draw, where the plugin's GUI behaviour looks for them:
# <prefix>/share/accentpencil, in the build tree as in an install.
set(accentpencil_macros "Macros/Flow LIC of the Vortex Street.py")
if (ACCENTPENCIL_BUILD_PENCIL)
  list(APPEND accentpencil_macros "Macros/Photo to Pencil Drawing.py")
endif ()
foreach (macro IN LISTS accentpencil_macros)
  configure_file("${macro}" "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/accentpencil/${macro}" COPYONLY)
endforeach ()
configure_file("${PROJECT_SOURCE_DIR}/Data/Flow/vortex_street.vti"
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/accentpencil/Data/Flow/vortex_street.vti" COPYONLY)
install(FILES ${accentpencil_macros} DESTINATION "${CMAKE_INSTALL_DATADIR}/accentpencil/Macros")
install(FILES "${PROJECT_SOURCE_DIR}/Data/Flow/vortex_street.vti"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/accentpencil/Data/Flow")
