set(classes
  vtkAccentedPencilDrawing
  vtkPencilStageAlgorithm
  vtkGaborOrientationField
  vtkMultiResolutionImage
  vtkPencilComposite
  vtkPencilEdges
  vtkPencilStrokes
  vtkDrawMap
  vtkLineIntegralConvolution
  vtkSaliencyMap
  vtkPhotographReader)

vtk_module_add_module(AccentPencil::Filters
  CLASSES ${classes}
  SOURCES AccentPencilImagePlumbing.cxx
  PRIVATE_HEADERS AccentPencilImagePlumbing.h AccentPencilSetMacros.h)
vtk_module_link(AccentPencil::Filters PRIVATE AccentPencil::Core ${OpenCV_LIBS})
