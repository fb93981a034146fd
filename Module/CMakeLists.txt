# The model's math (SPT-MODEL.md sections 2-5) as small pure functions, shared
# by the reference renderer, the mapper's CPU side and the unit tests; the GLSL
# mirrors them line for line.
vtk_module_add_module(SPT::StochasticModel
  HEADER_ONLY
  HEADERS
    sptOpticalModel.h)
