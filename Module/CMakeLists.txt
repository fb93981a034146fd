# The model's math (docs/model.md sections 2-5) and the data it works on, with
# no GL: shared by the reference renderer, the mapper's CPU side and the unit
# tests. The GLSL mirrors sptOpticalModel.h line for line.
vtk_module_add_module(SPT::StochasticModel
  SOURCES
    sptClipping.cxx
    sptCompositeLeaves.cxx
    sptDepthComposite.cxx
    sptImageMetrics.cxx
    sptPiecewiseLinearSampling.cxx
    sptScreenBounds.cxx
    sptShading.cxx
    sptSurfaceTriangles.cxx
    sptTetrahedralMesh.cxx
    sptTransferFunction.cxx
    sptTransferFunctionNodes.cxx
    sptTransferFunctionTable.cxx
    sptTrackLength.cxx
  HEADERS
    sptClipping.h
    sptCompositeLeaves.h
    sptDepthComposite.h
    sptEstimator.h
    sptImageMetrics.h
    sptOpticalModel.h
    sptPiecewiseLinearSampling.h
    sptRandom.h
    sptScreenBounds.h
    sptShading.h
    sptSurfaceTriangles.h
    sptTetrahedralMesh.h
    sptTransferFunction.h
    sptTransferFunctionNodes.h
    sptTransferFunctionTable.h
    sptTrackLength.h)
