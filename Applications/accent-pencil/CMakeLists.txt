# accent-pencil: the command-line tool (see README, "Command line").
add_executable(accent-pencil accent-pencil.cxx)
target_link_libraries(accent-pencil PRIVATE
  AccentPencil::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::IOImage CLI11::CLI11)
install(TARGETS accent-pencil RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
