/**
 * @file sptSurfaceBuffers.h
 * @brief One translucent actor's triangles on the GPU: positions
 *        relative to the surface's centre and one RGBA per vertex, the colours
 *        a vtkMapper gives the actor (scalars through its lookup table, per
 *        point or per cell, times the property's opacity, or the property's
 *        colour and opacity).
 *
 * Rebuilt only when the surface, its mapper, lookup table or property
 * changed (GetNumberOfUploads()); the actor's matrix is applied when drawn,
 * so moving it uploads nothing.
 */
#ifndef sptSurfaceBuffers_h
#define sptSurfaceBuffers_h

#include "vtkNew.h"
#include "vtkType.h"

#include <string>

class vtkActor;
class vtkMatrix4x4;
class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkShaderProgram;
class vtkWindow;

namespace spt
{
class SurfaceBuffers
{
public:
  SurfaceBuffers();
  ~SurfaceBuffers();

  /**
   * Uploads actor's triangles and colours if anything they come from changed
   * since the last upload. False, with error set, when the actor has no
   * mapper with vtkPolyData input.
   */
  bool Update(vtkOpenGLRenderWindow* window, vtkActor* actor, std::string& error);

  /**
   * Draws the triangles with program (bound, its view uniforms set):
   * modelToEye from worldToEye and the actor's matrix, triangleOffset.
   */
  void Draw(vtkShaderProgram* program, vtkMatrix4x4* worldToEye, vtkMatrix4x4* modelToWorld,
    int triangleOffset);

  vtkIdType GetNumberOfTriangles() const { return this->NumberOfTriangles; }
  /// The triangles' bounds in the actor's model coordinates (before its matrix).
  const double* GetBounds() const { return this->Bounds; }
  long long GetNumberOfUploads() const { return this->Uploads; }
  std::size_t GetGPUBytes() const { return this->Bytes; }
  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkNew<vtkOpenGLBufferObject> Vertices; // x, y, z, r, g, b, a floats per vertex
  vtkNew<vtkOpenGLVertexArrayObject> VertexArray;
  vtkShaderProgram* BoundProgram = nullptr;
  vtkMTimeType UploadTime = 0;
  vtkIdType NumberOfTriangles = 0;
  double Shift[3] = { 0.0, 0.0, 0.0 };
  double Bounds[6] = { 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 };
  long long Uploads = 0;
  std::size_t Bytes = 0;
};
}

#endif
