/**
 * @file sptBenchReference.h
 * @brief What spt-bench measures against: the exact reference image of a
 *        scene (vtkStochasticReferenceRenderer), computed once per scene
 *        text, size and data folder and cached on disk, and the overlap
 *        region of a scene of several volumes.
 *
 * The cache key does not hold --subdivide or --split: both leave the field,
 * and so the exact image, unchanged (sptTetrahedraSubdivision.h).
 */
#ifndef sptBenchReference_h
#define sptBenchReference_h

#include "sptBenchOptions.h"

#include <string>
#include <vector>

class vtkStochasticScene;

namespace spt
{
/// The float RGBA reference of the scene (or of its volume `only`), cached.
bool CachedReference(vtkStochasticScene* scene, const BenchOptions& options, int only,
  std::vector<float>& rgba, std::string& error);

/// Pixels where two volumes each cover more than 5 % (1), else 0; empty for
/// a scene of one volume.
bool OverlapMask(vtkStochasticScene* scene, const BenchOptions& options,
  std::vector<unsigned char>& overlap, std::string& error);
}

#endif
