#include "sptCellBuffers.h"

#include <algorithm>
#include <cmath>

#include "sptTetrahedralMesh.h"

#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <vector>

namespace spt
{
CellBuffers::CellBuffers() = default;
CellBuffers::~CellBuffers() = default;

//------------------------------------------------------------------------------
bool CellBuffers::Upload(vtkOpenGLRenderWindow* window, const TetrahedralMesh& mesh,
  const double shift[3], const std::vector<unsigned char>& keep, vtkIdType cellsPerBatch,
  const std::vector<double>* vertexGradients)
{
  const vtkIdType points = static_cast<vtkIdType>(mesh.Points.size() / 3);
  std::vector<vtkIdType> kept;
  for (vtkIdType c = 0; c < mesh.GetNumberOfTetrahedra(); ++c)
  {
    // Zero-volume cells hold no medium and have no face planes to intersect.
    const vtkIdType* ids = &mesh.Tetrahedra[4 * c];
    double e[3][3];
    for (int k = 0; k < 3; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        e[k][i] = mesh.Points[3 * ids[k + 1] + i] - mesh.Points[3 * ids[0] + i];
      }
    }
    if ((keep.empty() || keep[c]) && TetrahedronHasVolume(e[0], e[1], e[2]))
    {
      kept.push_back(c);
    }
  }
  const vtkIdType cells = static_cast<vtkIdType>(kept.size());
  // Only the points the kept cells use, numbered in the order they are first
  // used: a grid whose cells use few of its points (a partition sharing the
  // whole point set, or most cells left out as transparent) uploads and
  // transforms no more than it draws, and neighbouring cells stay near in
  // the vertex buffer.
  std::vector<unsigned int> renumbered(points, ~0u);
  std::vector<float> vertices;
  vertices.reserve(3 * std::min<vtkIdType>(points, 4 * cells));
  for (vtkIdType cell : kept)
  {
    for (int v = 0; v < 4; ++v)
    {
      const vtkIdType id = mesh.Tetrahedra[4 * cell + v];
      if (renumbered[id] == ~0u)
      {
        renumbered[id] = static_cast<unsigned int>(vertices.size() / 3);
        for (int i = 0; i < 3; ++i)
        {
          vertices.push_back(static_cast<float>(mesh.Points[3 * id + i] - shift[i]));
        }
      }
    }
  }
  // Four triangles per cell, one per face, in cell order: gl_PrimitiveID / 4
  // is the cell. Faces are wound outward, whatever the file's winding (spx is
  // inverted), so that culling front faces leaves one fragment per cell and
  // pixel: on its exit face.
  std::vector<unsigned int> indices(12 * cells);
  std::vector<float> cellData(CellBuffers::FloatsPerCell * cells);
  // Point normals: each cell's four vertex gradients, in its own texels (the
  // shader has the cell, not its vertex ids).
  std::vector<float> gradientData(vertexGradients ? 4 * VertexGradientTexelsPerCell * cells : 0);
  static const int faces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
  for (vtkIdType c = 0; c < cells; ++c)
  {
    const vtkIdType cell = kept[c];
    const vtkIdType* ids = &mesh.Tetrahedra[4 * cell];
    const double* p0 = &mesh.Points[3 * ids[0]];
    double e[3][3];
    for (int k = 0; k < 3; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        e[k][i] = mesh.Points[3 * ids[k + 1] + i] - p0[i];
      }
    }
    const double volume6 = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
      e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
      e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    // The face table is outward for positive volume; swap two vertices otherwise.
    const bool inverted = volume6 < 0.0;
    for (int f = 0; f < 4; ++f)
    {
      for (int v = 0; v < 3; ++v)
      {
        const int corner = faces[f][inverted ? 2 - v : v];
        indices[12 * c + 3 * f + v] = renumbered[ids[corner]];
      }
    }
    // What every fragment of the cell needs, once per cell and in double:
    // vertex 0 (shifted) and the sum of the edge lengths (the scale of the
    // parallel-face tolerance), then per vertex k the gradient of its
    // barycentric coordinate, lambda_k(x) = g_k . (x - p0) + [k == 0], with
    // its scalar. The gradients are the rows of the edge matrix's inverse
    // (g_0 = -(g_1 + g_2 + g_3), summed in double): a cell far thinner than
    // the mesh (1e-6 of it) keeps its planes, which float vertex positions
    // at the mesh's scale would round away; the shader takes the ray into
    // this cell-local frame instead of forming the planes per fragment.
    float* texels = &cellData[CellBuffers::FloatsPerCell * c];
    double g[4][3];
    for (int r = 0; r < 3; ++r)
    {
      // Row r of E^-1 (E's columns are the edges): cross products over 6 V.
      const double* a = e[(r + 1) % 3];
      const double* b = e[(r + 2) % 3];
      g[r + 1][0] = (a[1] * b[2] - a[2] * b[1]) / volume6;
      g[r + 1][1] = (a[2] * b[0] - a[0] * b[2]) / volume6;
      g[r + 1][2] = (a[0] * b[1] - a[1] * b[0]) / volume6;
    }
    double extent = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      g[0][i] = -(g[1][i] + g[2][i] + g[3][i]);
      extent += std::sqrt(e[i][0] * e[i][0] + e[i][1] * e[i][1] + e[i][2] * e[i][2]);
    }
    for (int i = 0; i < 3; ++i)
    {
      texels[i] = vertices[3 * renumbered[ids[0]] + i];
    }
    texels[3] = static_cast<float>(extent);
    for (int k = 0; k < 4; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        texels[4 * (k + 1) + i] = static_cast<float>(g[k][i]);
      }
      // Relative to the range's low end, taken in double: a field like
      // 1e12 + [0, 10] (64-bit ids, absolute temperatures) keeps its digits.
      texels[4 * (k + 1) + 3] = static_cast<float>(
        (mesh.CellScalars ? mesh.Scalars[cell] : mesh.Scalars[ids[k]]) - mesh.ScalarRange[0]);
    }
    if (vertexGradients)
    {
      float* gradients = &gradientData[4 * VertexGradientTexelsPerCell * c];
      for (int k = 0; k < 4; ++k)
      {
        for (int i = 0; i < 3; ++i)
        {
          gradients[4 * k + i] = static_cast<float>((*vertexGradients)[3 * ids[k] + i]);
        }
      }
    }
  }
  this->ReleaseBatches(window);
  if (cells == 0)
  {
    this->Vertices->ReleaseGraphicsResources();
    this->Indices->ReleaseGraphicsResources();
    return true; // nothing visible: nothing to draw
  }
  if (!this->Vertices->Upload(vertices, vtkOpenGLBufferObject::ArrayBuffer) ||
    !this->Indices->Upload(indices, vtkOpenGLBufferObject::ElementArrayBuffer))
  {
    return false;
  }
  // One texture buffer holds at most GL_MAX_TEXTURE_BUFFER_SIZE texels.
  GLint texels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &texels);
  vtkIdType perBatch =
    std::max<vtkIdType>(1, static_cast<vtkIdType>(texels) / CellBuffers::TexelsPerCell);
  if (cellsPerBatch > 0)
  {
    perBatch = std::min(perBatch, cellsPerBatch);
  }
  for (vtkIdType first = 0; first < cells; first += perBatch)
  {
    std::unique_ptr<Batch> batch(new Batch);
    batch->First = first;
    batch->Count = std::min(perBatch, cells - first);
    if (!batch->Data->Upload(&cellData[FloatsPerCell * first],
          static_cast<std::size_t>(FloatsPerCell * batch->Count),
          vtkOpenGLBufferObject::TextureBuffer))
    {
      return false;
    }
    batch->Texture->SetContext(window);
    if (!batch->Texture->CreateTextureBuffer(
          static_cast<unsigned int>(TexelsPerCell * batch->Count), 4, VTK_FLOAT, batch->Data))
    {
      return false;
    }
    if (vertexGradients)
    {
      const std::size_t floats = 4 * VertexGradientTexelsPerCell;
      batch->GradientTexture->SetContext(window);
      if (!batch->GradientData->Upload(&gradientData[floats * first],
            static_cast<std::size_t>(floats * batch->Count), vtkOpenGLBufferObject::TextureBuffer) ||
        !batch->GradientTexture->CreateTextureBuffer(
          static_cast<unsigned int>(VertexGradientTexelsPerCell * batch->Count), 4, VTK_FLOAT,
          batch->GradientData))
      {
        return false;
      }
    }
    this->Batches.push_back(std::move(batch));
  }
  this->BoundProgram = nullptr;
  this->NumberOfCells = cells;
  this->VertexGradients = vertexGradients != nullptr;
  this->Bytes = sizeof(float) * (vertices.size() + cellData.size() + gradientData.size()) +
    sizeof(unsigned int) * indices.size();
  return true;
}

//------------------------------------------------------------------------------
void CellBuffers::ReleaseBatches(vtkWindow* window)
{
  for (const auto& batch : this->Batches)
  {
    batch->Data->ReleaseGraphicsResources();
    batch->Texture->ReleaseGraphicsResources(window);
    batch->GradientData->ReleaseGraphicsResources();
    batch->GradientTexture->ReleaseGraphicsResources(window);
  }
  this->Batches.clear();
  this->NumberOfCells = 0;
  this->Bytes = 0;
  this->VertexGradients = false;
}

//------------------------------------------------------------------------------
void CellBuffers::Bind(vtkShaderProgram* program)
{
  this->VertexArray->Bind();
  if (this->BoundProgram != program)
  {
    this->VertexArray->ReleaseGraphicsResources();
    this->VertexArray->Bind();
    this->VertexArray->AddAttributeArray(
      program, this->Vertices, "vertexMC", 0, 3 * sizeof(float), VTK_FLOAT, 3, false);
    this->BoundProgram = program;
  }
  this->Indices->Bind();
}

//------------------------------------------------------------------------------
void CellBuffers::Draw(vtkShaderProgram* program, int firstCell)
{
  const bool numbered = program->IsUniformUsed("cellOffset");
  const bool gradients = this->VertexGradients && program->IsUniformUsed("vertexGradients");
  for (const auto& batch : this->Batches)
  {
    batch->Texture->Activate();
    program->SetUniformi("cells", batch->Texture->GetTextureUnit());
    if (gradients)
    {
      batch->GradientTexture->Activate();
      program->SetUniformi("vertexGradients", batch->GradientTexture->GetTextureUnit());
    }
    if (numbered)
    {
      program->SetUniformi("cellOffset", firstCell + static_cast<int>(batch->First));
    }
    // gl_PrimitiveID restarts at 0 in each draw: the shader's cell index is
    // the batch's own, as its texture buffer is.
    const std::size_t offset = sizeof(unsigned int) * 12 * static_cast<std::size_t>(batch->First);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(12 * batch->Count), GL_UNSIGNED_INT,
      reinterpret_cast<const void*>(offset));
    if (gradients)
    {
      batch->GradientTexture->Deactivate();
    }
    batch->Texture->Deactivate();
  }
}

//------------------------------------------------------------------------------
void CellBuffers::Release()
{
  this->Indices->Release();
  this->VertexArray->Release();
}

//------------------------------------------------------------------------------
void CellBuffers::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Vertices->ReleaseGraphicsResources();
  this->Indices->ReleaseGraphicsResources();
  this->ReleaseBatches(window);
  this->VertexArray->ReleaseGraphicsResources();
  this->BoundProgram = nullptr;
}
}
