/**
 * @file sptCellBuffers.h
 * @brief The mesh on the GPU: each tetrahedron's four faces as triangles
 *        (vertex + index buffers), and as five texels of a buffer texture
 *        the fragment shader reads by gl_PrimitiveID / 4: vertex 0 and the
 *        cell's size, then its barycentric gradients and vertex scalars.
 *
 * Coordinates are uploaded relative to a shift (the data's centre), in float,
 * so that large offsets lose no precision; the mapper folds the shift into
 * its model-to-eye matrix in double.
 */
#ifndef sptCellBuffers_h
#define sptCellBuffers_h

#include "vtkNew.h"
#include "vtkType.h"

#include <array>
#include <memory>
#include <vector>

class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

namespace spt
{
struct TetrahedralMesh;

class CellBuffers
{
public:
  /// RGBA32F texels per cell in the texture buffer (80 bytes).
  static constexpr int TexelsPerCell = 5;
  static constexpr int FloatsPerCell = 4 * TexelsPerCell;
  /// RGBA32F texels per cell of the vertex-gradient buffer (point normals only, 64 bytes).
  static constexpr int VertexGradientTexelsPerCell = 4;

  CellBuffers();
  ~CellBuffers();

  /**
   * Uploads the mesh's cells for which keep is nonzero (all when keep is
   * empty) and that have a volume (TetrahedronHasVolume); shift is
   * subtracted from every point first, and mesh.ScalarRange[0] from every
   * scalar. Per cell, the texture buffer holds vertex 0 with the sum of its
   * three edges' lengths, then for each vertex k the gradient of its
   * barycentric coordinate (model axes, computed in double) with its scalar.
   *
   * The cells go up in batches of at most cellsPerBatch (0: as many as one
   * texture buffer holds, GL_MAX_TEXTURE_BUFFER_SIZE / TexelsPerCell), one texture
   * buffer and one draw call each: a mesh larger than the context's texture
   * buffer limit still renders.
   *
   * With vertexGradients (3 per mesh point, model axes: point normals), each
   * batch also gets a second texture buffer, "vertexGradients", of four
   * texels per cell: vertex k's gradient (xyz), in the order of the cell's
   * barycentric coordinates. Without it (null) there is no such buffer.
   */
  bool Upload(vtkOpenGLRenderWindow* window, const TetrahedralMesh& mesh, const double shift[3],
    const std::vector<unsigned char>& keep, vtkIdType cellsPerBatch = 0,
    const std::vector<double>* vertexGradients = nullptr);

  /// Binds the vertex array (for program) and the index buffer.
  void Bind(vtkShaderProgram* program);
  void Release();

  /**
   * Draws every cell's four faces, batch by batch: each batch's texture
   * buffer is bound to the sampler "cells" (and its vertex gradients, if
   * uploaded, to "vertexGradients"), and, when program uses it, the
   * uniform "cellOffset" is firstCell plus the batch's first cell, so cells
   * keep one numbering (the random numbers) however they are batched.
   */
  void Draw(vtkShaderProgram* program, int firstCell);

  vtkIdType GetNumberOfCells() const { return this->NumberOfCells; }
  int GetNumberOfBatches() const { return static_cast<int>(this->Batches.size()); }
  std::size_t GetGPUBytes() const { return this->Bytes; }
  /// Whether the last upload included the vertex gradients (point normals).
  bool HasVertexGradients() const { return this->VertexGradients; }
  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkNew<vtkOpenGLBufferObject> Vertices;
  vtkNew<vtkOpenGLBufferObject> Indices;
  /// Cells [First, First + Count) in their own texture buffer.
  struct Batch
  {
    vtkNew<vtkOpenGLBufferObject> Data;
    vtkNew<vtkTextureObject> Texture;
    vtkNew<vtkOpenGLBufferObject> GradientData; // point normals only
    vtkNew<vtkTextureObject> GradientTexture;
    vtkIdType First = 0;
    vtkIdType Count = 0;
  };
  std::vector<std::unique_ptr<Batch>> Batches;
  vtkNew<vtkOpenGLVertexArrayObject> VertexArray;
  vtkShaderProgram* BoundProgram = nullptr;
  vtkIdType NumberOfCells = 0;
  std::size_t Bytes = 0;
  bool VertexGradients = false;

  void ReleaseBatches(vtkWindow* window);
};
}

#endif
