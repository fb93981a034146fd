#ifndef sptSurfaceTriangles_h
#define sptSurfaceTriangles_h
/**
 * A polygonal surface cut into triangles with the colour of each triangle's
 * vertices: what the reference renderer, the exact mapper and the stochastic
 * mapper all draw of a translucent surface (docs/translucent-surfaces.md).
 *
 * The colours are an actor's mapped scalars (RGBA bytes per point, or per
 * cell, as vtkMapper::MapScalars gives them) carried through
 * vtkTriangleFilter, so that a cell's colour follows the triangles it is cut
 * into; without them (or with other than 4 components) every vertex has one
 * flat colour and opacity.
 */
#include "vtkSmartPointer.h" // For the mesh
#include "vtkType.h"         // For vtkIdType

#include <array>
#include <functional>

class vtkActor;
class vtkPolyData;
class vtkUnsignedCharArray;

namespace spt
{
/// Colour and opacity in [0, 1] (opacity in [3]).
using SurfaceRGBA = std::array<double, 4>;

class SurfaceTriangles
{
public:
  /**
   * Triangulates surface (polygons and strips; vertices and lines are left
   * out). colors: RGBA bytes per point of surface, or per cell when
   * cellColors; nullptr: flat everywhere.
   */
  SurfaceTriangles(
    vtkPolyData* surface, vtkUnsignedCharArray* colors, bool cellColors, const SurfaceRGBA& flat);

  /**
   * surface coloured as actor's own mapper colours it: its scalars through
   * the mapper's lookup table times the property's opacity (MapScalars),
   * else the property's colour and opacity.
   */
  static SurfaceTriangles ColouredAsActor(vtkPolyData* surface, vtkActor* actor);

  /// The triangles, on the surface's points.
  vtkPolyData* GetMesh() const;

  /// A triangle's point ids (in GetMesh()) and its vertices' colours.
  using Visitor =
    std::function<void(const vtkIdType ids[3], const std::array<SurfaceRGBA, 3>& colors)>;

  /// Calls visit for each triangle, in the mesh's order.
  void ForEachTriangle(const Visitor& visit) const;

private:
  vtkSmartPointer<vtkPolyData> Mesh;
  vtkSmartPointer<vtkUnsignedCharArray> Colors; // the mesh's, 4 components, or nullptr
  bool CellColors = false;
  SurfaceRGBA Flat;
};
}

#endif
