#include "sptClipping.h"

#include "vtkPlane.h"
#include "vtkPlaneCollection.h"

#include <cmath>

namespace spt
{
//------------------------------------------------------------------------------
bool MakeHalfSpace(
  const double origin[3], const double normal[3], HalfSpace& plane, std::string& error)
{
  const double length =
    std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  if (!(length > 0.0) || !std::isfinite(length))
  {
    error = "a clipping plane's normal must be finite and non-zero";
    return false;
  }
  if (!std::isfinite(origin[0]) || !std::isfinite(origin[1]) || !std::isfinite(origin[2]))
  {
    error = "a clipping plane's origin must be finite";
    return false;
  }
  double offset = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    plane.Normal[i] = normal[i] / length;
    offset -= plane.Normal[i] * origin[i];
  }
  plane.Offset = offset;
  return true;
}

//------------------------------------------------------------------------------
bool HalfSpacesFromPlanes(
  vtkPlaneCollection* collection, std::vector<HalfSpace>& planes, std::string& error)
{
  planes.clear();
  const int count = collection ? collection->GetNumberOfItems() : 0;
  if (count > MaximumClipPlanes)
  {
    error = std::to_string(count) + " clipping planes were given; at most " +
      std::to_string(MaximumClipPlanes) + " are supported, as by VTK's volume mappers";
    return false;
  }
  for (int i = 0; i < count; ++i)
  {
    vtkPlane* plane = collection->GetItem(i);
    HalfSpace half;
    std::string why;
    if (!plane || !MakeHalfSpace(plane->GetOrigin(), plane->GetNormal(), half, why))
    {
      error = "clipping plane " + std::to_string(i) + ": " +
        (plane ? why : std::string("it is not a vtkPlane"));
      planes.clear();
      return false;
    }
    planes.push_back(half);
  }
  return true;
}

//------------------------------------------------------------------------------
HalfSpace TransformHalfSpace(const HalfSpace& plane, const double inverse[16])
{
  // x = inverse y: Normal . (inverse y) + Offset, a row vector times inverse.
  const double row[4] = { plane.Normal[0], plane.Normal[1], plane.Normal[2], plane.Offset };
  double out[4];
  for (int c = 0; c < 4; ++c)
  {
    out[c] = row[0] * inverse[c] + row[1] * inverse[4 + c] + row[2] * inverse[8 + c] +
      row[3] * inverse[12 + c];
  }
  const double length = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
  HalfSpace result;
  if (length > 0.0)
  {
    for (int i = 0; i < 3; ++i)
    {
      result.Normal[i] = out[i] / length;
    }
    result.Offset = out[3] / length;
  }
  return result;
}

//------------------------------------------------------------------------------
HalfSpace TranslateHalfSpace(const HalfSpace& plane, const double origin[3])
{
  HalfSpace result = plane;
  result.Offset += plane.Normal[0] * origin[0] + plane.Normal[1] * origin[1] +
    plane.Normal[2] * origin[2];
  return result;
}

//------------------------------------------------------------------------------
bool ClipScalarSegment(const std::vector<HalfSpace>& planes, const double base[3],
  const double direction[3], double tIn, double tOut, double sIn, double sOut,
  ClippedSegment& clipped)
{
  clipped = { tIn, tOut, sIn, sOut };
  if (planes.empty())
  {
    return tOut > tIn;
  }
  if (!ClipSegmentToHalfSpaces(planes.data(), static_cast<int>(planes.size()), base, direction,
        clipped.TIn, clipped.TOut))
  {
    return false;
  }
  const double length = tOut - tIn;
  if (length > 0.0)
  {
    if (clipped.TIn > tIn)
    {
      clipped.SIn = sIn + (sOut - sIn) * ((clipped.TIn - tIn) / length);
    }
    if (clipped.TOut < tOut)
    {
      clipped.SOut = sIn + (sOut - sIn) * ((clipped.TOut - tIn) / length);
    }
  }
  return true;
}
}
