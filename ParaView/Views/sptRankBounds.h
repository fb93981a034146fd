/**
 * @file sptRankBounds.h
 * @brief Whether the ranks' partitions overlap in space: where they do,
 *        ParaView's ordered compositing with the data partitions as they are
 *        (UseDataPartitions) hands a translucent surface inside the overlap
 *        to every rank whose bounds hold it (it is drawn twice), and no order
 *        of the ranks need be a visibility order
 *        (ParaView/docs/translucent-surfaces.md, "In parallel").
 */
#ifndef sptRankBounds_h
#define sptRankBounds_h

#include <vector>

class vtkMultiProcessController;

namespace spt
{
/**
 * Whether two of boxes (6 numbers each: x min, x max, y min, ..., empty where
 * a min exceeds its max) share a region of positive volume, more than
 * relative (of the union's extent) along every axis: boxes that only touch
 * do not overlap.
 */
bool AnyBoxesOverlap(const std::vector<double>& boxes, double relative = 1e-9);

/// AnyBoxesOverlap of every rank's bounds (collective: one AllGather of 6 doubles).
bool RankBoundsOverlap(vtkMultiProcessController* controller, const double bounds[6]);
}

#endif
