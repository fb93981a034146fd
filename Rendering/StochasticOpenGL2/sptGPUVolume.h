/**
 * @file sptGPUVolume.h
 * @brief One volume as the stochastic mapper draws it: its tetrahedra and
 *        scalars, its transfer-function tables, and their GPU copies.
 *
 * The mapper keeps one GPUVolume per input (one for a single vtkVolume, one
 * per port for a vtkMultiVolume) and draws all of them into the same
 * stochastic buffer in every repetition, so their particles meet in one depth
 * test: that, with exact particle depths, is what makes overlapping volumes
 * right without a visibility sort (docs/model.md section 1).
 *
 * Each step is cached: the mesh until the input or the array selection
 * changes, the tables until the property changes, the GPU cells until either
 * does. Moving the camera or the volume re-uploads nothing; a new transfer
 * function re-uploads the tables, and the cells only when it changes which
 * cells can hold a particle. The upload counters let tests check that.
 */
#ifndef sptGPUVolume_h
#define sptGPUVolume_h

#include "sptCellBuffers.h"
#include "sptShaderVariant.h"
#include "sptShading.h"
#include "sptTetrahedralMesh.h"
#include "sptTransferFunctionTable.h"

#include "vtkNew.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkDataObject;
class vtkMatrix4x4;
class vtkOpenGLRenderWindow;
class vtkOpenGLState;
class vtkShaderProgram;
class vtkTextureObject;
class vtkVolumeProperty;
class vtkWindow;

namespace spt
{
class GPUVolume
{
public:
  GPUVolume();
  ~GPUVolume();
  GPUVolume(const GPUVolume&) = delete;
  GPUVolume& operator=(const GPUVolume&) = delete;

  /**
   * The tetrahedra of input (a grid, or every leaf of a composite dataset,
   * all in one cell set) with the selected scalars. Rebuilt only when the
   * input or the selection changed; returns false when nothing can be drawn,
   * with the reason in error the first time (empty while nothing changed),
   * and sets warning when cells were skipped.
   */
  bool PrepareMesh(vtkDataObject* input, const ScalarSelection& selection, std::string& error,
    std::string& warning);

  /**
   * Tables of S(s), sigma(s), c(s) over the mesh's scalar range, and which
   * cells can hold a particle at all (every cell when cullTransparent is
   * off). Rebuilt when the property or cullTransparent changed. With
   * trackLength, also the cumulative colour G_c(s) the track-length pass
   * reads (built and uploaded only for that estimator).
   */
  bool PrepareTables(vtkVolumeProperty* property, vtkOpenGLRenderWindow* window,
    bool cullTransparent, std::string& error, std::string& warning, bool trackLength = false);

  /**
   * Forgets what is on the GPU, so the next Prepare/Upload uploads again (a
   * benchmark aid); those uploads do not count as a change of the image.
   */
  void Invalidate();

  /**
   * Uploads the cells that can hold a particle, if not done since the last
   * change, in batches of at most cellsPerBatch (0: the context's limit).
   * With pointNormals, a shaded volume with point scalars also uploads its
   * cells' vertex gradients (computed once per mesh, spt::ComputeVertexGradients);
   * otherwise none exist.
   */
  bool UploadCells(vtkOpenGLRenderWindow* window, vtkIdType cellsPerBatch, std::string& error,
    bool pointNormals = false);

  /// Whether its cells' vertex gradients are on the GPU (point normals).
  bool HasVertexGradients() const { return this->Cells.HasVertexGradients(); }

  /// True when the last Prepare/Upload call rebuilt something (the image must restart).
  bool TakeChanged();

  /**
   * Sets this volume's uniforms and draws its cells into the bound buffer.
   * worldToEye: the camera's view matrix; modelToWorld: the volume's matrix;
   * cellOffset: this volume's first cell number for the random numbers, so
   * that no two volumes share a stream (set only in the variant for several
   * volumes, as the ds-limit width is only in the point-scalar one).
   */
  void Draw(vtkOpenGLState* state, vtkShaderProgram* program, const ShaderVariant& variant,
    vtkMatrix4x4* worldToEye, vtkMatrix4x4* modelToWorld, int cellOffset);

  /// Bounds of the mesh's points (model coordinates): every cell is inside.
  const double* GetBounds() const { return this->Bounds; }

  /// Uploads of the cells and of the tables since construction.
  long long GetNumberOfCellUploads() const { return this->CellUploads; }
  long long GetNumberOfTableUploads() const { return this->TableUploads; }

  /// Shading and gradient opacity, read with the tables (sptShading.h).
  const VolumeShading& GetShading() const { return this->Shading; }

  /// One scalar per cell (the cell-scalar shader variant applies).
  bool HasCellScalars() const { return this->Mesh.CellScalars; }

  vtkIdType GetNumberOfDrawnCells() const { return this->Cells.GetNumberOfCells(); }
  int GetNumberOfCellBatches() const { return this->Cells.GetNumberOfBatches(); }
  const std::string& GetSelectionKey() const { return this->SelectionKey; }

  /// Bytes of this volume's GPU buffers and textures (cells and tables), from their sizes.
  std::size_t GetGPUBytes() const;
  /// Bytes of what it keeps on the CPU: the mesh, the tables, the visibility mask.
  std::size_t GetHostBytes() const;

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  bool PrepareShading(vtkVolumeProperty* property, std::string& error, std::string& warning);
  void SetShadingUniforms(vtkShaderProgram* program, const ShaderVariant& variant) const;

  TetrahedralMesh Mesh;
  vtkMTimeType MeshTime = 0;
  std::string SelectionKey;
  bool MeshValid = false;
  double Shift[3] = { 0.0, 0.0, 0.0 }; // the mesh's centre, folded into the matrix in double
  double Bounds[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };

  TransferFunctionTable Table;
  VolumeShading Shading;
  std::vector<unsigned char> Visible; // per cell: can its scalars give any opacity?
  vtkMTimeType TableTime = 0;
  bool TablesValid = false;      // built for the current property and mesh
  bool TexturesUploaded = false; // Table is on the GPU
  long long TableUploads = 0;
  long long CellUploads = 0;
  vtkNew<vtkTextureObject> ExtinctionTexture;
  vtkNew<vtkTextureObject> ColorTexture;
  vtkNew<vtkTextureObject> GuideTexture; // the inverse's guide (TransferFunctionTable::Guide)
  vtkNew<vtkTextureObject> ColorCumulativeTexture; // G_c, Size x 3 (track-length only)
  bool ColorCumulativeUploaded = false;

  CellBuffers Cells;
  std::vector<double> VertexGradients; // per point, model axes (point normals only)
  bool VertexGradientsValid = false;   // computed for the current mesh
  vtkIdType CellsPerBatch = 0;
  bool CullTransparent = true;
  bool Reuploading = false; // Invalidate()d: the next uploads repeat what is there
  bool CellsUploaded = false;
  bool Changed = true;
};
}

#endif
