#include "vtkStochasticScene.h"

#include "sptSceneCamera.h"
#include "sptSceneData.h"
#include "sptSceneDescription.h"
#include "sptTransferFunction.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataSet.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkExactTetrahedraMapper.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProjectedTetrahedraMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStochasticMultiVolume.h"
#include "vtkStochasticTetrahedraMapper.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#ifndef SPT_DEFAULT_DATA_DIR
#define SPT_DEFAULT_DATA_DIR ""
#endif

vtkStandardNewMacro(vtkStochasticScene);

namespace
{
struct LoadedVolume
{
  vtkSmartPointer<vtkUnstructuredGrid> Grid;
  vtkSmartPointer<vtkVolumeProperty> Property;
  vtkSmartPointer<vtkVolumeProperty> ExtinctionProperty; // for vtkProjectedTetrahedraMapper
  vtkSmartPointer<vtkMatrix4x4> Matrix;
};

struct LoadedSurface
{
  vtkSmartPointer<vtkPolyData> Surface;
  double Color[3];
  double Opacity = 1.0;
};

}

//------------------------------------------------------------------------------
namespace
{
/// A mapper's own copy of the scene's planes: what it does to them (e.g.
/// RemoveAllClippingPlanes) leaves the scene and the other mappers alone.
vtkSmartPointer<vtkPlaneCollection> CopyPlanes(vtkPlaneCollection* planes)
{
  auto copy = vtkSmartPointer<vtkPlaneCollection>::New();
  for (int i = 0; i < planes->GetNumberOfItems(); ++i)
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(planes->GetItem(i)->GetOrigin());
    plane->SetNormal(planes->GetItem(i)->GetNormal());
    copy->AddItem(plane);
  }
  return copy;
}
}

struct vtkStochasticScene::Internals
{
  spt::SceneDescription Description;
  std::vector<LoadedVolume> Volumes;
  std::vector<LoadedSurface> Surfaces;
  vtkNew<vtkPlaneCollection> ClippingPlanes;
  std::string Error;
};

//------------------------------------------------------------------------------
vtkStochasticScene::vtkStochasticScene()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkStochasticScene::~vtkStochasticScene()
{
  this->SetDataDirectory(nullptr);
}

//------------------------------------------------------------------------------
std::string vtkStochasticScene::GetEffectiveDataDirectory()
{
  if (this->DataDirectory && *this->DataDirectory)
  {
    return this->DataDirectory;
  }
  const char* environment = std::getenv("SPT_DATA_DIR");
  if (environment && *environment)
  {
    return environment;
  }
  return SPT_DEFAULT_DATA_DIR;
}

//------------------------------------------------------------------------------
bool vtkStochasticScene::ReadFile(const char* path)
{
  this->Internal->Volumes.clear();
  this->Internal->Surfaces.clear();
  std::ifstream file(path ? path : "", std::ios::binary);
  if (!path || !file)
  {
    this->Internal->Error = std::string("cannot open scene file ") + (path ? path : "(null)");
    return false;
  }
  std::ostringstream text;
  text << file.rdbuf();
  const std::string directory =
    vtksys::SystemTools::GetFilenamePath(vtksys::SystemTools::CollapseFullPath(path));
  if (!this->Load(text.str(), directory))
  {
    this->Internal->Error = std::string(path) + ": " + this->Internal->Error;
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkStochasticScene::ReadString(const char* json, const char* baseDirectory)
{
  this->Internal->Volumes.clear();
  this->Internal->Surfaces.clear();
  return this->Load(json ? json : "",
    baseDirectory ? baseDirectory : vtksys::SystemTools::GetCurrentWorkingDirectory());
}

//------------------------------------------------------------------------------
bool vtkStochasticScene::Load(const std::string& text, const std::string& baseDirectory)
{
  Internals& internal = *this->Internal;
  internal.ClippingPlanes->RemoveAllItems();
  if (!spt::ParseSceneDescription(text, internal.Description, internal.Error))
  {
    return false;
  }
  const std::string data = this->GetEffectiveDataDirectory();
  for (const spt::SceneClipPlane& clip : internal.Description.Clip)
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(clip.Origin.data());
    plane->SetNormal(clip.Normal.data());
    internal.ClippingPlanes->AddItem(plane);
  }
  for (std::size_t i = 0; i < internal.Description.Volumes.size(); ++i)
  {
    const spt::SceneVolume& volume = internal.Description.Volumes[i];
    const std::string key = "volumes[" + std::to_string(i) + "]";
    const std::string path = spt::ResolveScenePath(volume.File, baseDirectory, data);
    std::string error;
    vtkSmartPointer<vtkDataObject> object = spt::ReadDataObject(path, error);
    if (!object)
    {
      internal.Error = key + ".file: " + error;
      return false;
    }
    LoadedVolume loaded;
    loaded.Grid = vtkUnstructuredGrid::SafeDownCast(object);
    if (!loaded.Grid)
    {
      internal.Error = key + ".file: " + path + " holds a " + object->GetClassName() +
        ", not an unstructured grid";
      return false;
    }
    // The transfer function is checked here, so that a bad one fails at load time.
    spt::TransferFunction check;
    if (!check.Build(volume.Opacity, volume.Color, volume.UnitDistance, true, error))
    {
      internal.Error = key + ": " + error;
      return false;
    }
    vtkNew<vtkPiecewiseFunction> opacity;
    for (const auto& node : volume.Opacity)
    {
      opacity->AddPoint(node[0], node[1]);
    }
    vtkNew<vtkColorTransferFunction> color;
    for (const auto& node : volume.Color)
    {
      color->AddRGBPoint(node[0], node[1], node[2], node[3]);
    }
    loaded.Property = vtkSmartPointer<vtkVolumeProperty>::New();
    loaded.Property->SetScalarOpacity(opacity);
    loaded.Property->SetColor(color);
    loaded.Property->SetScalarOpacityUnitDistance(volume.UnitDistance);
    loaded.Property->SetInterpolationTypeToLinear();
    loaded.Property->ShadeOff();
    if (!spt::ApplySceneShading(volume, loaded.Property, error))
    {
      internal.Error = key + "." + error;
      return false;
    }
    if (volume.HasTransform)
    {
      loaded.Matrix = vtkSmartPointer<vtkMatrix4x4>::New();
      loaded.Matrix->DeepCopy(volume.Transform.data());
    }
    internal.Volumes.push_back(loaded);
  }
  for (std::size_t i = 0; i < internal.Description.Surfaces.size(); ++i)
  {
    const spt::SceneSurface& surface = internal.Description.Surfaces[i];
    const std::string key = "surfaces[" + std::to_string(i) + "]";
    std::string error;
    const std::string path = spt::ResolveScenePath(surface.File, baseDirectory, data);
    vtkSmartPointer<vtkDataObject> object = spt::ReadDataObject(path, error);
    if (!object)
    {
      internal.Error = key + ".file: " + error;
      return false;
    }
    LoadedSurface loaded;
    loaded.Surface = vtkPolyData::SafeDownCast(object);
    if (!loaded.Surface)
    {
      vtkDataSet* dataset = vtkDataSet::SafeDownCast(object);
      if (!dataset)
      {
        internal.Error = key + ".file: " + path + " is not a dataset";
        return false;
      }
      vtkNew<vtkDataSetSurfaceFilter> outer;
      outer->SetInputData(dataset);
      outer->Update();
      loaded.Surface = outer->GetOutput();
    }
    std::copy(surface.Color.begin(), surface.Color.end(), loaded.Color);
    loaded.Opacity = surface.Opacity;
    internal.Surfaces.push_back(loaded);
  }
  internal.Error.clear();
  return true;
}

//------------------------------------------------------------------------------
const char* vtkStochasticScene::GetErrorMessage()
{
  return this->Internal->Error.c_str();
}

int vtkStochasticScene::GetWidth()
{
  return this->Internal->Description.Size[0];
}

int vtkStochasticScene::GetHeight()
{
  return this->Internal->Description.Size[1];
}

void vtkStochasticScene::SetSize(int width, int height)
{
  this->Internal->Description.Size = { width, height };
  this->Modified();
}

void vtkStochasticScene::GetBackground(double rgb[3])
{
  std::copy(this->Internal->Description.Background.begin(),
    this->Internal->Description.Background.end(), rgb);
}

int vtkStochasticScene::GetNumberOfVolumes()
{
  return static_cast<int>(this->Internal->Volumes.size());
}

vtkUnstructuredGrid* vtkStochasticScene::GetVolumeGrid(int index)
{
  return index >= 0 && index < this->GetNumberOfVolumes() ? this->Internal->Volumes[index].Grid
                                                          : nullptr;
}

const char* vtkStochasticScene::GetVolumeArrayName(int index)
{
  return index >= 0 && index < this->GetNumberOfVolumes()
    ? this->Internal->Description.Volumes[index].Array.c_str()
    : nullptr;
}

int vtkStochasticScene::GetVolumeAssociation(int index)
{
  return index >= 0 && index < this->GetNumberOfVolumes()
    ? this->Internal->Description.Volumes[index].Association
    : 0;
}

int vtkStochasticScene::GetVolumeComponent(int index)
{
  return index >= 0 && index < this->GetNumberOfVolumes()
    ? this->Internal->Description.Volumes[index].Component
    : -1;
}

vtkVolumeProperty* vtkStochasticScene::GetVolumeProperty(int index)
{
  return index >= 0 && index < this->GetNumberOfVolumes()
    ? this->Internal->Volumes[index].Property
    : nullptr;
}

vtkMatrix4x4* vtkStochasticScene::GetVolumeMatrix(int index)
{
  return index >= 0 && index < this->GetNumberOfVolumes() ? this->Internal->Volumes[index].Matrix
                                                          : nullptr;
}

//------------------------------------------------------------------------------
bool vtkStochasticScene::GetVolumePointNormals(int index)
{
  if (index < 0 || index >= this->GetNumberOfVolumes())
  {
    return false;
  }
  const spt::SceneVolume& description = this->Internal->Description.Volumes[index];
  return description.Shade && description.PointNormals;
}

int vtkStochasticScene::GetNumberOfSurfaces()
{
  return static_cast<int>(this->Internal->Surfaces.size());
}

vtkPolyData* vtkStochasticScene::GetSurface(int index)
{
  return index >= 0 && index < this->GetNumberOfSurfaces()
    ? this->Internal->Surfaces[index].Surface
    : nullptr;
}

void vtkStochasticScene::GetSurfaceColor(int index, double rgb[3])
{
  if (index >= 0 && index < this->GetNumberOfSurfaces())
  {
    std::copy(this->Internal->Surfaces[index].Color, this->Internal->Surfaces[index].Color + 3, rgb);
  }
}

//------------------------------------------------------------------------------
void vtkStochasticScene::GetVolumeBounds(double bounds[6])
{
  vtkMath::UninitializeBounds(bounds);
  bool first = true;
  for (const LoadedVolume& volume : this->Internal->Volumes)
  {
    double local[6];
    volume.Grid->GetBounds(local);
    // The eight corners, transformed: the bounds of the transformed box.
    for (int corner = 0; corner < 8; ++corner)
    {
      double p[4] = { local[corner & 1 ? 1 : 0], local[corner & 2 ? 3 : 2],
        local[corner & 4 ? 5 : 4], 1.0 };
      if (volume.Matrix)
      {
        volume.Matrix->MultiplyPoint(p, p);
        for (int i = 0; i < 3; ++i)
        {
          p[i] /= p[3];
        }
      }
      for (int i = 0; i < 3; ++i)
      {
        if (first)
        {
          bounds[2 * i] = bounds[2 * i + 1] = p[i];
        }
        bounds[2 * i] = std::min(bounds[2 * i], p[i]);
        bounds[2 * i + 1] = std::max(bounds[2 * i + 1], p[i]);
      }
      first = false;
    }
  }
}

//------------------------------------------------------------------------------
void vtkStochasticScene::ConfigureCamera(vtkCamera* camera)
{
  const spt::SceneCamera& description = this->Internal->Description.Camera;
  double bounds[6];
  this->GetVolumeBounds(bounds);
  spt::ConfigureSceneCamera(description, bounds, camera);
}

//------------------------------------------------------------------------------
vtkVolume* vtkStochasticScene::NewVolume(int index, vtkAbstractVolumeMapper* mapper)
{
  if (index < 0 || index >= this->GetNumberOfVolumes() || !mapper)
  {
    vtkErrorMacro("NewVolume: no volume " << index << " or no mapper.");
    return nullptr;
  }
  const LoadedVolume& loaded = this->Internal->Volumes[index];
  const spt::SceneVolume& description = this->Internal->Description.Volumes[index];
  mapper->SetInputDataObject(loaded.Grid);
  if (description.Association == 1)
  {
    mapper->SetScalarModeToUseCellFieldData();
  }
  else
  {
    mapper->SetScalarModeToUsePointFieldData();
  }
  mapper->SelectScalarArray(description.Array.c_str());
  if (auto* stochastic = vtkStochasticTetrahedraMapper::SafeDownCast(mapper))
  {
    stochastic->SetArrayComponent(description.Component);
    stochastic->SetPointNormals(description.Shade && description.PointNormals);
  }
  if (auto* exact = vtkExactTetrahedraMapper::SafeDownCast(mapper))
  {
    exact->SetArrayComponent(description.Component);
    exact->SetPointNormals(description.Shade && description.PointNormals);
  }
  vtkVolume* volume = vtkVolume::New();
  volume->SetMapper(mapper);
  if (vtkProjectedTetrahedraMapper::SafeDownCast(mapper))
  {
    // Its opacity convention differs: give it the opacity VTK documents.
    LoadedVolume& cached = this->Internal->Volumes[index];
    if (!cached.ExtinctionProperty)
    {
      cached.ExtinctionProperty = spt::NewExtinctionProperty(loaded.Property);
    }
    volume->SetProperty(cached.ExtinctionProperty);
  }
  else
  {
    volume->SetProperty(loaded.Property);
  }
  if (loaded.Matrix)
  {
    volume->SetUserMatrix(loaded.Matrix);
  }
  if (this->Internal->ClippingPlanes->GetNumberOfItems() > 0)
  {
    mapper->SetClippingPlanes(CopyPlanes(this->Internal->ClippingPlanes));
  }
  return volume;
}

//------------------------------------------------------------------------------
vtkPlaneCollection* vtkStochasticScene::GetClippingPlanes()
{
  return this->Internal->ClippingPlanes;
}

//------------------------------------------------------------------------------
template <typename Mapper>
vtkVolume* vtkStochasticScene::NewMultiVolumeOf(Mapper* mapper)
{
  const int count = this->GetNumberOfVolumes();
  if (!mapper || count == 0 || count > Mapper::MaximumNumberOfInputs)
  {
    vtkErrorMacro("NewMultiVolume: " << (mapper ? "" : "no mapper; ") << count
                                     << " volumes (1.."
                                     << int(Mapper::MaximumNumberOfInputs)
                                     << " can share one mapper).");
    return nullptr;
  }
  vtkStochasticMultiVolume* multiVolume = vtkStochasticMultiVolume::New();
  for (int index = 0; index < count; ++index)
  {
    const LoadedVolume& loaded = this->Internal->Volumes[index];
    const spt::SceneVolume& description = this->Internal->Description.Volumes[index];
    mapper->SetInputDataObject(index, loaded.Grid);
    mapper->SelectInputScalarArray(index, description.Array.c_str(),
      description.Association == 1 ? vtkDataObject::FIELD_ASSOCIATION_CELLS
                                   : vtkDataObject::FIELD_ASSOCIATION_POINTS,
      description.Component);
    vtkNew<vtkVolume> volume;
    volume->SetProperty(loaded.Property);
    if (loaded.Matrix)
    {
      volume->SetUserMatrix(loaded.Matrix);
    }
    multiVolume->SetVolume(volume, index);
  }
  multiVolume->SetMapper(mapper);
  // PointNormals is the mapper's, for every port: it changes only the shaded
  // volumes, so shaded volumes must agree on it.
  bool pointNormals = false, cellNormals = false;
  for (const spt::SceneVolume& description : this->Internal->Description.Volumes)
  {
    pointNormals = pointNormals || (description.Shade && description.PointNormals);
    cellNormals = cellNormals || (description.Shade && !description.PointNormals);
  }
  if (pointNormals && cellNormals)
  {
    vtkWarningMacro("NewMultiVolume: the shaded volumes ask for both cell and point normals; "
                    "one mapper shades every port alike: point normals.");
  }
  mapper->SetPointNormals(pointNormals);
  if (this->Internal->ClippingPlanes->GetNumberOfItems() > 0)
  {
    mapper->SetClippingPlanes(CopyPlanes(this->Internal->ClippingPlanes)); // every port's volume
  }
  return multiVolume;
}

//------------------------------------------------------------------------------
vtkVolume* vtkStochasticScene::NewMultiVolume(vtkStochasticTetrahedraMapper* mapper)
{
  return this->NewMultiVolumeOf(mapper);
}

//------------------------------------------------------------------------------
vtkVolume* vtkStochasticScene::NewMultiVolume(vtkExactTetrahedraMapper* mapper)
{
  return this->NewMultiVolumeOf(mapper);
}

//------------------------------------------------------------------------------
double vtkStochasticScene::GetSurfaceOpacity(int index)
{
  return index >= 0 && index < this->GetNumberOfSurfaces() ? this->Internal->Surfaces[index].Opacity
                                                           : 1.0;
}

//------------------------------------------------------------------------------
vtkActor* vtkStochasticScene::NewSurfaceActor(int index)
{
  if (index < 0 || index >= this->GetNumberOfSurfaces())
  {
    vtkErrorMacro("NewSurfaceActor: no surface " << index << " (the scene has "
                                                 << this->GetNumberOfSurfaces() << ").");
    return nullptr;
  }
  const LoadedSurface& surface = this->Internal->Surfaces[index];
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface.Surface);
  mapper->ScalarVisibilityOff();
  vtkActor* actor = vtkActor::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(surface.Color[0], surface.Color[1], surface.Color[2]);
  actor->GetProperty()->SetOpacity(surface.Opacity);
  actor->GetProperty()->LightingOff();
  return actor;
}

//------------------------------------------------------------------------------
void vtkStochasticScene::AddSurfaceActors(vtkRenderer* renderer, int which)
{
  for (int i = 0; i < this->GetNumberOfSurfaces(); ++i)
  {
    const bool translucent = this->GetSurfaceOpacity(i) < 1.0;
    if (which == AllSurfaces || (which == OpaqueSurfaces) != translucent)
    {
      vtkSmartPointer<vtkActor> actor = vtkSmartPointer<vtkActor>::Take(this->NewSurfaceActor(i));
      renderer->AddActor(actor);
    }
  }
}

//------------------------------------------------------------------------------
void vtkStochasticScene::AddTranslucentSurfaceActors(vtkStochasticTetrahedraMapper* mapper)
{
  for (int i = 0; mapper && i < this->GetNumberOfSurfaces(); ++i)
  {
    if (this->GetSurfaceOpacity(i) < 1.0)
    {
      mapper->AddTranslucentActor(vtkSmartPointer<vtkActor>::Take(this->NewSurfaceActor(i)));
    }
  }
}

//------------------------------------------------------------------------------
void vtkStochasticScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DataDirectory: " << (this->DataDirectory ? this->DataDirectory : "(default)")
     << "\n";
  os << indent << "Size: " << this->GetWidth() << " x " << this->GetHeight() << "\n";
  os << indent << "Volumes: " << this->GetNumberOfVolumes() << "\n";
  os << indent << "Surfaces: " << this->GetNumberOfSurfaces() << "\n";
}
