# The package's __init__.py gathers the wrapped classes under `accentpencil`.
set(_accentpencil_init "${CMAKE_BINARY_DIR}/${ACCENTPENCIL_PYTHON_DESTINATION}/accentpencil/__init__.py")
configure_file(accentpencil/__init__.py "${_accentpencil_init}" COPYONLY)
install(FILES "${_accentpencil_init}"
  DESTINATION "${ACCENTPENCIL_PYTHON_DESTINATION}/accentpencil")
