#include "vtkStochasticReferenceRenderer.h"

#include "sptBoundingVolumeHierarchy.h"
#include "sptClipping.h"
#include "sptPointNormals.h"
#include "sptRayIntegral.h"
#include "sptReferenceSurfaces.h"
#include "sptSurfaceCrossings.h"
#include "sptTetrahedronCells.h"
#include "sptTetrahedralMesh.h"
#include "sptTransferFunction.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkCamera.h"
#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSet.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkMapper.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkStochasticReferenceRenderer);

namespace
{
using spt::Cross;
using spt::Dot;
using spt::Subtract;
using spt::Vec3;
using spt::PreparedSurfaces;
using spt::SurfaceInput;
using spt::ToEyeCentered;

struct VolumeInput
{
  vtkSmartPointer<vtkDataSet> Grid;
  spt::ScalarSelection Selection;
  vtkSmartPointer<vtkVolumeProperty> Property;
  vtkSmartPointer<vtkMatrix4x4> Matrix;
  vtkSmartPointer<vtkPlaneCollection> ClippingPlanes; // world coordinates
  bool PointNormals = false;                          // shade with point normals
};

/// A volume ready for rays: its tetrahedra (spt::PrepareTetrahedronCells)
/// and a hierarchy over their boxes.
struct PreparedVolume
{
  spt::TransferFunction Transfer;
  spt::VolumeShading Shading; // Shade and gradient opacity (sptShading.h)
  spt::SegmentShading Lit;    // its coefficients under the headlight
  std::vector<spt::PreparedTetrahedron> Cells;
  std::vector<spt::CellGradientField> Normals; // per cell, only under point normals
  spt::BoundingVolumeHierarchy Hierarchy;
  std::vector<spt::HalfSpace> Clip; // relative to the camera
};

bool PrepareVolume(const VolumeInput& input, const Vec3& origin, PreparedVolume& prepared,
  vtkIdType& skipped, std::string& error)
{
  std::string warning;
  if (!spt::HalfSpacesFromPlanes(input.ClippingPlanes, prepared.Clip, error))
  {
    return false;
  }
  for (spt::HalfSpace& plane : prepared.Clip)
  {
    plane = spt::TranslateHalfSpace(plane, origin.data());
  }
  if (!prepared.Transfer.Build(input.Property, error, warning) ||
    !spt::ReadShading(input.Property, prepared.Shading, error, warning))
  {
    return false;
  }
  prepared.Lit.Coefficients = prepared.Shading.Coefficients;
  spt::TetrahedralMesh mesh;
  if (!spt::BuildTetrahedralMesh(input.Grid, input.Selection, mesh, error))
  {
    return false;
  }
  skipped += mesh.SkippedNonFinite;
  std::vector<vtkIdType> source;
  std::vector<spt::BoundingVolumeHierarchy::Box> boxes;
  const auto place = [&](const double* point) {
    return ToEyeCentered(input.Matrix, point, origin);
  };
  spt::PrepareTetrahedronCells(mesh, place, prepared.Cells, source, boxes);
  prepared.Normals.clear();
  if (input.PointNormals && prepared.Shading.Shade)
  {
    std::vector<spt::Vec3> placed(mesh.Points.size() / 3);
    for (std::size_t p = 0; p < placed.size(); ++p)
    {
      placed[p] = place(&mesh.Points[3 * p]);
    }
    spt::PrepareCellGradientFields(mesh, placed, source, prepared.Normals);
  }
  prepared.Hierarchy.Build(boxes);
  return true;
}

}

//------------------------------------------------------------------------------
struct vtkStochasticReferenceRenderer::Internals
{
  std::vector<VolumeInput> Volumes;
  std::vector<SurfaceInput> Surfaces;
  vtkSmartPointer<vtkCamera> Camera;
};

//------------------------------------------------------------------------------
vtkStochasticReferenceRenderer::vtkStochasticReferenceRenderer()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkStochasticReferenceRenderer::~vtkStochasticReferenceRenderer() = default;

//------------------------------------------------------------------------------
int vtkStochasticReferenceRenderer::AddVolume(vtkDataSet* grid, const char* arrayName,
  int association, int component, vtkVolumeProperty* property, vtkMatrix4x4* matrix)
{
  VolumeInput input;
  input.Grid = grid;
  input.Selection.ArrayName = arrayName ? arrayName : "";
  input.Selection.Association =
    association == CellData ? spt::ScalarSelection::CellData : spt::ScalarSelection::PointData;
  input.Selection.Component = component;
  input.Property = property;
  if (matrix)
  {
    input.Matrix = vtkSmartPointer<vtkMatrix4x4>::New();
    input.Matrix->DeepCopy(matrix);
  }
  this->Internal->Volumes.push_back(input);
  this->Modified();
  return static_cast<int>(this->Internal->Volumes.size()) - 1;
}

//------------------------------------------------------------------------------
int vtkStochasticReferenceRenderer::AddVolume(vtkVolume* volume)
{
  vtkAbstractVolumeMapper* mapper = volume ? vtkAbstractVolumeMapper::SafeDownCast(volume->GetMapper()) : nullptr;
  if (!mapper || !mapper->GetDataSetInput())
  {
    vtkErrorMacro("AddVolume: the volume has no mapper with an input dataset.");
    return -1;
  }
  const int mode = mapper->GetScalarMode();
  const bool cells =
    mode == VTK_SCALAR_MODE_USE_CELL_DATA || mode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA;
  const bool byName =
    mode == VTK_SCALAR_MODE_USE_POINT_FIELD_DATA || mode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA;
  const int index = this->AddVolume(mapper->GetDataSetInput(),
    byName ? mapper->GetArrayName() : nullptr, cells ? CellData : PointData, -1,
    volume->GetProperty(), volume->GetMatrix());
  this->SetVolumeClippingPlanes(index, mapper->GetClippingPlanes());
  return index;
}

//------------------------------------------------------------------------------
void vtkStochasticReferenceRenderer::SetVolumeClippingPlanes(int index, vtkPlaneCollection* planes)
{
  if (index < 0 || index >= this->GetNumberOfVolumes())
  {
    vtkErrorMacro("SetVolumeClippingPlanes: no volume " << index << ".");
    return;
  }
  this->Internal->Volumes[index].ClippingPlanes = planes;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkStochasticReferenceRenderer::SetVolumePointNormals(int index, bool pointNormals)
{
  if (index < 0 || index >= this->GetNumberOfVolumes())
  {
    vtkErrorMacro("SetVolumePointNormals: no volume " << index << ".");
    return;
  }
  this->Internal->Volumes[index].PointNormals = pointNormals;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkStochasticReferenceRenderer::RemoveAllVolumes()
{
  this->Internal->Volumes.clear();
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkStochasticReferenceRenderer::GetNumberOfVolumes()
{
  return static_cast<int>(this->Internal->Volumes.size());
}

//------------------------------------------------------------------------------
void vtkStochasticReferenceRenderer::AddSurface(
  vtkPolyData* surface, double red, double green, double blue, vtkMatrix4x4* matrix)
{
  this->AddSurface(surface, red, green, blue, 1.0, matrix);
}

//------------------------------------------------------------------------------
void vtkStochasticReferenceRenderer::AddSurface(vtkPolyData* surface, double red, double green,
  double blue, double opacity, vtkMatrix4x4* matrix)
{
  if (!surface)
  {
    vtkErrorMacro("AddSurface: the surface is null.");
    return;
  }
  if (!(opacity >= 0.0 && opacity <= 1.0))
  {
    vtkErrorMacro("AddSurface: opacity must lie in [0, 1], got " << opacity
                                                                 << "; the surface is not added.");
    return;
  }
  SurfaceInput input;
  input.Surface = surface;
  input.Color = { red, green, blue };
  input.Opacity = opacity;
  if (matrix)
  {
    input.Matrix = vtkSmartPointer<vtkMatrix4x4>::New();
    input.Matrix->DeepCopy(matrix);
  }
  this->Internal->Surfaces.push_back(input);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkStochasticReferenceRenderer::AddSurface(vtkActor* actor)
{
  vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
  vtkPolyData* surface = mapper ? vtkPolyData::SafeDownCast(mapper->GetInput()) : nullptr;
  if (!surface)
  {
    vtkErrorMacro("AddSurface: the actor has no mapper with a vtkPolyData input.");
    return;
  }
  mapper->Update();
  vtkProperty* property = actor->GetProperty();
  double color[3];
  property->GetColor(color);
  this->AddSurface(surface, color[0], color[1], color[2], property->GetOpacity(),
    actor->GetMatrix());
  if (this->Internal->Surfaces.empty() || this->Internal->Surfaces.back().Surface != surface)
  {
    return; // refused above
  }
  // Scalars through the mapper's lookup table, times the property's opacity,
  // as vtkMapper colours them.
  int cellFlag = 0;
  vtkUnsignedCharArray* colors = mapper->MapScalars(surface, property->GetOpacity(), cellFlag);
  if (colors)
  {
    SurfaceInput& input = this->Internal->Surfaces.back();
    input.Colors = colors;
    input.CellColors = cellFlag == 1;
  }
}

//------------------------------------------------------------------------------
void vtkStochasticReferenceRenderer::RemoveAllSurfaces()
{
  this->Internal->Surfaces.clear();
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkStochasticReferenceRenderer::GetNumberOfSurfaces()
{
  return static_cast<int>(this->Internal->Surfaces.size());
}

//------------------------------------------------------------------------------
void vtkStochasticReferenceRenderer::SetCamera(vtkCamera* camera)
{
  if (this->Internal->Camera != camera)
  {
    this->Internal->Camera = camera;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkCamera* vtkStochasticReferenceRenderer::GetCamera()
{
  return this->Internal->Camera;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkStochasticReferenceRenderer::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Internal->Camera)
  {
    time = std::max(time, this->Internal->Camera->GetMTime());
  }
  for (const VolumeInput& volume : this->Internal->Volumes)
  {
    time = std::max({ time, volume.Grid ? volume.Grid->GetMTime() : 0,
      volume.Property ? volume.Property->GetMTime() : 0,
      volume.ClippingPlanes ? volume.ClippingPlanes->GetMTime() : 0 });
    for (int i = 0; volume.ClippingPlanes && i < volume.ClippingPlanes->GetNumberOfItems(); ++i)
    {
      vtkPlane* plane = volume.ClippingPlanes->GetItem(i);
      time = std::max(time, plane ? plane->GetMTime() : 0);
    }
  }
  return time;
}

//------------------------------------------------------------------------------
int vtkStochasticReferenceRenderer::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkStochasticReferenceRenderer::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Size[0] - 1, 0, this->Size[1] - 1, 0, 0 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_FLOAT, 4);
  return 1;
}

//------------------------------------------------------------------------------
int vtkStochasticReferenceRenderer::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  const int width = this->Size[0], height = this->Size[1];
  if (width <= 0 || height <= 0)
  {
    vtkErrorMacro("Size must be positive, got " << width << " x " << height << ".");
    return 0;
  }
  vtkCamera* camera = this->Internal->Camera;
  if (!camera)
  {
    vtkErrorMacro("No camera: call SetCamera() before rendering.");
    return 0;
  }

  // Everything is placed relative to the camera position.
  Vec3 origin;
  camera->GetPosition(origin.data());
  this->NumberOfSkippedCells = 0;
  std::vector<PreparedVolume> volumes(this->Internal->Volumes.size());
  std::vector<const spt::TransferFunction*> transfers;
  for (std::size_t m = 0; m < volumes.size(); ++m)
  {
    std::string error;
    if (!PrepareVolume(this->Internal->Volumes[m], origin, volumes[m], this->NumberOfSkippedCells, error))
    {
      vtkErrorMacro("Volume " << m << ": " << error << ".");
      return 0;
    }
    transfers.push_back(&volumes[m].Transfer);
    spt::HeadlightDirection(origin.data(), camera->GetFocalPoint(), volumes[m].Lit.Light.data());
  }
  if (this->NumberOfSkippedCells > 0)
  {
    vtkWarningMacro(<< this->NumberOfSkippedCells
                    << " cells touch NaN or infinite scalars and were left out.");
  }
  PreparedSurfaces surfaces;
  PrepareSurfaces(this->Internal->Surfaces, origin, surfaces);

  // Pixel centre -> ray from the near plane to the far plane (VTK's camera).
  vtkNew<vtkMatrix4x4> unproject;
  unproject->DeepCopy(
    camera->GetCompositeProjectionTransformMatrix(double(width) / height, -1.0, 1.0));
  unproject->Invert();

  output->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  output->SetOrigin(0.0, 0.0, 0.0);
  output->SetSpacing(1.0, 1.0, 1.0);
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(vtkIdType(width) * height);
  float* pixels = rgba->GetPointer(0);

  const double tolerance = this->Tolerance;
  const Vec3 background = { this->Background[0], this->Background[1], this->Background[2] };
  auto renderRows = [&](vtkIdType rowBegin, vtkIdType rowEnd) {
    std::vector<spt::RaySegment> segments;
    std::vector<spt::SurfaceCrossing> crossings;
    for (vtkIdType row = rowBegin; row < rowEnd; ++row)
    {
      for (int column = 0; column < width; ++column)
      {
        const double ndc[2] = { 2.0 * (column + 0.5) / width - 1.0,
          2.0 * (row + 0.5) / height - 1.0 };
        double nearPoint[4] = { ndc[0], ndc[1], -1.0, 1.0 }, farPoint[4] = { ndc[0], ndc[1], 1.0, 1.0 };
        unproject->MultiplyPoint(nearPoint, nearPoint);
        unproject->MultiplyPoint(farPoint, farPoint);
        Vec3 rayOrigin, direction;
        for (int i = 0; i < 3; ++i)
        {
          rayOrigin[i] = nearPoint[i] / nearPoint[3] - origin[i];
          direction[i] = farPoint[i] / farPoint[3] - origin[i] - rayOrigin[i];
        }
        const double rayLength = std::sqrt(Dot(direction, direction));
        double inverse[3];
        for (int i = 0; i < 3; ++i)
        {
          direction[i] /= rayLength;
          inverse[i] = 1.0 / direction[i];
        }

        double tEnd = rayLength;
        Vec3 behind = background;
        crossings.clear();
        surfaces.Hierarchy.Traverse(rayOrigin.data(), inverse, 0.0, rayLength, [&](std::uint32_t t) {
          double u = 0.0, v = 0.0;
          const double hit =
            spt::IntersectTriangle(surfaces.Triangles[t], rayOrigin, direction, &u, &v);
          if (!(hit >= 0.0 && hit < tEnd))
          {
            return;
          }
          // The colour and opacity there, interpolated as the rasterizer does.
          const auto& vertex = surfaces.Colors[t];
          PreparedSurfaces::RGBA rgba;
          for (int c = 0; c < 4; ++c)
          {
            rgba[c] = (1.0 - u - v) * vertex[0][c] + u * vertex[1][c] + v * vertex[2][c];
          }
          if (surfaces.Opaque[t])
          {
            tEnd = hit;
            behind = { rgba[0], rgba[1], rgba[2] };
          }
          else
          {
            crossings.push_back({ hit, rgba[3], { rgba[0], rgba[1], rgba[2] }, surfaces.Surface[t] });
          }
        });

        segments.clear();
        for (std::size_t m = 0; m < volumes.size(); ++m)
        {
          const PreparedVolume& volume = volumes[m];
          // The part of the ray the volume's clipping planes keep (one interval).
          double tFrom = 0.0, tTo = tEnd;
          if (!spt::ClipSegmentToHalfSpaces(volume.Clip.data(), static_cast<int>(volume.Clip.size()),
                rayOrigin.data(), direction.data(), tFrom, tTo))
          {
            continue;
          }
          volume.Hierarchy.Traverse(rayOrigin.data(), inverse, tFrom, tTo, [&](std::uint32_t t) {
            const spt::PreparedTetrahedron& cell = volume.Cells[t];
            spt::CellCrossing crossing;
            if (spt::ClipRayToTetrahedron(
                  cell, rayOrigin.data(), direction.data(), tFrom, tTo, crossing))
            {
              segments.push_back({ crossing.TIn, crossing.TOut,
                spt::ScalarAlongRay(cell, rayOrigin.data(), direction.data(), crossing.TIn),
                spt::ScalarAlongRay(cell, rayOrigin.data(), direction.data(), crossing.TOut),
                static_cast<int>(m) });
              if (volume.Normals.empty())
              {
                spt::ShadeSegmentByCell(volume.Shading,
                  volume.Shading.Shade ? &volume.Lit : nullptr, &cell.Field[4], segments.back());
              }
              else
              {
                spt::ShadeSegmentByPoints(volume.Shading, &volume.Lit, &cell.Field[4],
                  volume.Normals[t], rayOrigin.data(), direction.data(), segments.back());
              }
            }
          });
        }

        spt::RayIntegral ray;
        if (crossings.empty())
        {
          ray = spt::IntegrateRay(segments, transfers, 0.0, tEnd, tolerance);
        }
        else
        {
          // Translucent surfaces in front of the opaque end, each crossed once.
          spt::MergeSurfaceCrossings(crossings, 1e-9 * rayLength);
          ray = spt::IntegrateRayWithSurfaces(segments, crossings, transfers, 0.0, tEnd, tolerance);
        }
        float* pixel = pixels + 4 * (vtkIdType(row) * width + column);
        for (int c = 0; c < 3; ++c)
        {
          pixel[c] = static_cast<float>(ray.Color[c] + ray.Transmittance * behind[c]);
        }
        pixel[3] = static_cast<float>(1.0 - ray.Transmittance);
      }
    }
  };

  // Rows in blocks: the threads share a block, progress is reported between.
  const int block = std::max(1, height / 50);
  for (int row = 0; row < height && !this->AbortExecute; row += block)
  {
    vtkSMPTools::For(row, std::min(height, row + block), renderRows);
    this->UpdateProgress(double(std::min(height, row + block)) / height);
  }
  output->GetPointData()->SetScalars(rgba);
  return 1;
}

//------------------------------------------------------------------------------
void vtkStochasticReferenceRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "Background: " << this->Background[0] << ", " << this->Background[1] << ", "
     << this->Background[2] << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "Volumes: " << this->Internal->Volumes.size() << "\n";
  os << indent << "Surfaces: " << this->Internal->Surfaces.size() << "\n";
  os << indent << "Camera: " << this->Internal->Camera.GetPointer() << "\n";
  os << indent << "NumberOfSkippedCells: " << this->NumberOfSkippedCells << "\n";
}
