#include "sptGPUVolume.h"

#include "sptCompositeLeaves.h"
#include "sptEnsembleTextures.h"
#include "sptTrackLength.h"
#include "sptTransferFunction.h"

#include "vtkDataSet.h"
#include "vtkMatrix4x4.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>

namespace spt
{
namespace
{
/// Entries of the transfer-function tables (docs/model.md section 4).
constexpr int TableSize = 4096;

/// Latest modification of the input, leaves of a composite included.
vtkMTimeType InputTime(vtkDataObject* input)
{
  vtkMTimeType time = input ? input->GetMTime() : 0;
  for (vtkDataSet* dataset : DatasetLeaves(input))
  {
    time = std::max(time, dataset->GetMTime());
  }
  return time;
}

/// Appends mesh to total (point ids shifted past total's points).
void AppendMesh(const TetrahedralMesh& mesh, TetrahedralMesh& total, bool first)
{
  const vtkIdType offset = static_cast<vtkIdType>(total.Points.size() / 3);
  total.Points.insert(total.Points.end(), mesh.Points.begin(), mesh.Points.end());
  for (vtkIdType id : mesh.Tetrahedra)
  {
    total.Tetrahedra.push_back(id + offset);
  }
  total.Scalars.insert(total.Scalars.end(), mesh.Scalars.begin(), mesh.Scalars.end());
  total.CellScalars = mesh.CellScalars;
  total.SkippedNonFinite += mesh.SkippedNonFinite;
  total.InputCells += mesh.InputCells;
  total.ScalarRange[0] =
    first ? mesh.ScalarRange[0] : std::min(total.ScalarRange[0], mesh.ScalarRange[0]);
  total.ScalarRange[1] =
    first ? mesh.ScalarRange[1] : std::max(total.ScalarRange[1], mesh.ScalarRange[1]);
}

/// Row-major VTK matrix -> the column-major floats GLSL expects.
void UploadMatrix(vtkShaderProgram* program, const char* name, vtkMatrix4x4* matrix)
{
  vtkNew<vtkMatrix4x4> transposed;
  vtkMatrix4x4::Transpose(matrix, transposed);
  program->SetUniformMatrix(name, transposed);
}
}

//------------------------------------------------------------------------------
GPUVolume::GPUVolume() = default;
GPUVolume::~GPUVolume() = default;

//------------------------------------------------------------------------------
bool GPUVolume::PrepareMesh(vtkDataObject* input, const ScalarSelection& selection,
  std::string& error, std::string& warning)
{
  const std::string key = selection.ArrayName + "/" + std::to_string(selection.Association) +
    "/" + std::to_string(selection.Component);
  const vtkMTimeType time = InputTime(input);
  if (time == this->MeshTime && key == this->SelectionKey)
  {
    return this->MeshValid; // unchanged: the error, if any, was reported already

  }
  this->MeshTime = time;
  this->SelectionKey = key;
  this->CellsUploaded = false;
  this->VertexGradients.clear(); // of the old mesh
  this->VertexGradients.shrink_to_fit();
  this->VertexGradientsValid = false;
  this->TablesValid = false; // the tables span the scalar range
  this->Changed = true;
  const std::vector<vtkDataSet*> datasets = DatasetLeaves(input);
  if (datasets.size() <= 1)
  {
    this->MeshValid = BuildTetrahedralMesh(
      datasets.empty() ? nullptr : datasets.front(), selection, this->Mesh, error);
  }
  else
  {
    // All sub-domains become one set of cells: their particles meet in the
    // same depth test of every repetition, whatever order they come in.
    this->Mesh = TetrahedralMesh();
    this->MeshValid = true;
    for (std::size_t d = 0; d < datasets.size() && this->MeshValid; ++d)
    {
      TetrahedralMesh part;
      this->MeshValid = BuildTetrahedralMesh(datasets[d], selection, part, error);
      if (!this->MeshValid)
      {
        error = "block " + std::to_string(d) + ": " + error;
      }
      else
      {
        AppendMesh(part, this->Mesh, d == 0);
      }
    }
  }
  if (!this->MeshValid)
  {
    return false;
  }
  if (this->Mesh.SkippedNonFinite > 0)
  {
    warning = std::to_string(this->Mesh.SkippedNonFinite) +
      " cells touch NaN or infinite scalars and are not drawn.";
  }
  // Upload coordinates relative to the centre: floats keep their digits there.
  double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (std::size_t p = 0; p < this->Mesh.Points.size(); p += 3)
  {
    for (int i = 0; i < 3; ++i)
    {
      bounds[2 * i] = std::min(bounds[2 * i], this->Mesh.Points[p + i]);
      bounds[2 * i + 1] = std::max(bounds[2 * i + 1], this->Mesh.Points[p + i]);
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    this->Shift[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
  }
  std::copy(bounds, bounds + 6, this->Bounds);
  return true;
}

//------------------------------------------------------------------------------
bool GPUVolume::PrepareTables(vtkVolumeProperty* property, vtkOpenGLRenderWindow* window,
  bool cullTransparent, std::string& error, std::string& warning, bool trackLength)
{
  const vtkMTimeType time = property ? property->GetMTime() : 0;
  if (this->TablesValid && this->TableTime == time && this->CullTransparent == cullTransparent &&
    (!trackLength || this->ColorCumulativeUploaded))
  {
    return true;
  }
  this->CullTransparent = cullTransparent;
  TransferFunction tf;
  if (!tf.Build(property, error, warning) || !this->PrepareShading(property, error, warning))
  {
    this->TablesValid = false;
    return false;
  }
  TransferFunctionTable table =
    BuildTransferFunctionTable(tf, this->Mesh.ScalarRange[0], this->Mesh.ScalarRange[1], TableSize);
  if (trackLength)
  {
    BuildColorCumulativeTable(tf, table);
  }
  // Leave out cells whose whole scalar range maps to zero opacity: they can
  // never hold a particle. The scalar is linear in a cell, so its range is
  // that of its vertices.
  const TetrahedralMesh& mesh = this->Mesh;
  std::vector<unsigned char> visible(mesh.GetNumberOfTetrahedra(), 1);
  for (vtkIdType c = 0; c < mesh.GetNumberOfTetrahedra(); ++c)
  {
    double low = VTK_DOUBLE_MAX, high = -VTK_DOUBLE_MAX;
    for (int v = 0; v < 4; ++v)
    {
      const double s =
        mesh.CellScalars ? mesh.Scalars[c] : mesh.Scalars[mesh.Tetrahedra[4 * c + v]];
      low = std::min(low, s);
      high = std::max(high, s);
    }
    visible[c] = cullTransparent && tf.IsTransparentOn(low, high) ? 0 : 1;
  }
  this->TableTime = time;
  this->TablesValid = true;
  // Upload only what changed: a new colour map keeps the cells (the same
  // ones are visible), a property modified without a new table (ParaView
  // touches its properties) keeps both.
  if (visible != this->Visible)
  {
    this->Visible.swap(visible);
    this->CellsUploaded = false;
  }
  if (this->TexturesUploaded && table.ScalarMin == this->Table.ScalarMin &&
    table.ScalarMax == this->Table.ScalarMax && table.Extinction == this->Table.Extinction &&
    table.Color == this->Table.Color &&
    (!trackLength || (this->ColorCumulativeUploaded && table.ColorCumulative == this->Table.ColorCumulative)))
  {
    return true;
  }
  this->Table = std::move(table);
  this->ColorCumulativeUploaded = false;
  this->ColorCumulativeTexture->ReleaseGraphicsResources(window);
  if (trackLength)
  {
    vtkTextureObject* texture = this->ColorCumulativeTexture;
    SetUpFloatRGBA(texture, window);
    this->ColorCumulativeUploaded =
      texture->Create2DFromRaw(TableSize, 3, 4, VTK_FLOAT, this->Table.ColorCumulative.data());
  }
  for (vtkTextureObject* texture :
    { this->ExtinctionTexture.GetPointer(), this->ColorTexture.GetPointer() })
  {
    texture->SetContext(window);
    texture->ReleaseGraphicsResources(window);
    texture->SetInternalFormat(GL_RGBA32F);
    texture->SetFormat(GL_RGBA);
    texture->SetDataType(GL_FLOAT);
  }
  this->ExtinctionTexture->Create1DFromRaw(TableSize, 4, VTK_FLOAT, this->Table.Extinction.data());
  this->ColorTexture->Create1DFromRaw(TableSize, 4, VTK_FLOAT, this->Table.Color.data());
  this->GuideTexture->SetContext(window);
  this->GuideTexture->ReleaseGraphicsResources(window);
  this->GuideTexture->SetInternalFormat(GL_RG32F);
  this->GuideTexture->SetFormat(GL_RG);
  this->GuideTexture->SetDataType(GL_FLOAT);
  this->GuideTexture->Create1DFromRaw(TableSize, 2, VTK_FLOAT, this->Table.Guide.data());
  this->TexturesUploaded = true;
  ++this->TableUploads;
  this->Changed = this->Changed || !this->Reuploading;
  return true;
}

//------------------------------------------------------------------------------
void GPUVolume::Invalidate()
{
  this->TablesValid = false;
  this->TexturesUploaded = false;
  this->CellsUploaded = false;
  // The same content again: not a change of the image (real changes of the
  // property restart the ensemble through its modification time anyway).
  this->Reuploading = true;
}

//------------------------------------------------------------------------------
bool GPUVolume::UploadCells(vtkOpenGLRenderWindow* window, vtkIdType cellsPerBatch,
  std::string& error, bool pointNormals)
{
  // Vertex gradients only where they change the image: a shaded volume with
  // a gradient (cell scalars have none: they shade alike with either normals).
  const bool vertexGradients = pointNormals && this->Shading.Shade && !this->Mesh.CellScalars;
  if (this->CellsUploaded && this->CellsPerBatch == cellsPerBatch &&
    this->Cells.HasVertexGradients() == vertexGradients)
  {
    return true;
  }
  this->CellsPerBatch = cellsPerBatch;
  if (vertexGradients && !this->VertexGradientsValid)
  {
    ComputeVertexGradients(this->Mesh, this->VertexGradients); // once per mesh
    this->VertexGradientsValid = true;
  }
  if (!this->Cells.Upload(window, this->Mesh, this->Shift, this->Visible, cellsPerBatch,
        vertexGradients ? &this->VertexGradients : nullptr))
  {
    error = "could not upload " + std::to_string(this->Mesh.GetNumberOfTetrahedra()) +
      " cells to the GPU";
    return false;
  }
  this->CellsUploaded = true;
  ++this->CellUploads;
  this->Changed = this->Changed || !this->Reuploading;
  this->Reuploading = false;
  return true;
}

//------------------------------------------------------------------------------
bool GPUVolume::TakeChanged()
{
  const bool changed = this->Changed;
  this->Changed = false;
  return changed;
}

//------------------------------------------------------------------------------
void GPUVolume::Draw(vtkOpenGLState* state, vtkShaderProgram* program,
  const ShaderVariant& variant, vtkMatrix4x4* worldToEye, vtkMatrix4x4* modelToWorld,
  int cellOffset)
{
  if (this->Cells.GetNumberOfCells() == 0)
  {
    return;
  }
  // Model (shifted) -> eye in double, then float.
  vtkNew<vtkMatrix4x4> shift, modelToEye;
  shift->SetElement(0, 3, this->Shift[0]);
  shift->SetElement(1, 3, this->Shift[1]);
  shift->SetElement(2, 3, this->Shift[2]);
  vtkMatrix4x4::Multiply4x4(modelToWorld, shift, modelToEye);
  vtkMatrix4x4::Multiply4x4(worldToEye, modelToEye, modelToEye);
  UploadMatrix(program, "modelToEye", modelToEye);
  // The ray goes into the cells' frame (model axes): the linear part's
  // inverse, in double, column-major.
  vtkNew<vtkMatrix4x4> eyeToModel;
  vtkMatrix4x4::Invert(modelToEye, eyeToModel);
  float linear[9];
  for (int column = 0; column < 3; ++column)
  {
    for (int row = 0; row < 3; ++row)
    {
      linear[3 * column + row] = static_cast<float>(eyeToModel->GetElement(row, column));
    }
  }
  program->SetUniformMatrix3x3("eyeToModel", linear);
  // The cells' scalars are uploaded relative to the mesh's lowest (CellBuffers).
  program->SetUniformf(
    "tableMin", static_cast<float>(this->Table.ScalarMin - this->Mesh.ScalarRange[0]));
  program->SetUniformf(
    "tableSpan", static_cast<float>(this->Table.ScalarMax - this->Table.ScalarMin));
  program->SetUniformi("tableSize", this->Table.Size);
  if (!variant.CellScalars)
  {
    program->SetUniformf("switchWidth", static_cast<float>(LimitSwitchWidth(this->Table)));
    program->SetUniformf("guideScale", this->Table.GuideScale);
    const float ends[2] = { this->Table.Extinction[1],
      this->Table.Extinction[4 * (this->Table.Size - 1) + 1] };
    program->SetUniform2f("extinctionEnds", ends);
  }
  // cellOffset (SPT_MULTI_VOLUME) is set per batch by Draw.
  this->Cells.Bind(program);
  this->ExtinctionTexture->Activate();
  program->SetUniformi("extinctionTable", this->ExtinctionTexture->GetTextureUnit());
  this->ColorTexture->Activate();
  program->SetUniformi("colorTable", this->ColorTexture->GetTextureUnit());
  if (!variant.CellScalars)
  {
    this->GuideTexture->Activate();
    program->SetUniformi("guideTable", this->GuideTexture->GetTextureUnit());
  }
  this->SetShadingUniforms(program, variant);
  const bool colorCumulative = variant.TrackPass && !variant.CellScalars && this->ColorCumulativeUploaded;
  if (colorCumulative)
  {
    this->ColorCumulativeTexture->Activate();
    program->SetUniformi(
      "colorCumulativeTable", this->ColorCumulativeTexture->GetTextureUnit());
  }
  // Exit faces only: faces are wound outward (CellBuffers), so the exit faces
  // are the back faces; a mirroring matrix turns that over. The shader checks
  // the exit face anyway (one fragment per cell).
  state->vtkglEnable(GL_CULL_FACE);
  state->vtkglCullFace(modelToWorld->Determinant() < 0.0 ? GL_BACK : GL_FRONT);
  this->Cells.Draw(program, cellOffset);
  state->vtkglDisable(GL_CULL_FACE);
  if (colorCumulative)
  {
    this->ColorCumulativeTexture->Deactivate();
  }
  if (!variant.CellScalars)
  {
    this->GuideTexture->Deactivate();
  }
  this->ColorTexture->Deactivate();
  this->ExtinctionTexture->Deactivate();
  this->Cells.Release();
}

//------------------------------------------------------------------------------
bool GPUVolume::PrepareShading(
  vtkVolumeProperty* property, std::string& error, std::string& warning)
{
  std::string shadingWarning;
  if (!ReadShading(property, this->Shading, error, shadingWarning))
  {
    return false;
  }
  const std::size_t nodes = this->Shading.GradientOpacityMultiplier.GetNodes().size();
  if (this->Shading.GradientOpacity && nodes > ShaderVariant::MaximumGradientOpacityNodes)
  {
    error = "the gradient opacity function has " + std::to_string(nodes) + " nodes; at most " +
      std::to_string(ShaderVariant::MaximumGradientOpacityNodes) + " are supported";
    return false;
  }
  if (!shadingWarning.empty())
  {
    warning += (warning.empty() ? "" : "; ") + shadingWarning;
  }
  return true;
}

//------------------------------------------------------------------------------
void GPUVolume::SetShadingUniforms(vtkShaderProgram* program, const ShaderVariant& variant) const
{
  // A volume without shading in a shaded scene: the identity (1 c + 0).
  if (variant.Shade)
  {
    const ShadingCoefficients& k = this->Shading.Coefficients;
    const float shading[4] = { static_cast<float>(this->Shading.Shade ? k.Ambient : 1.0),
      static_cast<float>(this->Shading.Shade ? k.Diffuse : 0.0),
      static_cast<float>(this->Shading.Shade ? k.Specular : 0.0),
      static_cast<float>(this->Shading.Shade ? k.SpecularPower : 0.0) };
    program->SetUniform4f("shading", shading);
  }
  if (variant.PointNormals)
  {
    // Else (unshaded, or cell scalars in a scene with point normals) the cell's gradient.
    program->SetUniformi("hasVertexGradients", this->Cells.HasVertexGradients() ? 1 : 0);
  }
  if (variant.GradientOpacity)
  {
    float nodes[ShaderVariant::MaximumGradientOpacityNodes][2] = {};
    int count = 0;
    if (this->Shading.GradientOpacity)
    {
      for (const auto& node : this->Shading.GradientOpacityMultiplier.GetNodes())
      {
        nodes[count][0] = static_cast<float>(node[0]);
        nodes[count][1] = static_cast<float>(node[1]);
        ++count;
      }
    }
    program->SetUniformi("gradientOpacityCount", count);
    program->SetUniform2fv("gradientOpacity", ShaderVariant::MaximumGradientOpacityNodes, nodes);
  }
}

//------------------------------------------------------------------------------
std::size_t GPUVolume::GetGPUBytes() const
{
  // Two RGBA32F 1-D tables and the RG32F guide while they are on the GPU.
  const std::size_t tables =
    (this->TexturesUploaded ? std::size_t(this->Table.Size) * 10 * sizeof(float) : 0) +
    (this->ColorCumulativeUploaded ? std::size_t(this->Table.Size) * 12 * sizeof(float) : 0);
  return this->Cells.GetGPUBytes() + tables;
}

//------------------------------------------------------------------------------
std::size_t GPUVolume::GetHostBytes() const
{
  // What the vectors hold (capacity: what is allocated, not just used).
  const TetrahedralMesh& mesh = this->Mesh;
  return sizeof(double) * (mesh.Points.capacity() + mesh.Scalars.capacity()) +
    sizeof(vtkIdType) * mesh.Tetrahedra.capacity() +
    sizeof(double) * this->VertexGradients.capacity() +
    sizeof(float) *
      (this->Table.Extinction.capacity() + this->Table.Color.capacity() +
        this->Table.ColorCumulative.capacity() +
        this->Table.Guide.capacity()) +
    this->Visible.capacity();
}

//------------------------------------------------------------------------------
void GPUVolume::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Cells.ReleaseGraphicsResources(window);
  this->ExtinctionTexture->ReleaseGraphicsResources(window);
  this->ColorTexture->ReleaseGraphicsResources(window);
  this->GuideTexture->ReleaseGraphicsResources(window);
  this->ColorCumulativeTexture->ReleaseGraphicsResources(window);
  this->ColorCumulativeUploaded = false;
  this->CellsUploaded = false;
  this->TablesValid = false;
  this->TexturesUploaded = false;
  this->Changed = true;
}
}
