#include "sptExactSurfaces.h"

#include "sptSurfaceTriangles.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkMapper.h"
#include "vtkMatrix4x4.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkScalarsToColors.h"
#include "vtkSetGet.h"

#include <algorithm>
#include <cstdint>

namespace
{
/// The mapper's vtkPolyData (updated), or nullptr.
vtkPolyData* SurfaceOf(vtkActor* actor)
{
  vtkMapper* mapper = actor->GetMapper();
  if (!mapper)
  {
    return nullptr;
  }
  mapper->Update();
  return vtkPolyData::SafeDownCast(mapper->GetInputDataObject(0, 0));
}
}

namespace spt
{
//------------------------------------------------------------------------------
bool ExactSurfaces::Prepare(vtkActorCollection* actors, vtkObject* reporter)
{
  std::vector<vtkActor*> visible;
  std::vector<double> signature;
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    if (!actor->GetVisibility())
    {
      continue;
    }
    vtkPolyData* surface = SurfaceOf(actor);
    if (!surface)
    {
      vtkErrorWithObjectMacro(reporter, "Translucent actor " << actor
          << " is not drawn: its mapper has no vtkPolyData input.");
      continue;
    }
    visible.push_back(actor);
    vtkMapper* mapper = actor->GetMapper();
    vtkMTimeType time = std::max({ surface->GetMTime(), mapper->GetMTime(), actor->GetMTime(),
      actor->GetProperty()->GetMTime() });
    if (mapper->GetLookupTable())
    {
      time = std::max(time, mapper->GetLookupTable()->GetMTime());
    }
    signature.push_back(static_cast<double>(reinterpret_cast<std::uintptr_t>(actor)));
    signature.push_back(static_cast<double>(time));
    const double* matrix = actor->GetMatrix()->GetData();
    signature.insert(signature.end(), matrix, matrix + 16);
  }
  if (signature == this->Signature)
  {
    return false;
  }
  this->Signature = signature;
  this->Triangles.clear();
  this->Colors.clear();
  this->Surface.clear();
  this->Opaque.clear();
  std::vector<BoundingVolumeHierarchy::Box> boxes;
  for (std::size_t index = 0; index < visible.size(); ++index)
  {
    vtkActor* actor = visible[index];
    // Colours as the actor's own mapper would give them (the stochastic
    // mapper's surfaces and the reference's AddSurface(vtkActor*) alike).
    const SurfaceTriangles triangles = SurfaceTriangles::ColouredAsActor(SurfaceOf(actor), actor);
    vtkPolyData* mesh = triangles.GetMesh();
    vtkMatrix4x4* matrix = actor->GetMatrix();
    triangles.ForEachTriangle([&](const vtkIdType ids[3], const std::array<RGBA, 3>& vertexColors) {
      TriangleVertices triangle;
      bool opaque = true;
      for (int v = 0; v < 3; ++v)
      {
        double p[4] = { 0.0, 0.0, 0.0, 1.0 };
        mesh->GetPoint(ids[v], p);
        matrix->MultiplyPoint(p, p);
        for (int i = 0; i < 3; ++i)
        {
          triangle[v][i] = p[i] / p[3];
        }
        opaque = opaque && vertexColors[v][3] >= 1.0;
      }
      BoundingVolumeHierarchy::Box box;
      for (int axis = 0; axis < 3; ++axis)
      {
        box[2 * axis] = std::min({ triangle[0][axis], triangle[1][axis], triangle[2][axis] });
        box[2 * axis + 1] = std::max({ triangle[0][axis], triangle[1][axis], triangle[2][axis] });
      }
      this->Triangles.push_back(triangle);
      this->Colors.push_back(vertexColors);
      this->Surface.push_back(static_cast<int>(index));
      this->Opaque.push_back(opaque ? 1 : 0);
      boxes.push_back(box);
    });
  }
  this->Hierarchy.Build(boxes);
  return true;
}

//------------------------------------------------------------------------------
void ExactSurfaces::Apply(const ExactRay& ray, const ExactScene::Workspace& workspace,
  double tolerance, ExactRayResult& result) const
{
  if (this->Triangles.empty())
  {
    return;
  }
  thread_local std::vector<SurfaceCrossing> crossings;
  crossings.clear();
  const std::array<double, 3> origin = { ray.Origin[0], ray.Origin[1], ray.Origin[2] };
  const std::array<double, 3> direction = { ray.Direction[0], ray.Direction[1], ray.Direction[2] };
  double inverse[3];
  for (int i = 0; i < 3; ++i)
  {
    inverse[i] = 1.0 / direction[i];
  }
  double tEnd = ray.TEnd;
  std::array<double, 3> behind = { 0.0, 0.0, 0.0 };
  bool opaqueHit = false;
  this->Hierarchy.Traverse(origin.data(), inverse, 0.0, ray.TEnd, [&](std::uint32_t t) {
    double u = 0.0, v = 0.0;
    const double hit = IntersectTriangle(this->Triangles[t], origin, direction, &u, &v);
    if (!(hit >= 0.0 && hit < tEnd))
    {
      return;
    }
    // The colour and opacity there, interpolated as the rasterizer does.
    const auto& vertex = this->Colors[t];
    RGBA rgba;
    for (int c = 0; c < 4; ++c)
    {
      rgba[c] = (1.0 - u - v) * vertex[0][c] + u * vertex[1][c] + v * vertex[2][c];
    }
    if (this->Opaque[t])
    {
      tEnd = hit;
      behind = { rgba[0], rgba[1], rgba[2] };
      opaqueHit = true;
    }
    else
    {
      crossings.push_back({ hit, rgba[3], { rgba[0], rgba[1], rgba[2] }, this->Surface[t] });
    }
  });
  // Crossings behind an opaque actor found later do not count.
  crossings.erase(std::remove_if(crossings.begin(), crossings.end(),
                    [tEnd](const SurfaceCrossing& c) { return c.T >= tEnd; }),
    crossings.end());
  if (crossings.empty() && !opaqueHit)
  {
    return;
  }
  MergeSurfaceCrossings(crossings, 1e-9 * ray.TEnd);
  result.Integral =
    IntegrateRayWithSurfaces(workspace.Segments, crossings, workspace.Transfers, 0.0, tEnd, tolerance);
  if (opaqueHit)
  {
    for (int c = 0; c < 3; ++c)
    {
      result.Integral.Color[c] += result.Integral.Transmittance * behind[c];
    }
    result.Integral.Transmittance = 0.0;
    result.TFirst = std::min(result.TFirst, tEnd);
  }
  if (!crossings.empty())
  {
    result.TFirst = std::min(result.TFirst, crossings.front().T);
  }
}
}
