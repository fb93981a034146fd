#include "sptTetrahedronCells.h"

#include "sptTetrahedralMesh.h"

#include <algorithm>

namespace spt
{
//------------------------------------------------------------------------------
bool PrepareTetrahedron(
  const Vec3 p[4], const vtkIdType ids[4], const double s[4], PreparedTetrahedron& cell)
{
  const Vec3 e1 = Subtract(p[1], p[0]), e2 = Subtract(p[2], p[0]), e3 = Subtract(p[3], p[0]);
  if (!TetrahedronHasVolume(e1.data(), e2.data(), e3.data()))
  {
    return false; // repeated or coplanar nodes hold no medium
  }
  cell.CanonicalInward = 0;
  for (int f = 0; f < 4; ++f)
  {
    int v[3] = { TetrahedronFaces[f][0], TetrahedronFaces[f][1], TetrahedronFaces[f][2] };
    std::sort(v, v + 3, [&](int x, int y) { return ids[x] < ids[y]; });
    const Vec3& a = p[v[0]];
    Vec3 n = Cross(Subtract(p[v[1]], a), Subtract(p[v[2]], a));
    double d = -Dot(n, a);
    const double opposite = Dot(n, p[TetrahedronFaces[f][3]]) + d;
    if (opposite == 0.0)
    {
      return false; // flat in rounding: no inside to speak of
    }
    if (opposite < 0.0)
    {
      n = { -n[0], -n[1], -n[2] };
      d = -d;
    }
    else
    {
      cell.CanonicalInward |= static_cast<unsigned char>(1u << f);
    }
    std::copy(n.begin(), n.end(), cell.Planes.begin() + 4 * f);
    cell.Planes[4 * f + 3] = d;
  }
  // Scalar gradient: g = (ds1 e2 x e3 + ds2 e3 x e1 + ds3 e1 x e2) / det.
  const double det = Dot(e1, Cross(e2, e3));
  const Vec3 c23 = Cross(e2, e3), c31 = Cross(e3, e1), c12 = Cross(e1, e2);
  cell.Field = { p[0][0], p[0][1], p[0][2], s[0], 0.0, 0.0, 0.0 };
  for (int i = 0; i < 3; ++i)
  {
    cell.Field[4 + i] =
      ((s[1] - s[0]) * c23[i] + (s[2] - s[0]) * c31[i] + (s[3] - s[0]) * c12[i]) / det;
  }
  return true;
}
}
