/**
 * @file   vtkOpenGLStochasticTetrahedraMapperInternals.h
 * @brief  What vtkOpenGLStochasticTetrahedraMapper keeps between frames: the
 *         inputs' GPU data, the ensemble and its passes. Private: shared by the
 *         mapper's two sources (its API and resources, and the frame's
 *         preparation in vtkOpenGLStochasticTetrahedraMapperFrame.cxx).
 */
#ifndef vtkOpenGLStochasticTetrahedraMapperInternals_h
#define vtkOpenGLStochasticTetrahedraMapperInternals_h

#include "vtkOpenGLStochasticTetrahedraMapper.h"

#include "sptDepthPeelingCall.h"
#include "sptDistributedEnsemble.h"
#include "sptEnsembleBuffers.h"
#include "sptEnsembleKey.h"
#include "sptEnsemblePasses.h"
#include "sptGPUVolumes.h"
#include "sptTranslucentSurfaces.h"

#include <vector>

struct vtkOpenGLStochasticTetrahedraMapper::Internals
{
  spt::GPUVolumes Volumes; // by input port
  spt::EnsembleBuffers Ensemble;
  spt::TranslucentSurfaces Surfaces; // AddTranslucentActor's, in the same buffer
  spt::DistributedEnsemble Distributed; // depth compositing across the Controller's ranks
  spt::EnsemblePasses Passes{ Ensemble, Surfaces, Distributed };
  spt::EnsembleKey LastKey;
  spt::DepthPeelingCall::Record Peel; // the last frame of VTK's depth peeling drawn
  vtkOpenGLRenderWindow* Window = nullptr;
  double SecondsPerRepetition = 0.0;
  std::vector<DrawnInput> Inputs; // drawn this frame
};


#endif
