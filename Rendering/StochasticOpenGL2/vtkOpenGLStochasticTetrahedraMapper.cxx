#include "vtkOpenGLStochasticTetrahedraMapper.h"

#include "sptCellBuffers.h"
#include "sptEnsembleBuffers.h"
#include "sptTetrahedralMesh.h"
#include "sptTransferFunction.h"
#include "sptTransferFunctionTable.h"

#include "vtkAbstractArray.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkPointData.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGridBase.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include "sptStochasticTetrahedraFS.h"
#include "sptStochasticTetrahedraVS.h"

#include <algorithm>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkOpenGLStochasticTetrahedraMapper);

namespace
{
/// Entries of the transfer-function tables (SPT-MODEL section 4).
constexpr int TableSize = 4096;

/// What the accumulated ensemble depends on; any change restarts it.
/// (The repetition counts are not in it: changing them keeps accumulating.)
struct EnsembleKey
{
  std::string Settings; // what of the mapper changes the image
  vtkMTimeType Times[5] = { 0, 0, 0, 0, 0 };
  int Viewport[4] = { 0, 0, 0, 0 };
  vtkWindow* Window = nullptr;

  bool operator==(const EnsembleKey& other) const
  {
    return this->Settings == other.Settings &&
      std::equal(this->Times, this->Times + 5, other.Times) &&
      std::equal(this->Viewport, this->Viewport + 4, other.Viewport) &&
      this->Window == other.Window;
  }
};

/// The input's datasets: the grid itself, or every leaf of a composite input
/// (the sub-domains of a parallel simulation, drawn into one shared buffer).
std::vector<vtkDataSet*> InputDatasets(vtkDataObject* input)
{
  std::vector<vtkDataSet*> datasets;
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* leaf = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        datasets.push_back(leaf);
      }
    }
  }
  else if (auto* dataset = vtkDataSet::SafeDownCast(input))
  {
    datasets.push_back(dataset);
  }
  return datasets;
}

/// Latest modification of the input, leaves of a composite included.
vtkMTimeType InputTime(vtkDataObject* input)
{
  vtkMTimeType time = input ? input->GetMTime() : 0;
  for (vtkDataSet* dataset : InputDatasets(input))
  {
    time = std::max(time, dataset->GetMTime());
  }
  return time;
}

/// Appends mesh to total (point ids shifted past total's points).
void AppendMesh(const spt::TetrahedralMesh& mesh, spt::TetrahedralMesh& total, bool first)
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
  total.ScalarRange[0] = first ? mesh.ScalarRange[0] : std::min(total.ScalarRange[0], mesh.ScalarRange[0]);
  total.ScalarRange[1] = first ? mesh.ScalarRange[1] : std::max(total.ScalarRange[1], mesh.ScalarRange[1]);
}

/// Row-major VTK matrix -> the column-major floats GLSL expects, via vtkMatrix4x4.
void UploadMatrix(vtkShaderProgram* program, const char* name, vtkMatrix4x4* matrix)
{
  vtkNew<vtkMatrix4x4> transposed;
  vtkMatrix4x4::Transpose(matrix, transposed);
  program->SetUniformMatrix(name, transposed);
}
}

//------------------------------------------------------------------------------
struct vtkOpenGLStochasticTetrahedraMapper::Internals
{
  spt::TetrahedralMesh Mesh;
  vtkMTimeType MeshTime = 0;
  std::string MeshSelection;
  bool MeshValid = false;
  double Shift[3] = { 0.0, 0.0, 0.0 };

  spt::TransferFunctionTable Table;
  std::vector<unsigned char> Visible; // per cell: can its scalars give any opacity?
  vtkMTimeType TableTime = 0;
  vtkNew<vtkTextureObject> ExtinctionTexture;
  vtkNew<vtkTextureObject> ColorTexture;
  bool TablesUploaded = false;

  spt::CellBuffers Cells;
  bool CellsUploaded = false;
  spt::EnsembleBuffers Ensemble;
  EnsembleKey LastKey;
  vtkOpenGLRenderWindow* Window = nullptr;
  double SecondsPerRepetition = 0.0;
};

//------------------------------------------------------------------------------
vtkOpenGLStochasticTetrahedraMapper::vtkOpenGLStochasticTetrahedraMapper()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkOpenGLStochasticTetrahedraMapper::~vtkOpenGLStochasticTetrahedraMapper() = default;

//------------------------------------------------------------------------------
bool vtkOpenGLStochasticTetrahedraMapper::PrepareMesh()
{
  Internals& internal = *this->Internal;
  vtkDataObject* inputObject = this->GetInputDataObject(0, 0);
  const std::vector<vtkDataSet*> datasets = InputDatasets(inputObject);
  // The array is chosen on the first dataset; every other one must have it too.
  vtkDataSet* input = datasets.empty() ? nullptr : datasets.front();
  spt::ScalarSelection selection;
  const int mode = this->ScalarMode;
  const bool byField =
    mode == VTK_SCALAR_MODE_USE_POINT_FIELD_DATA || mode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA;
  bool cells = mode == VTK_SCALAR_MODE_USE_CELL_DATA || mode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA;
  if (mode == VTK_SCALAR_MODE_DEFAULT && input && !input->GetPointData()->GetScalars() &&
    input->GetCellData()->GetScalars())
  {
    cells = true; // as VTK's mappers do: point scalars if any, else cell scalars
  }
  selection.Association = cells ? spt::ScalarSelection::CellData : spt::ScalarSelection::PointData;
  if (byField && this->ArrayAccessMode == VTK_GET_ARRAY_BY_NAME && this->ArrayName)
  {
    selection.ArrayName = this->ArrayName;
  }
  else if (byField)
  {
    vtkFieldData* data = input ? (cells ? static_cast<vtkFieldData*>(input->GetCellData())
                                        : static_cast<vtkFieldData*>(input->GetPointData()))
                               : nullptr;
    const char* name = data && data->GetAbstractArray(this->ArrayId)
      ? data->GetAbstractArray(this->ArrayId)->GetName()
      : nullptr;
    selection.ArrayName = name ? name : "";
  }
  selection.Component = this->ArrayComponent;
  const std::string key = selection.ArrayName + "/" + std::to_string(selection.Association) +
    "/" + std::to_string(selection.Component);
  const vtkMTimeType time = InputTime(inputObject);
  if (time == internal.MeshTime && key == internal.MeshSelection)
  {
    return internal.MeshValid; // unchanged: the error, if any, was reported already
  }
  internal.MeshTime = time;
  internal.MeshSelection = key;
  internal.CellsUploaded = false;
  internal.TableTime = 0;
  std::string error;
  if (datasets.size() <= 1)
  {
    internal.MeshValid = spt::BuildTetrahedralMesh(input, selection, internal.Mesh, error);
  }
  else
  {
    // All sub-domains become one set of cells: their particles meet in the
    // same depth test of every repetition, whatever order they come in.
    internal.Mesh = spt::TetrahedralMesh();
    internal.MeshValid = true;
    for (std::size_t d = 0; d < datasets.size() && internal.MeshValid; ++d)
    {
      spt::TetrahedralMesh part;
      internal.MeshValid = spt::BuildTetrahedralMesh(datasets[d], selection, part, error);
      if (!internal.MeshValid)
      {
        error = "block " + std::to_string(d) + ": " + error;
      }
      else
      {
        AppendMesh(part, internal.Mesh, d == 0);
      }
    }
  }
  if (!internal.MeshValid)
  {
    vtkErrorMacro("Nothing is drawn for this volume: " << error << ".");
    return false;
  }
  if (internal.Mesh.SkippedNonFinite > 0)
  {
    vtkWarningMacro(<< internal.Mesh.SkippedNonFinite
                    << " cells touch NaN or infinite scalars and are not drawn.");
  }
  // Upload coordinates relative to the centre: floats keep their digits there.
  double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (std::size_t p = 0; p < internal.Mesh.Points.size(); p += 3)
  {
    for (int i = 0; i < 3; ++i)
    {
      bounds[2 * i] = std::min(bounds[2 * i], internal.Mesh.Points[p + i]);
      bounds[2 * i + 1] = std::max(bounds[2 * i + 1], internal.Mesh.Points[p + i]);
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    internal.Shift[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkOpenGLStochasticTetrahedraMapper::PrepareTables(vtkVolume* volume)
{
  Internals& internal = *this->Internal;
  vtkVolumeProperty* property = volume->GetProperty();
  const vtkMTimeType time = property ? property->GetMTime() : 0;
  if (internal.TableTime == time && internal.TablesUploaded)
  {
    return true;
  }
  spt::TransferFunction tf;
  std::string error, warning;
  if (!tf.Build(property, error, warning))
  {
    vtkErrorMacro("Nothing is drawn for this volume: " << error << ".");
    return false;
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
  }
  internal.Table = spt::BuildTransferFunctionTable(
    tf, internal.Mesh.ScalarRange[0], internal.Mesh.ScalarRange[1], TableSize);
  // Leave out cells whose whole scalar range maps to zero opacity: they can
  // never hold a particle. The scalar is linear in a cell, so its range is
  // that of its vertices.
  const spt::TetrahedralMesh& mesh = internal.Mesh;
  internal.Visible.assign(mesh.GetNumberOfTetrahedra(), 1);
  for (vtkIdType c = 0; c < mesh.GetNumberOfTetrahedra(); ++c)
  {
    double low = VTK_DOUBLE_MAX, high = -VTK_DOUBLE_MAX;
    for (int v = 0; v < 4; ++v)
    {
      const double s = mesh.CellScalars ? mesh.Scalars[c] : mesh.Scalars[mesh.Tetrahedra[4 * c + v]];
      low = std::min(low, s);
      high = std::max(high, s);
    }
    internal.Visible[c] = tf.IsTransparentOn(low, high) ? 0 : 1;
  }
  internal.CellsUploaded = false;
  for (vtkTextureObject* texture :
    { internal.ExtinctionTexture.GetPointer(), internal.ColorTexture.GetPointer() })
  {
    texture->SetContext(internal.Window);
    texture->ReleaseGraphicsResources(internal.Window);
    texture->SetInternalFormat(GL_RGBA32F);
    texture->SetFormat(GL_RGBA);
    texture->SetDataType(GL_FLOAT);
  }
  internal.ExtinctionTexture->Create1DFromRaw(
    TableSize, 4, VTK_FLOAT, internal.Table.Extinction.data());
  internal.ColorTexture->Create1DFromRaw(TableSize, 4, VTK_FLOAT, internal.Table.Color.data());
  internal.TableTime = time;
  internal.TablesUploaded = true;
  return true;
}

//------------------------------------------------------------------------------
void vtkOpenGLStochasticTetrahedraMapper::Render(vtkRenderer* renderer, vtkVolume* volume)
{
  Internals& internal = *this->Internal;
  // 1. Tetrahedra and scalars (no GL needed: bad input is reported first).
  if (!this->PrepareMesh())
  {
    return;
  }
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!window)
  {
    vtkErrorMacro("Needs an OpenGL render window.");
    return;
  }
  if (internal.Window && internal.Window != window)
  {
    this->ReleaseGraphicsResources(internal.Window);
  }
  internal.Window = window;

  // 2. Transfer-function tables.
  if (!this->PrepareTables(volume))
  {
    return;
  }
  if (!internal.CellsUploaded)
  {
    if (!internal.Cells.Upload(window, internal.Mesh, internal.Shift, internal.Visible))
    {
      vtkErrorMacro("Could not upload " << internal.Mesh.GetNumberOfTetrahedra()
                                        << " cells to the GPU.");
      return;
    }
    internal.CellsUploaded = true;
    internal.LastKey = EnsembleKey();
    this->NumberOfDrawnCells = internal.Cells.GetNumberOfCells();
  }

  int width, height, x, y;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
  if (width <= 0 || height <= 0 || !internal.Ensemble.Resize(window, width, height))
  {
    vtkErrorMacro("Could not allocate the ensemble buffers (" << width << " x " << height << ").");
    return;
  }

  // Restart the ensemble when anything it depends on changed.
  vtkCamera* camera = renderer->GetActiveCamera();
  EnsembleKey key;
  key.Settings = std::to_string(this->DepthMode) + "/" + std::to_string(this->Seed) + "/" +
    internal.MeshSelection;
  const vtkMTimeType times[5] = { InputTime(this->GetInputDataObject(0, 0)),
    volume->GetProperty()->GetMTime(),
    volume->GetMatrix()->GetMTime(), camera->GetMTime(), volume->GetMTime() };
  std::copy(times, times + 5, key.Times);
  const int viewport[4] = { x, y, width, height };
  std::copy(viewport, viewport + 4, key.Viewport);
  key.Window = window;
  const bool keep = this->ProgressiveRefinement && key == internal.LastKey &&
    this->AccumulatedRepetitionCount > 0;
  if (!keep)
  {
    this->AccumulatedRepetitionCount = 0;
    internal.Ensemble.ClearSum();
  }
  internal.LastKey = key;

  // While interacting, VTK allots a time per prop: fit the repetitions to it.
  int repetitions = this->RepetitionCount;
  if (internal.SecondsPerRepetition > 0.0)
  {
    const double affordable = volume->GetAllocatedRenderTime() / internal.SecondsPerRepetition;
    repetitions = std::max(1, std::min(repetitions, static_cast<int>(affordable)));
  }
  if (keep)
  {
    repetitions = std::min(repetitions,
      this->MaximumRepetitionCount - this->AccumulatedRepetitionCount);
  }

  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglViewport savedViewport(state);
  vtkOpenGLState::ScopedglScissor savedScissor(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlend(state);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  vtkOpenGLState::ScopedglDepthFunc savedDepthFunc(state);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedBlending(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable savedCulling(state, GL_CULL_FACE);

  // 3. The opaque scene's depth, under this viewport.
  internal.Ensemble.CaptureOpaqueDepth(x, y);

  if (repetitions > 0)
  {
    // Only the variant this scene needs is compiled (depth mode, projection).
    std::string defines = "#define SPT_DEPTH_MODE " + std::to_string(this->DepthMode) + "\n";
    if (camera->GetParallelProjection())
    {
      defines += "#define SPT_PARALLEL_PROJECTION\n";
    }
    std::string fragment = sptStochasticTetrahedraFS;
    fragment.replace(fragment.find("//SPT::Defines"), std::string("//SPT::Defines").size(), defines);
    vtkShaderProgram* program =
      window->GetShaderCache()->ReadyShaderProgram(sptStochasticTetrahedraVS, fragment.c_str(), "");
    if (!program)
    {
      vtkErrorMacro("The stochastic tetrahedra shader did not compile; nothing is drawn.");
      return;
    }

    // Matrices in double, then float: model (shifted) -> eye -> clip.
    vtkNew<vtkMatrix4x4> shift, modelToEye, eyeToClip, clipToEye;
    shift->SetElement(0, 3, internal.Shift[0]);
    shift->SetElement(1, 3, internal.Shift[1]);
    shift->SetElement(2, 3, internal.Shift[2]);
    vtkMatrix4x4::Multiply4x4(volume->GetMatrix(), shift, modelToEye);
    vtkMatrix4x4::Multiply4x4(camera->GetViewTransformMatrix(), modelToEye, modelToEye);
    eyeToClip->DeepCopy(
      camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1.0, 1.0));
    vtkMatrix4x4::Invert(eyeToClip, clipToEye);
    UploadMatrix(program, "modelToEye", modelToEye);
    UploadMatrix(program, "eyeToClip", eyeToClip);
    UploadMatrix(program, "clipToEye", clipToEye);
    const float size[2] = { float(width), float(height) };
    program->SetUniform2f("viewportSize", size);
    program->SetUniformf("nearDistance", static_cast<float>(camera->GetClippingRange()[0]));
    program->SetUniformf("tableMin", static_cast<float>(internal.Table.ScalarMin));
    program->SetUniformf(
      "tableSpan", static_cast<float>(internal.Table.ScalarMax - internal.Table.ScalarMin));
    program->SetUniformi("tableSize", internal.Table.Size);
    program->SetUniformf("switchWidth", static_cast<float>(spt::LimitSwitchWidth(internal.Table)));
    program->SetUniformi("cellOffset", 0);
    program->SetUniformi("seed", static_cast<int>(this->Seed));


    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    // 4. The repetitions: one exact sample of the particle model each.
    for (int r = 0; r < repetitions && internal.Cells.GetNumberOfCells() > 0; ++r)
    {
      internal.Ensemble.BeginRepetition();
      window->GetShaderCache()->ReadyShaderProgram(program);
      program->SetUniformi("repetition", this->AccumulatedRepetitionCount + r);
      program->SetUniformi("cells", internal.Cells.Bind(program));
      internal.Ensemble.GetOpaqueDepth()->Activate();
      program->SetUniformi("opaqueDepth", internal.Ensemble.GetOpaqueDepth()->GetTextureUnit());
      internal.ExtinctionTexture->Activate();
      program->SetUniformi("extinctionTable", internal.ExtinctionTexture->GetTextureUnit());
      internal.ColorTexture->Activate();
      program->SetUniformi("colorTable", internal.ColorTexture->GetTextureUnit());
      // Exit faces only: faces are wound outward (spt::CellBuffers), so the
      // exit faces are the back faces; a mirroring matrix turns that over.
      // The shader checks the exit face anyway (one fragment per cell).
      state->vtkglEnable(GL_CULL_FACE);
      state->vtkglCullFace(volume->GetMatrix()->Determinant() < 0.0 ? GL_BACK : GL_FRONT);
      internal.Cells.Draw();
      state->vtkglDisable(GL_CULL_FACE);
      internal.ColorTexture->Deactivate();
      internal.ExtinctionTexture->Deactivate();
      internal.Ensemble.GetOpaqueDepth()->Deactivate();
      internal.Cells.Release();
      internal.Ensemble.EndRepetition();
    }
    // Wait for the GPU so the time per repetition is real: it budgets the
    // repetitions of interactive renders.
    glFinish();
    timer->StopTimer();
    internal.SecondsPerRepetition = timer->GetElapsedTime() / repetitions;
    this->AccumulatedRepetitionCount += repetitions;
  }

  // 5. The mean over the scene.
  internal.Ensemble.Composite(x, y, 1.0f / std::max(1, this->AccumulatedRepetitionCount));
}

//------------------------------------------------------------------------------
bool vtkOpenGLStochasticTetrahedraMapper::GetEnsembleImage(vtkImageData* image)
{
  if (!image || this->AccumulatedRepetitionCount == 0 || !this->Internal->Window)
  {
    return false;
  }
  this->Internal->Window->MakeCurrent();
  return this->Internal->Ensemble.DownloadMean(
    image, 1.0f / this->AccumulatedRepetitionCount);
}

//------------------------------------------------------------------------------
void vtkOpenGLStochasticTetrahedraMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  Internals& internal = *this->Internal;
  internal.Cells.ReleaseGraphicsResources(window);
  internal.Ensemble.ReleaseGraphicsResources(window);
  internal.ExtinctionTexture->ReleaseGraphicsResources(window);
  internal.ColorTexture->ReleaseGraphicsResources(window);
  internal.CellsUploaded = false;
  internal.TablesUploaded = false;
  internal.LastKey = EnsembleKey();
  internal.Window = nullptr;
  this->AccumulatedRepetitionCount = 0;
}

//------------------------------------------------------------------------------
void vtkOpenGLStochasticTetrahedraMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Cells on the GPU: " << this->Internal->Cells.GetNumberOfCells() << "\n";
}
