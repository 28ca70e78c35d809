# The module is built (and Python-wrapped) at the top level; naming it in MODULES
# gives it client-server wrapping, so one library serves C++, Python and ParaView.
paraview_add_plugin(AccentPencil
  VERSION "${PROJECT_VERSION}"
  MODULES AccentPencil::Filters
  SERVER_MANAGER_XML AccentPencilFilters.xml)
