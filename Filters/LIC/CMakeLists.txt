# AccentPencil::LIC: the LIC filter over its VTK-free core, usable without the pencil
# drawing; and the image plumbing (extents, pieces, arrays) every AccentPencil filter uses.
vtk_module_add_module(AccentPencil::LIC
  CLASSES vtkLineIntegralConvolution
  SOURCES AccentPencilImageExtents.cxx AccentPencilImageArrays.cxx
  PRIVATE_HEADERS AccentPencilImagePlumbing.h AccentPencilImageExtents.h
                  AccentPencilImageArrays.h AccentPencilSetMacros.h)
vtk_module_link(AccentPencil::LIC PUBLIC AccentPencil::LICCore)
