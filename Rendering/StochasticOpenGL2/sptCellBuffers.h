/**
 * @file sptCellBuffers.h
 * @brief The mesh on the GPU: each tetrahedron's four faces as triangles
 *        (vertex + index buffers) and its vertices and scalars as four texels
 *        of a buffer texture the fragment shader reads by gl_PrimitiveID / 4.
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
  CellBuffers();
  ~CellBuffers();

  /**
   * Uploads the mesh's cells for which keep is nonzero (all when keep is
   * empty) and that have a volume (TetrahedronHasVolume); shift is
   * subtracted from every point first, and mesh.ScalarRange[0] from every
   * scalar. Per cell, the texture buffer holds vertex 0 and the edges to
   * vertices 1-3 (each computed in double), with each vertex's scalar.
   */
  bool Upload(vtkOpenGLRenderWindow* window, const TetrahedralMesh& mesh, const double shift[3],
    const std::vector<unsigned char>& keep);

  /// Binds the vertex array for program and the cell texture; returns the texture unit.
  int Bind(vtkShaderProgram* program);
  void Release();

  /// Draws every cell's four faces.
  void Draw();

  vtkIdType GetNumberOfCells() const { return this->NumberOfCells; }
  std::size_t GetGPUBytes() const { return this->Bytes; }
  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkNew<vtkOpenGLBufferObject> Vertices;
  vtkNew<vtkOpenGLBufferObject> Indices;
  vtkNew<vtkOpenGLBufferObject> CellData;
  vtkNew<vtkTextureObject> CellTexture;
  vtkNew<vtkOpenGLVertexArrayObject> VertexArray;
  vtkShaderProgram* BoundProgram = nullptr;
  vtkIdType NumberOfCells = 0;
  std::size_t Bytes = 0;
};
}

#endif
