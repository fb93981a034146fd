/**
 * @file sptExactSurfaces.h
 * @brief The translucent actors of vtkExactTetrahedraMapper
 *        (AddTranslucentActor), integrated exactly with the volumes as the
 *        reference integrates its surfaces (sptSurfaceCrossings.h): each
 *        crossing of opacity a and colour c with transmittance T so far adds
 *        T a c and leaves T (1 - a); an actor of opacity 1 ends the ray there.
 *
 * The actors' triangles (in world coordinates, colours as a vtkMapper gives
 * them: scalars through the lookup table times the property's opacity, or
 * the property's colour and opacity) and a hierarchy over them are built
 * once, and again only when an actor, its data, mapper, lookup table,
 * property or matrix changed. A mapper without translucent actors runs none
 * of this (Apply returns at once).
 */
#ifndef sptExactSurfaces_h
#define sptExactSurfaces_h

#include "sptBoundingVolumeHierarchy.h"
#include "sptExactScene.h"
#include "sptSurfaceCrossings.h"

#include <array>
#include <vector>

class vtkActorCollection;
class vtkObject;

namespace spt
{
class ExactSurfaces
{
public:
  /**
   * The visible actors of actors, prepared (cached); an actor without a
   * vtkPolyData mapper input is reported through reporter and left out.
   * True when what the rays see changed since the last call.
   */
  bool Prepare(vtkActorCollection* actors, vtkObject* reporter);

  bool IsEmpty() const { return this->Triangles.empty(); }
  std::size_t GetNumberOfTriangles() const { return this->Triangles.size(); }

  /**
   * result (the volumes' integral of ray, whose segments and transfer
   * functions workspace still holds) with the surfaces' crossings composited
   * in order; TFirst becomes the nearest of the medium and the surfaces.
   */
  void Apply(const ExactRay& ray, const ExactScene::Workspace& workspace, double tolerance,
    ExactRayResult& result) const;

private:
  using RGBA = std::array<double, 4>;
  std::vector<TriangleVertices> Triangles;
  std::vector<std::array<RGBA, 3>> Colors; // per vertex, opacity in [3]
  std::vector<int> Surface;                // which actor each triangle is from
  std::vector<char> Opaque;                // opacity 1 at every vertex: ends the ray
  BoundingVolumeHierarchy Hierarchy;
  std::vector<double> Signature; // what the triangles were built from
};
}

#endif
