/**
 * @file sptRendererQueries.h
 * @brief What the project's mappers ask of the renderer they draw into, in one
 *        place so that the stochastic and the exact mapper decide alike.
 */
#ifndef sptRendererQueries_h
#define sptRendererQueries_h

#include "sptRenderingStochasticModule.h" // For export macro

class vtkRenderer;

namespace spt
{
/**
 * Whether renderer can hold opaque depth that ends a volume's segments (or
 * rays) when its volumes are drawn: true when it keeps an earlier layer's
 * depth (PreserveDepthBuffer) or is not erased, or when any visible view prop
 * other than a vtkVolume reports opaque geometry (vtkProp::HasOpaqueGeometry,
 * which VTK's own opaque pass asks every frame anyway). Volumes write no
 * depth, and translucent geometry is drawn without depth writes, so neither
 * can end a segment. The check is one pass over the renderer's props; without
 * opaque geometry the mappers read no depth back.
 */
SPTRENDERINGSTOCHASTIC_EXPORT bool HasOpaqueGeometry(vtkRenderer* renderer);
}

#endif
