#include "sptSurfaceBuffers.h"

#include "sptSurfaceTriangles.h"

#include "vtkActor.h"
#include "vtkMapper.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkScalarsToColors.h"
#include "vtkShaderProgram.h"
#include "vtk_glew.h"

#include <algorithm>
#include <vector>

namespace
{
constexpr int FloatsPerVertex = 7;
}

namespace spt
{
SurfaceBuffers::SurfaceBuffers() = default;
SurfaceBuffers::~SurfaceBuffers() = default;

//------------------------------------------------------------------------------
bool SurfaceBuffers::Update(vtkOpenGLRenderWindow*, vtkActor* actor, std::string& error)
{
  vtkMapper* mapper = actor->GetMapper();
  if (!mapper)
  {
    error = "the actor has no mapper";
    return false;
  }
  mapper->Update();
  auto* surface = vtkPolyData::SafeDownCast(mapper->GetInput());
  if (!surface)
  {
    error = "the actor's mapper has no vtkPolyData input";
    return false;
  }
  vtkProperty* property = actor->GetProperty();
  vtkMTimeType changed = std::max(
    { surface->GetMTime(), mapper->GetMTime(), property->GetMTime() });
  if (mapper->GetLookupTable())
  {
    changed = std::max(changed, mapper->GetLookupTable()->GetMTime());
  }
  if (this->UploadTime != 0 && changed <= this->UploadTime)
  {
    return true;
  }

  // Colours as the actor's own mapper would give them.
  const SurfaceTriangles coloured = SurfaceTriangles::ColouredAsActor(surface, actor);
  vtkPolyData* triangles = coloured.GetMesh();

  triangles->GetBounds(this->Bounds);
  for (int i = 0; i < 3; ++i)
  {
    // Relative to the centre: float keeps its digits for offset surfaces.
    this->Shift[i] = triangles->GetNumberOfPoints() > 0
      ? 0.5 * (this->Bounds[2 * i] + this->Bounds[2 * i + 1])
      : 0.0;
  }
  std::vector<float> vertices;
  vertices.reserve(3 * FloatsPerVertex * triangles->GetNumberOfPolys());
  coloured.ForEachTriangle([&](const vtkIdType ids[3], const std::array<SurfaceRGBA, 3>& colors) {
    for (int v = 0; v < 3; ++v)
    {
      const double* p = triangles->GetPoint(ids[v]);
      for (int i = 0; i < 3; ++i)
      {
        vertices.push_back(static_cast<float>(p[i] - this->Shift[i]));
      }
      for (int c = 0; c < 4; ++c)
      {
        vertices.push_back(static_cast<float>(colors[v][c]));
      }
    }
  });
  this->NumberOfTriangles = static_cast<vtkIdType>(vertices.size() / (3 * FloatsPerVertex));
  this->Bytes = sizeof(float) * vertices.size();
  if (this->NumberOfTriangles > 0 &&
    !this->Vertices->Upload(vertices, vtkOpenGLBufferObject::ArrayBuffer))
  {
    error = "could not upload the surface's triangles";
    this->NumberOfTriangles = 0;
    this->Bytes = 0;
    return false;
  }
  this->BoundProgram = nullptr; // the vertex array is set up again
  this->UploadTime = changed;
  ++this->Uploads;
  return true;
}

//------------------------------------------------------------------------------
void SurfaceBuffers::Draw(vtkShaderProgram* program, vtkMatrix4x4* worldToEye,
  vtkMatrix4x4* modelToWorld, int triangleOffset)
{
  if (this->NumberOfTriangles == 0)
  {
    return;
  }
  vtkNew<vtkMatrix4x4> modelToEye;
  modelToEye->SetElement(0, 3, this->Shift[0]);
  modelToEye->SetElement(1, 3, this->Shift[1]);
  modelToEye->SetElement(2, 3, this->Shift[2]);
  vtkMatrix4x4::Multiply4x4(modelToWorld, modelToEye, modelToEye);
  vtkMatrix4x4::Multiply4x4(worldToEye, modelToEye, modelToEye);
  vtkNew<vtkMatrix4x4> transposed; // GLSL reads column-major
  vtkMatrix4x4::Transpose(modelToEye, transposed);
  program->SetUniformMatrix("modelToEye", transposed);
  program->SetUniformi("triangleOffset", triangleOffset);
  this->VertexArray->Bind();
  if (this->BoundProgram != program)
  {
    this->VertexArray->ReleaseGraphicsResources();
    this->VertexArray->Bind();
    const int stride = FloatsPerVertex * sizeof(float);
    this->VertexArray->AddAttributeArray(
      program, this->Vertices, "vertexMC", 0, stride, VTK_FLOAT, 3, false);
    this->VertexArray->AddAttributeArray(
      program, this->Vertices, "colorMC", 3 * sizeof(float), stride, VTK_FLOAT, 4, false);
    this->BoundProgram = program;
  }
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(3 * this->NumberOfTriangles));
  this->VertexArray->Release();
}

//------------------------------------------------------------------------------
void SurfaceBuffers::ReleaseGraphicsResources(vtkWindow*)
{
  this->Vertices->ReleaseGraphicsResources();
  this->VertexArray->ReleaseGraphicsResources();
  this->BoundProgram = nullptr;
  this->UploadTime = 0;
  this->NumberOfTriangles = 0;
  this->Bytes = 0;
}
}
