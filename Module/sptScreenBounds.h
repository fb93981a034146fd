/**
 * @file sptScreenBounds.h
 * @brief The pixels a box can cover on screen: where the mapper's ensemble
 *        passes (clears, accumulation, composite) need to run at all.
 *
 * Every cell lies inside its volume's bounding box, so (while the box is
 * wholly beyond the near plane) every fragment lies inside the projection of
 * the box's eight corners. Outside that rectangle the ensemble is zero, and
 * the mapper scissors its full-viewport passes to it.
 */
#ifndef sptScreenBounds_h
#define sptScreenBounds_h

#include "sptStochasticModelModule.h" // For export macro

namespace spt
{
/// Pixels [X0, X1) x [Y0, Y1) of a viewport, lower left origin.
struct PixelRectangle
{
  int X0 = 0, Y0 = 0, X1 = 0, Y1 = 0;

  bool IsEmpty() const { return this->X1 <= this->X0 || this->Y1 <= this->Y0; }
  int Width() const { return this->IsEmpty() ? 0 : this->X1 - this->X0; }
  int Height() const { return this->IsEmpty() ? 0 : this->Y1 - this->Y0; }
  bool operator==(const PixelRectangle& o) const
  {
    return this->X0 == o.X0 && this->Y0 == o.Y0 && this->X1 == o.X1 && this->Y1 == o.Y1;
  }
};

/**
 * The pixels of a width x height viewport that the box bounds (xmin, xmax,
 * ymin, ymax, zmin, zmax) can cover once modelToClip (row-major 4 x 4, as
 * vtkMatrix4x4 stores it: projection * view * model) takes it to clip
 * coordinates (OpenGL: visible z in [-w, w]). Grown by one pixel on each side
 * for the rasterizer's rounding and clamped to the viewport; empty when the
 * box projects outside it. The whole viewport when any corner is not beyond
 * the near plane (z <= -w): the projection of such a box is unbounded.
 */
SPTSTOCHASTICMODEL_EXPORT PixelRectangle ScreenRectangle(
  const double bounds[6], const double modelToClip[16], int width, int height);

/// The smallest rectangle holding a and b (either may be empty).
SPTSTOCHASTICMODEL_EXPORT PixelRectangle Union(const PixelRectangle& a, const PixelRectangle& b);
}

#endif
