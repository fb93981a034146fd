#include "vtkExactTetrahedraMapper.h"

#include "sptDepthPeelingCall.h"
#include "sptRendererQueries.h"
#include "sptExactScene.h"
#include "sptExactSurfaces.h"
#include "sptImageWithDepth.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkExactTetrahedraMapper);

namespace
{
/// point = M (x, y, z, 1), divided by w.
void Transform(vtkMatrix4x4* matrix, const double in[3], double out[3])
{
  double p[4] = { in[0], in[1], in[2], 1.0 };
  matrix->MultiplyPoint(p, p);
  for (int i = 0; i < 3; ++i)
  {
    out[i] = p[i] / p[3];
  }
}

/// What a frame's image depends on besides the volumes: if it is the same,
/// the last image is drawn again.
struct FrameKey
{
  vtkMTimeType CameraTime = 0; // a modified camera is a new frame (as for spt)
  std::vector<double> Camera;  // the composite projection matrix
  int Viewport[4] = { 0, 0, 0, 0 };
  int PixelSize = 0;
  double Tolerance = 0.0;
  std::vector<float> OpaqueDepth;

  bool operator==(const FrameKey& other) const
  {
    return this->CameraTime == other.CameraTime && this->Camera == other.Camera &&
      std::equal(this->Viewport, this->Viewport + 4, other.Viewport) &&
      this->PixelSize == other.PixelSize && this->Tolerance == other.Tolerance &&
      this->OpaqueDepth == other.OpaqueDepth;
  }
};
}

//------------------------------------------------------------------------------
struct vtkExactTetrahedraMapper::Internals
{
  spt::ExactScene Scene;
  spt::ExactSurfaces Surfaces;                 // AddTranslucentActor's, crossed exactly
  vtkNew<vtkActorCollection> TranslucentActors;
  spt::ImageWithDepth Drawer;
  vtkOpenGLRenderWindow* Window = nullptr;
  std::vector<float> OpaqueDepth; // window depth per viewport pixel; empty: none
  std::vector<float> Image;       // premultiplied RGBA per image pixel
  std::vector<float> ImageDepth;  // window depth per image pixel (1: no medium)
  int ImageSize[2] = { 0, 0 };
  FrameKey LastKey;
  spt::DepthPeelingCall::Record Peel; // the last frame of VTK's depth peeling drawn
  bool Complete = false;        // the last image was not aborted
  double SecondsPerRay = 0.0;   // measured on the last integrated frame
  bool WarnedMultisampled = false;
};

//------------------------------------------------------------------------------
vtkExactTetrahedraMapper::vtkExactTetrahedraMapper()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkExactTetrahedraMapper::~vtkExactTetrahedraMapper() = default;

//------------------------------------------------------------------------------
void vtkExactTetrahedraMapper::AddTranslucentActor(vtkActor* actor)
{
  if (!actor)
  {
    vtkErrorMacro("AddTranslucentActor: the actor is null.");
    return;
  }
  if (!this->Internal->TranslucentActors->IsItemPresent(actor))
  {
    this->Internal->TranslucentActors->AddItem(actor);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkExactTetrahedraMapper::RemoveTranslucentActor(vtkActor* actor)
{
  if (actor && this->Internal->TranslucentActors->IsItemPresent(actor))
  {
    this->Internal->TranslucentActors->RemoveItem(actor);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkExactTetrahedraMapper::RemoveAllTranslucentActors()
{
  if (this->Internal->TranslucentActors->GetNumberOfItems() > 0)
  {
    this->Internal->TranslucentActors->RemoveAllItems();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkExactTetrahedraMapper::GetNumberOfTranslucentActors()
{
  return this->Internal->TranslucentActors->GetNumberOfItems();
}

//------------------------------------------------------------------------------
vtkActorCollection* vtkExactTetrahedraMapper::GetTranslucentActors()
{
  return this->Internal->TranslucentActors;
}

//------------------------------------------------------------------------------
bool vtkExactTetrahedraMapper::PrepareVolumes(vtkRenderer* renderer, vtkVolume* volume)
{
  Internals& internal = *this->Internal;
  internal.Scene.SetTolerance(this->Tolerance);
  // The clipping planes clip every port's volume (a bad plane: nothing drawn).
  std::vector<spt::HalfSpace> clipping;
  if (!this->GetClipHalfSpaces(clipping))
  {
    return false;
  }
  internal.Scene.SetClipping(clipping);
  internal.Scene.SetNumberOfVolumes(MaximumNumberOfInputs);
  bool drawn[MaximumNumberOfInputs] = {};
  const std::vector<DrawnInput> inputs = this->ResolveDrawnInputs(volume);
  this->WarnUnmodelledLighting(renderer, inputs);
  for (const DrawnInput& input : inputs)
  {
    vtkDataObject* data = this->GetInputDataObject(input.Port, 0);
    spt::ExactVolumeSource source;
    source.Data = data;
    source.Selection = this->GetScalarSelection(input.Port, data);
    source.Property = input.Volume->GetProperty();
    source.Matrix = input.Volume->GetMatrix()->GetData(); // by value: see sptExactScene
    source.PointNormals = this->PointNormals != 0;
    std::string error, warning;
    drawn[input.Port] = internal.Scene.Prepare(input.Port, source, error, warning);
    this->ReportInput(input, drawn[input.Port], error, warning.empty() ? "" : warning + ".");
  }
  for (int port = 0; port < MaximumNumberOfInputs; ++port)
  {
    if (!drawn[port])
    {
      internal.Scene.ClearVolume(port);
    }
  }
  return std::find(drawn, drawn + MaximumNumberOfInputs, true) != drawn + MaximumNumberOfInputs;
}

//------------------------------------------------------------------------------
int vtkExactTetrahedraMapper::ChoosePixelSize(
  vtkRenderer* renderer, vtkVolume* volume, int width, int height)
{
  (void)renderer;
  const Internals& internal = *this->Internal;
  if (this->InteractivePixelSize <= 1 || !(internal.SecondsPerRay > 0.0))
  {
    return 1;
  }
  // VTK allots each prop 1 / (desired update rate) shared out: while still
  // (0.0001 frames per second by default) that is hours, while interacting a
  // fraction of a second.
  const double fullFrame = internal.SecondsPerRay * width * height;
  const double allotted = volume->GetAllocatedRenderTime();
  if (!(fullFrame > allotted))
  {
    return 1;
  }
  // Rays fall with the square of the block side.
  const int fitting = static_cast<int>(std::ceil(std::sqrt(fullFrame / std::max(allotted, 1e-6))));
  return std::min(64, std::max(this->InteractivePixelSize, fitting));
}

//------------------------------------------------------------------------------
void vtkExactTetrahedraMapper::IntegrateImage(
  vtkRenderer* renderer, int width, int height, int pixelSize)
{
  Internals& internal = *this->Internal;
  const int imageWidth = (width + pixelSize - 1) / pixelSize;
  const int imageHeight = (height + pixelSize - 1) / pixelSize;
  internal.ImageSize[0] = imageWidth;
  internal.ImageSize[1] = imageHeight;
  internal.Image.assign(static_cast<std::size_t>(imageWidth) * imageHeight * 4, 0.0f);
  internal.ImageDepth.assign(static_cast<std::size_t>(imageWidth) * imageHeight, 1.0f);

  // Pixel centre -> ray from the near plane to the far plane, as the
  // reference casts it (vtkStochasticReferenceRenderer).
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> project, unproject;
  project->DeepCopy(
    camera->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1.0, 1.0));
  vtkMatrix4x4::Invert(project, unproject);
  const std::vector<float>& opaque = internal.OpaqueDepth;
  // The headlight of shaded volumes (sptShading.h).
  double light[3];
  spt::HeadlightDirection(camera->GetPosition(), camera->GetFocalPoint(), light);

  auto integrateBlock = [&](int rowBegin, int rowEnd, int columnBegin, int columnEnd,
                          spt::ExactScene::Workspace& workspace) {
    for (vtkIdType row = rowBegin; row < rowEnd; ++row)
    {
      for (int column = columnBegin; column < columnEnd; ++column)
      {
        // The block's centre in viewport pixels (the pixel centre for blocks of one).
        const double x = 0.5 * (column * pixelSize + std::min(width, (column + 1) * pixelSize));
        const double y =
          0.5 * (row * pixelSize + std::min(height, static_cast<int>(row + 1) * pixelSize));
        const double ndc[2] = { 2.0 * x / width - 1.0, 2.0 * y / height - 1.0 };
        const double nearNDC[3] = { ndc[0], ndc[1], -1.0 }, farNDC[3] = { ndc[0], ndc[1], 1.0 };
        double nearPoint[3], farPoint[3];
        Transform(unproject, nearNDC, nearPoint);
        Transform(unproject, farNDC, farPoint);
        spt::ExactRay ray;
        double length = 0.0;
        for (int i = 0; i < 3; ++i)
        {
          ray.Origin[i] = nearPoint[i];
          ray.Direction[i] = farPoint[i] - nearPoint[i];
          length += ray.Direction[i] * ray.Direction[i];
        }
        length = std::sqrt(length);
        for (double& d : ray.Direction)
        {
          d /= length;
        }
        ray.TEnd = length;
        if (!opaque.empty())
        {
          const int px = std::min(width - 1, static_cast<int>(x));
          const int py = std::min(height - 1, static_cast<int>(y));
          const double depth = opaque[static_cast<std::size_t>(py) * width + px];
          if (depth < 1.0)
          {
            const double surfaceNDC[3] = { ndc[0], ndc[1], 2.0 * depth - 1.0 };
            double surface[3];
            Transform(unproject, surfaceNDC, surface);
            double t = 0.0;
            for (int i = 0; i < 3; ++i)
            {
              t += (surface[i] - nearPoint[i]) * ray.Direction[i];
            }
            ray.TEnd = std::max(0.0, std::min(length, t));
          }
        }
        spt::ExactRayResult result = internal.Scene.Integrate(ray, light, workspace);
        internal.Surfaces.Apply(ray, workspace, this->Tolerance, result);
        const std::size_t pixel = static_cast<std::size_t>(row) * imageWidth + column;
        float* rgba = &internal.Image[4 * pixel];
        for (int c = 0; c < 3; ++c)
        {
          rgba[c] = static_cast<float>(result.Integral.Color[c]);
        }
        rgba[3] = static_cast<float>(1.0 - result.Integral.Transmittance);
        if (std::isfinite(result.TFirst))
        {
          double first[3], clip[3];
          for (int i = 0; i < 3; ++i)
          {
            first[i] = ray.Origin[i] + result.TFirst * ray.Direction[i];
          }
          Transform(project, first, clip);
          internal.ImageDepth[pixel] =
            static_cast<float>(std::min(1.0, std::max(0.0, 0.5 * (clip[2] + 1.0))));
        }
      }
    }
  };

  // Tiles of pixels, one task each (neighbouring rays cross the same cells,
  // which stay in cache), in batches with progress and abort between; each
  // thread keeps its scratch space over the whole frame.
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  this->InvokeEvent(vtkCommand::StartEvent, nullptr);
  this->UpdateProgress(0.0);
  constexpr int tile = 16;
  const int tileColumns = (imageWidth + tile - 1) / tile;
  const int tiles = tileColumns * ((imageHeight + tile - 1) / tile);
  vtkSMPThreadLocal<spt::ExactScene::Workspace> workspaces;
  auto integrateTiles = [&](vtkIdType begin, vtkIdType end) {
    spt::ExactScene::Workspace& workspace = workspaces.Local();
    for (vtkIdType t = begin; t < end; ++t)
    {
      const int row = static_cast<int>(t / tileColumns) * tile;
      const int column = static_cast<int>(t % tileColumns) * tile;
      integrateBlock(row, std::min(imageHeight, row + tile), column,
        std::min(imageWidth, column + tile), workspace);
    }
  };
  const int batch = std::max(1, tiles / 20);
  internal.Complete = true;
  for (int first = 0; first < tiles; first += batch)
  {
    if (this->AbortExecute)
    {
      internal.Complete = false;
      break;
    }
    vtkSMPTools::For(first, std::min(tiles, first + batch), 1, integrateTiles);
    this->UpdateProgress(double(std::min(tiles, first + batch)) / tiles);
  }
  this->InvokeEvent(vtkCommand::EndEvent, nullptr);
  timer->StopTimer();
  this->LastIntegrationSeconds = timer->GetElapsedTime();
  if (internal.Complete)
  {
    internal.SecondsPerRay =
      this->LastIntegrationSeconds / std::max(1.0, double(imageWidth) * imageHeight);
  }
}

//------------------------------------------------------------------------------
void vtkExactTetrahedraMapper::Render(vtkRenderer* renderer, vtkVolume* volume)
{
  Internals& internal = *this->Internal;
  // Inside VTK's dual depth peeling of volumes: the image once per frame,
  // into the peel's front layer (sptDepthPeelingCall.h).
  spt::DepthPeelingCall peel(
    this, vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()), volume, internal.Peel);
  if (!peel.Draws())
  {
    return;
  }
  // 1. Cells and transfer functions of every input (rebuilt only on change).
  if (!this->PrepareVolumes(renderer, volume))
  {
    return;
  }
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!window)
  {
    vtkErrorMacro("Needs an OpenGL render window to draw its image into.");
    return;
  }
  if (internal.Window && internal.Window != window)
  {
    this->ReleaseGraphicsResources(internal.Window);
  }
  internal.Window = window;
  int width, height, x, y;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
  if (width <= 0 || height <= 0)
  {
    return;
  }

  // 2. The opaque scene's depth ends the rays (read only where there is one).
  internal.OpaqueDepth.clear();
  this->LastOpaqueDepthRead = spt::HasOpaqueGeometry(renderer);
  if (this->LastOpaqueDepthRead &&
    !spt::ImageWithDepth::ReadDepth(
      x, y, width, height, internal.OpaqueDepth, peel.SceneFramebuffer()))
  {
    internal.OpaqueDepth.clear();
    if (!internal.WarnedMultisampled)
    {
      vtkWarningMacro("The window's depth could not be read back (a multisampled window?): "
                      "opaque geometry does not end the rays; use SetMultiSamples(0).");
      internal.WarnedMultisampled = true;
    }
  }

  // 3. Integrate the rays, unless nothing the image depends on changed.
  FrameKey key;
  vtkMatrix4x4* composite = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    renderer->GetTiledAspectRatio(), -1.0, 1.0);
  key.Camera.assign(composite->GetData(), composite->GetData() + 16);
  key.CameraTime = renderer->GetActiveCamera()->GetMTime();
  const int viewport[4] = { x, y, width, height };
  std::copy(viewport, viewport + 4, key.Viewport);
  key.PixelSize = this->ChoosePixelSize(renderer, volume, width, height);
  key.Tolerance = this->Tolerance;
  key.OpaqueDepth = internal.OpaqueDepth;
  const bool surfacesChanged = internal.Surfaces.Prepare(internal.TranslucentActors, this);
  const bool changed = internal.Scene.TakeChanged() || surfacesChanged;
  this->AbortExecute = 0;
  if (changed || !internal.Complete || !(key == internal.LastKey))
  {
    this->IntegrateImage(renderer, width, height, key.PixelSize);
    internal.LastKey = std::move(key);
  }
  else
  {
    this->LastIntegrationSeconds = 0.0;
  }
  this->LastPixelSize = internal.LastKey.PixelSize;

  // 4. The image over the scene, at its depth.
  if (!internal.Drawer.Draw(window, peel.TargetX(x), peel.TargetY(y), width, height,
        internal.ImageSize[0], internal.ImageSize[1], this->LastPixelSize, internal.Image.data(),
        internal.ImageDepth.data()))
  {
    vtkErrorMacro("Could not draw the image (" << internal.ImageSize[0] << " x "
                                               << internal.ImageSize[1]
                                               << "): float textures or the shader failed.");
  }
}

//------------------------------------------------------------------------------
void vtkExactTetrahedraMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internal->Drawer.ReleaseGraphicsResources(window);
  if (window == this->Internal->Window)
  {
    this->Internal->Window = nullptr;
  }
}

//------------------------------------------------------------------------------
bool vtkExactTetrahedraMapper::GetLastImage(vtkImageData* image)
{
  const Internals& internal = *this->Internal;
  if (!image || internal.Image.empty())
  {
    return false;
  }
  image->SetExtent(0, internal.ImageSize[0] - 1, 0, internal.ImageSize[1] - 1, 0, 0);
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(vtkIdType(internal.ImageSize[0]) * internal.ImageSize[1]);
  std::copy(internal.Image.begin(), internal.Image.end(), rgba->GetPointer(0));
  image->GetPointData()->SetScalars(rgba);
  return true;
}

//------------------------------------------------------------------------------
vtkIdType vtkExactTetrahedraMapper::GetNumberOfCells()
{
  return this->Internal->Scene.GetNumberOfCells();
}

//------------------------------------------------------------------------------
int vtkExactTetrahedraMapper::GetNumberOfCellBuilds()
{
  return this->Internal->Scene.GetNumberOfCellBuilds();
}

//------------------------------------------------------------------------------
vtkIdType vtkExactTetrahedraMapper::GetHostMemoryInBytes()
{
  const Internals& internal = *this->Internal;
  return static_cast<vtkIdType>(internal.Scene.GetMemoryBytes() +
    sizeof(float) *
      (internal.Image.capacity() + internal.ImageDepth.capacity() +
        internal.OpaqueDepth.capacity() + internal.LastKey.OpaqueDepth.capacity()));
}

//------------------------------------------------------------------------------
void vtkExactTetrahedraMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "InteractivePixelSize: " << this->InteractivePixelSize << "\n";
  os << indent << "LastPixelSize: " << this->LastPixelSize << "\n";
  os << indent << "TranslucentActors: " << this->Internal->TranslucentActors->GetNumberOfItems()
     << "\n";
  os << indent << "LastIntegrationSeconds: " << this->LastIntegrationSeconds << "\n";
  os << indent << "LastOpaqueDepthRead: " << (this->LastOpaqueDepthRead ? "yes" : "no") << "\n";
}
