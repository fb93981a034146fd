#include "sptScreenBounds.h"

#include <algorithm>
#include <cmath>

namespace spt
{
//------------------------------------------------------------------------------
PixelRectangle ScreenRectangle(
  const double bounds[6], const double modelToClip[16], int width, int height)
{
  PixelRectangle whole;
  whole.X1 = width;
  whole.Y1 = height;
  double low[2] = { HUGE_VAL, HUGE_VAL }, high[2] = { -HUGE_VAL, -HUGE_VAL };
  for (int corner = 0; corner < 8; ++corner)
  {
    const double point[4] = { bounds[corner & 1], bounds[2 + ((corner >> 1) & 1)],
      bounds[4 + ((corner >> 2) & 1)], 1.0 };
    double clip[4];
    for (int row = 0; row < 4; ++row)
    {
      clip[row] = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        clip[row] += modelToClip[4 * row + k] * point[k];
      }
    }
    if (!(clip[2] > -clip[3]) || !(clip[3] > 0.0))
    {
      return whole; // a corner at or before the near plane
    }
    const double size[2] = { double(width), double(height) };
    for (int i = 0; i < 2; ++i)
    {
      const double pixel = (0.5 * clip[i] / clip[3] + 0.5) * size[i];
      low[i] = std::min(low[i], pixel);
      high[i] = std::max(high[i], pixel);
    }
  }
  // Pixel centres inside the projection are in [floor(low), ceil(high));
  // one more pixel each side covers the GPU's rounding. Clamp in double
  // first: a nearly-grazing box can project far out.
  PixelRectangle rectangle;
  rectangle.X0 = static_cast<int>(std::max(0.0, std::floor(low[0]) - 1.0));
  rectangle.Y0 = static_cast<int>(std::max(0.0, std::floor(low[1]) - 1.0));
  rectangle.X1 = static_cast<int>(std::min(double(width), std::ceil(high[0]) + 1.0));
  rectangle.Y1 = static_cast<int>(std::min(double(height), std::ceil(high[1]) + 1.0));
  if (rectangle.IsEmpty())
  {
    return PixelRectangle();
  }
  return rectangle;
}

//------------------------------------------------------------------------------
PixelRectangle Union(const PixelRectangle& a, const PixelRectangle& b)
{
  if (a.IsEmpty())
  {
    return b;
  }
  if (b.IsEmpty())
  {
    return a;
  }
  PixelRectangle both;
  both.X0 = std::min(a.X0, b.X0);
  both.Y0 = std::min(a.Y0, b.Y0);
  both.X1 = std::max(a.X1, b.X1);
  both.Y1 = std::max(a.Y1, b.Y1);
  return both;
}
}
