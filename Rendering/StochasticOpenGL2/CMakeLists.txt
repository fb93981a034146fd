# How to draw it on OpenGL: the override of vtkStochasticTetrahedraMapper that
# VTK's object factory returns once this module is loaded.
vtk_object_factory_declare(
  BASE     vtkStochasticTetrahedraMapper
  OVERRIDE vtkOpenGLStochasticTetrahedraMapper)
vtk_object_factory_configure(
  SOURCE_FILE  factory_source
  HEADER_FILE  factory_header
  EXPORT_MACRO SPTRENDERINGSTOCHASTICOPENGL2_EXPORT)

vtk_module_add_module(SPT::RenderingStochasticOpenGL2
  CLASSES
    vtkOpenGLStochasticTetrahedraMapper
  SOURCES         ${factory_source}
  PRIVATE_HEADERS ${factory_header})
