#include "sptExactScene.h"

#include "sptDisjointRayIntegral.h"
#include "sptPointNormals.h"
#include "sptTetrahedralWalk.h"

#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spt
{
namespace
{
/// M p (row-major M, or identity when null), in world coordinates.
Vec3 ToWorld(const double* matrix, const double* p)
{
  if (!matrix)
  {
    return { p[0], p[1], p[2] };
  }
  double out[4];
  for (int r = 0; r < 4; ++r)
  {
    out[r] = matrix[4 * r] * p[0] + matrix[4 * r + 1] * p[1] + matrix[4 * r + 2] * p[2] +
      matrix[4 * r + 3];
  }
  return { out[0] / out[3], out[1] / out[3], out[2] / out[3] };
}

std::vector<vtkDataSet*> Leaves(vtkDataObject* data)
{
  std::vector<vtkDataSet*> leaves;
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* leaf = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        leaves.push_back(leaf);
      }
    }
  }
  else if (auto* dataset = vtkDataSet::SafeDownCast(data))
  {
    leaves.push_back(dataset);
  }
  return leaves;
}

/// Clips a segment (scalar linear along it) to [tFrom, tTo]: false when
/// nothing is left; an end that is not clipped keeps its scalar.
bool ClipToInterval(RaySegment& segment, double tFrom, double tTo)
{
  const double tIn = std::max(segment.TFront, tFrom), tOut = std::min(segment.TBack, tTo);
  if (!(tOut > tIn))
  {
    return false;
  }
  const double length = segment.TBack - segment.TFront, ds = segment.SBack - segment.SFront;
  const double sIn = tIn > segment.TFront ? segment.SFront + ds * ((tIn - segment.TFront) / length)
                                          : segment.SFront;
  const double sOut = tOut < segment.TBack
    ? segment.SFront + ds * ((tOut - segment.TFront) / length)
    : segment.SBack;
  segment = { tIn, tOut, sIn, sOut, segment.Volume };
  return true;
}

std::string SelectionKey(const ScalarSelection& selection)
{
  return selection.ArrayName + "/" + std::to_string(selection.Association) + "/" +
    std::to_string(selection.Component);
}
}

//------------------------------------------------------------------------------
/// One leaf dataset's tetrahedra, relative to the volume's anchor, ready for
/// rays that walk them (spt::TetrahedralWalk).
struct ExactScene::Cells
{
  TetrahedralWalk Walk;
  std::vector<CellGradientField> Normals; // per walk cell, only under point normals
};

struct ExactScene::Volume
{
  // What the cells and the transfer function were built from.
  vtkDataObject* Data = nullptr;
  vtkMTimeType DataTime = 0;
  std::string Selection;
  std::vector<double> Matrix;
  bool PointNormals = false;
  vtkVolumeProperty* Property = nullptr;
  vtkMTimeType PropertyTime = 0;
  bool CellsReady = false, TransferReady = false;

  Vec3 Anchor = { 0.0, 0.0, 0.0 };
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };
  std::vector<Cells> Parts;
  TransferFunction Transfer;
  LinearTransferTable Table; // Transfer per interval between its breakpoints
  VolumeShading Shading; // read with the transfer function
  vtkIdType Skipped = 0;
};

namespace
{
/// Fills cells from mesh, every vertex through matrix and relative to anchor;
/// bounds grows by the world box of each kept cell.
void PrepareCells(const TetrahedralMesh& mesh, const double* matrix, const Vec3& anchor,
  bool pointNormals, ExactScene::Cells& cells, double bounds[6])
{
  const auto place = [&](const double* point) { return Subtract(ToWorld(matrix, point), anchor); };
  cells.Walk.Build(mesh, place, anchor, bounds);
  cells.Normals.clear();
  if (pointNormals)
  {
    std::vector<Vec3> placed(mesh.Points.size() / 3);
    for (std::size_t p = 0; p < placed.size(); ++p)
    {
      placed[p] = place(&mesh.Points[3 * p]);
    }
    std::vector<vtkIdType> tetrahedra(cells.Walk.GetNumberOfCells());
    for (std::size_t c = 0; c < tetrahedra.size(); ++c)
    {
      tetrahedra[c] = cells.Walk.SourceTetrahedron(static_cast<std::uint32_t>(c));
    }
    PrepareCellGradientFields(mesh, placed, tetrahedra, cells.Normals);
  }
}
}

//------------------------------------------------------------------------------
ExactScene::ExactScene() = default;
ExactScene::~ExactScene() = default;

//------------------------------------------------------------------------------
void ExactScene::SetNumberOfVolumes(std::size_t count)
{
  if (count != this->Volumes.size())
  {
    this->Changed = true;
  }
  this->Volumes.resize(count);
}

//------------------------------------------------------------------------------
void ExactScene::ClearVolume(std::size_t index)
{
  if (index < this->Volumes.size() && this->Volumes[index])
  {
    this->Volumes[index].reset();
    this->Changed = true;
  }
}

//------------------------------------------------------------------------------
bool ExactScene::Prepare(
  std::size_t index, const ExactVolumeSource& source, std::string& error, std::string& warning)
{
  if (index >= this->Volumes.size())
  {
    this->SetNumberOfVolumes(index + 1);
  }
  if (!this->Volumes[index])
  {
    this->Volumes[index].reset(new Volume);
  }
  Volume& volume = *this->Volumes[index];

  std::vector<double> matrix;
  if (source.Matrix)
  {
    matrix.assign(source.Matrix, source.Matrix + 16);
  }
  const std::string selection = SelectionKey(source.Selection);
  const vtkMTimeType dataTime = source.Data ? source.Data->GetMTime() : 0;
  if (!volume.CellsReady || volume.Data != source.Data || volume.DataTime != dataTime ||
    volume.Selection != selection || volume.Matrix != matrix ||
    volume.PointNormals != source.PointNormals)
  {
    this->Changed = true;
    volume.CellsReady = false;
    volume.Parts.clear();
    volume.Skipped = 0;
    volume.Data = source.Data;
    volume.DataTime = dataTime;
    volume.Selection = selection;
    volume.Matrix = matrix;
    volume.PointNormals = source.PointNormals;
    const std::vector<vtkDataSet*> leaves = Leaves(source.Data);
    if (leaves.empty())
    {
      error = "the input is neither a dataset nor a composite dataset of them";
      return false;
    }
    std::vector<TetrahedralMesh> meshes(leaves.size());
    for (std::size_t l = 0; l < leaves.size(); ++l)
    {
      if (!BuildTetrahedralMesh(leaves[l], source.Selection, meshes[l], error))
      {
        if (leaves.size() > 1)
        {
          error = "block " + std::to_string(l) + ": " + error;
        }
        return false;
      }
      volume.Skipped += meshes[l].SkippedNonFinite;
    }
    // The anchor: the centre of the world bounds of every point.
    double low[3] = { std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity() };
    double high[3] = { -low[0], -low[1], -low[2] };
    for (const TetrahedralMesh& mesh : meshes)
    {
      for (std::size_t p = 0; p < mesh.Points.size(); p += 3)
      {
        const Vec3 w = ToWorld(source.Matrix, &mesh.Points[p]);
        for (int axis = 0; axis < 3; ++axis)
        {
          low[axis] = std::min(low[axis], w[axis]);
          high[axis] = std::max(high[axis], w[axis]);
        }
      }
    }
    for (int axis = 0; axis < 3; ++axis)
    {
      volume.Anchor[axis] = std::isfinite(low[axis]) ? 0.5 * (low[axis] + high[axis]) : 0.0;
      volume.Bounds[2 * axis] = std::numeric_limits<double>::infinity();
      volume.Bounds[2 * axis + 1] = -std::numeric_limits<double>::infinity();
    }
    volume.Parts.resize(meshes.size());
    for (std::size_t l = 0; l < meshes.size(); ++l)
    {
      PrepareCells(meshes[l], source.Matrix, volume.Anchor, source.PointNormals, volume.Parts[l],
        volume.Bounds);
    }
    if (volume.Skipped > 0)
    {
      warning = std::to_string(volume.Skipped) +
        " cells touch NaN or infinite scalars and were left out";
    }
    ++this->CellBuilds;
    volume.CellsReady = true;
  }

  const vtkMTimeType propertyTime = source.Property ? source.Property->GetMTime() : 0;
  if (!volume.TransferReady || volume.Property != source.Property ||
    volume.PropertyTime != propertyTime)
  {
    this->Changed = true;
    volume.Property = source.Property;
    volume.PropertyTime = propertyTime;
    std::string transferWarning;
    volume.TransferReady = volume.Transfer.Build(source.Property, error, transferWarning);
    if (volume.TransferReady)
    {
      volume.Table.Build(volume.Transfer);
    }
    if (!transferWarning.empty())
    {
      warning += (warning.empty() ? "" : "; ") + transferWarning;
    }
    std::string shadingWarning;
    volume.TransferReady = volume.TransferReady &&
      ReadShading(source.Property, volume.Shading, error, shadingWarning);
    if (!shadingWarning.empty())
    {
      warning += (warning.empty() ? "" : "; ") + shadingWarning;
    }
    if (!volume.TransferReady)
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void ExactScene::SetClipping(const std::vector<HalfSpace>& planes)
{
  const auto same = [](const HalfSpace& a, const HalfSpace& b) {
    return a.Normal[0] == b.Normal[0] && a.Normal[1] == b.Normal[1] &&
      a.Normal[2] == b.Normal[2] && a.Offset == b.Offset;
  };
  if (planes.size() != this->Clipping.size() ||
    !std::equal(planes.begin(), planes.end(), this->Clipping.begin(), same))
  {
    this->Clipping = planes;
    this->Changed = true;
  }
}

//------------------------------------------------------------------------------
bool ExactScene::TakeChanged()
{
  const bool changed = this->Changed;
  this->Changed = false;
  return changed;
}

//------------------------------------------------------------------------------
ExactRayResult ExactScene::Integrate(const ExactRay& ray, Workspace& workspace) const
{
  return this->Integrate(ray, nullptr, workspace);
}

//------------------------------------------------------------------------------
ExactRayResult ExactScene::Integrate(
  const ExactRay& ray, const double light[3], Workspace& workspace) const
{
  ExactRayResult result;
  result.TFirst = std::numeric_limits<double>::infinity();
  std::vector<RaySegment>& segments = workspace.Segments;
  segments.clear();
  std::vector<const TransferFunction*>& transfers = workspace.Transfers;
  transfers.assign(this->Volumes.size(), nullptr);
  std::vector<const LinearTransferTable*>& tables = workspace.Tables;
  tables.assign(this->Volumes.size(), nullptr);
  workspace.Shadings.resize(this->Volumes.size());
  const Vec3 direction = { ray.Direction[0], ray.Direction[1], ray.Direction[2] };
  double inverse[3];
  for (int i = 0; i < 3; ++i)
  {
    inverse[i] = 1.0 / direction[i];
  }
  const double tEnd = ray.TEnd;
  // The part of the ray the clipping planes keep: one interval, [tFrom, tTo].
  double tFrom = 0.0, tTo = tEnd;
  const bool clipped = !this->Clipping.empty();
  if (clipped &&
    !ClipSegmentToHalfSpaces(this->Clipping.data(), static_cast<int>(this->Clipping.size()),
      ray.Origin, ray.Direction, tFrom, tTo))
  {
    return result; // nothing of any volume is kept on this ray
  }
  for (std::size_t m = 0; m < this->Volumes.size(); ++m)
  {
    const Volume* volume = this->Volumes[m].get();
    if (!volume || !volume->CellsReady || !volume->TransferReady)
    {
      continue;
    }
    transfers[m] = &volume->Transfer;
    tables[m] = &volume->Table;
    // Shaded volumes (docs/model.md section 8) under the headlight, if given.
    SegmentShading& shading = workspace.Shadings[m];
    const bool shaded = volume->Shading.Shade && light;
    if (shaded)
    {
      shading.Coefficients = volume->Shading.Coefficients;
      shading.Light = { light[0], light[1], light[2] };
    }
    const bool perCell = shaded || volume->Shading.GradientOpacity;
    const Vec3 origin = { ray.Origin[0] - volume->Anchor[0], ray.Origin[1] - volume->Anchor[1],
      ray.Origin[2] - volume->Anchor[2] };
    for (const Cells& cells : volume->Parts)
    {
      const std::size_t start = segments.size();
      cells.Walk.Trace(
        origin.data(), direction.data(), inverse, tTo, workspace.Walk,
        [&](const TetrahedralWalk::Crossing& crossing) {
          RaySegment segment = { crossing.TIn, crossing.TOut, crossing.SIn, crossing.SOut,
            static_cast<int>(m) };
          if (clipped && !ClipToInterval(segment, tFrom, tTo))
          {
            return;
          }
          if (!volume->Table.IsTransparentOn(segment.SFront, segment.SBack))
          {
            segments.push_back(segment);
            if (perCell && cells.Normals.empty())
            {
              ShadeSegmentByCell(volume->Shading, shaded ? &shading : nullptr,
                cells.Walk.ScalarGradient(crossing.Cell), segments.back());
            }
            else if (perCell)
            {
              ShadeSegmentByPoints(volume->Shading, shaded ? &shading : nullptr,
                cells.Walk.ScalarGradient(crossing.Cell), cells.Normals[crossing.Cell],
                origin.data(), direction.data(), segments.back());
            }
          }
        },
        [&]() { segments.resize(start); });
    }
  }
  // Where the first medium is (cells that hold nothing were left out).
  for (const RaySegment& segment : segments)
  {
    result.TFirst = std::min(result.TFirst, segment.TFront);
  }
  // Most of a ray crosses cells that do not overlap: the cheaper exact
  // integral; where volumes overlap, the general mixture over that stretch.
  if (!segments.empty())
  {
    result.Integral = IntegrateSegments(
      segments, tables, transfers, tEnd, this->Tolerance, workspace.Cluster);
  }
  return result;
}

//------------------------------------------------------------------------------
bool ExactScene::GetBounds(double bounds[6]) const
{
  bool any = false;
  for (const auto& volume : this->Volumes)
  {
    if (!volume || !volume->CellsReady || !(volume->Bounds[0] <= volume->Bounds[1]))
    {
      continue;
    }
    for (int axis = 0; axis < 3; ++axis)
    {
      bounds[2 * axis] = any ? std::min(bounds[2 * axis], volume->Bounds[2 * axis])
                             : volume->Bounds[2 * axis];
      bounds[2 * axis + 1] = any ? std::max(bounds[2 * axis + 1], volume->Bounds[2 * axis + 1])
                                 : volume->Bounds[2 * axis + 1];
    }
    any = true;
  }
  return any;
}

//------------------------------------------------------------------------------
vtkIdType ExactScene::GetNumberOfCells() const
{
  vtkIdType count = 0;
  for (const auto& volume : this->Volumes)
  {
    for (std::size_t p = 0; volume && p < volume->Parts.size(); ++p)
    {
      count += static_cast<vtkIdType>(volume->Parts[p].Walk.GetNumberOfCells());
    }
  }
  return count;
}

//------------------------------------------------------------------------------
vtkIdType ExactScene::GetNumberOfSkippedCells() const
{
  vtkIdType count = 0;
  for (const auto& volume : this->Volumes)
  {
    count += volume ? volume->Skipped : 0;
  }
  return count;
}

//------------------------------------------------------------------------------
std::size_t ExactScene::GetMemoryBytes() const
{
  std::size_t bytes = 0;
  for (const auto& volume : this->Volumes)
  {
    for (std::size_t p = 0; volume && p < volume->Parts.size(); ++p)
    {
      bytes += volume->Parts[p].Walk.GetMemoryBytes() +
        volume->Parts[p].Normals.capacity() * sizeof(CellGradientField);
    }
  }
  return bytes;
}
}
