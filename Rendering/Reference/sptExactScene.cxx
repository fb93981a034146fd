#include "sptExactScene.h"

#include "sptDisjointRayIntegral.h"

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
using Vec3 = std::array<double, 3>;

Vec3 Subtract(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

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

std::string SelectionKey(const ScalarSelection& selection)
{
  return selection.ArrayName + "/" + std::to_string(selection.Association) + "/" +
    std::to_string(selection.Component);
}
}

//------------------------------------------------------------------------------
/// One leaf dataset's tetrahedra, relative to the volume's anchor: four inward
/// face planes each (n, d), n.x + d >= 0 inside) and the scalar as a linear
/// function anchored at the first vertex, as the reference prepares them.
struct ExactScene::Cells
{
  std::vector<std::array<double, 16>> Planes;
  std::vector<std::array<double, 7>> Field;   // vertex 0, scalar there, gradient
  std::vector<unsigned char> CanonicalInward; // bit f: face f's canonical normal points in
  BoundingVolumeHierarchy Hierarchy;
};

struct ExactScene::Volume
{
  // What the cells and the transfer function were built from.
  vtkDataObject* Data = nullptr;
  vtkMTimeType DataTime = 0;
  std::string Selection;
  std::vector<double> Matrix;
  vtkVolumeProperty* Property = nullptr;
  vtkMTimeType PropertyTime = 0;
  bool CellsReady = false, TransferReady = false;

  Vec3 Anchor = { 0.0, 0.0, 0.0 };
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };
  std::vector<Cells> Parts;
  TransferFunction Transfer;
  vtkIdType Skipped = 0;
};

namespace
{
/// Fills cells from mesh, every vertex through matrix and relative to anchor;
/// bounds grows by the world box of each kept cell.
void PrepareCells(const TetrahedralMesh& mesh, const double* matrix, const Vec3& anchor,
  ExactScene::Cells& cells, double bounds[6])
{
  const vtkIdType count = mesh.GetNumberOfTetrahedra();
  cells.Planes.reserve(count);
  cells.Field.reserve(count);
  cells.CanonicalInward.reserve(count);
  std::vector<BoundingVolumeHierarchy::Box> boxes;
  boxes.reserve(count);
  for (vtkIdType t = 0; t < count; ++t)
  {
    Vec3 p[4];
    double s[4];
    for (int v = 0; v < 4; ++v)
    {
      const vtkIdType id = mesh.Tetrahedra[4 * t + v];
      p[v] = Subtract(ToWorld(matrix, &mesh.Points[3 * id]), anchor);
      s[v] = mesh.CellScalars ? mesh.Scalars[t] : mesh.Scalars[id];
    }
    const Vec3 e1 = Subtract(p[1], p[0]), e2 = Subtract(p[2], p[0]), e3 = Subtract(p[3], p[0]);
    if (!TetrahedronHasVolume(e1.data(), e2.data(), e3.data()))
    {
      continue; // repeated or coplanar nodes hold no medium
    }
    const double det = Dot(e1, Cross(e2, e3));
    // Planes from the vertices in global-id order: the two cells sharing a
    // face get bitwise opposite planes, so a ray lying in the face belongs to
    // exactly one of them (the reference's rule, see its PrepareVolume).
    std::array<double, 16> planes;
    unsigned char canonicalInward = 0;
    static const int faces[4][4] = { { 1, 2, 3, 0 }, { 0, 3, 2, 1 }, { 0, 1, 3, 2 },
      { 0, 2, 1, 3 } };
    bool flat = false;
    for (int f = 0; f < 4; ++f)
    {
      int v[3] = { faces[f][0], faces[f][1], faces[f][2] };
      std::sort(v, v + 3,
        [&](int x, int y) { return mesh.Tetrahedra[4 * t + x] < mesh.Tetrahedra[4 * t + y]; });
      const Vec3& a = p[v[0]];
      Vec3 n = Cross(Subtract(p[v[1]], a), Subtract(p[v[2]], a));
      double d = -Dot(n, a);
      const double opposite = Dot(n, p[faces[f][3]]) + d;
      flat |= opposite == 0.0;
      if (opposite < 0.0)
      {
        n = { -n[0], -n[1], -n[2] };
        d = -d;
      }
      else
      {
        canonicalInward |= static_cast<unsigned char>(1u << f);
      }
      std::copy(n.begin(), n.end(), planes.begin() + 4 * f);
      planes[4 * f + 3] = d;
    }
    if (flat)
    {
      continue;
    }
    const Vec3 c23 = Cross(e2, e3), c31 = Cross(e3, e1), c12 = Cross(e1, e2);
    std::array<double, 7> field = { p[0][0], p[0][1], p[0][2], s[0], 0.0, 0.0, 0.0 };
    for (int i = 0; i < 3; ++i)
    {
      field[4 + i] =
        ((s[1] - s[0]) * c23[i] + (s[2] - s[0]) * c31[i] + (s[3] - s[0]) * c12[i]) / det;
    }
    BoundingVolumeHierarchy::Box box;
    for (int axis = 0; axis < 3; ++axis)
    {
      box[2 * axis] = std::min({ p[0][axis], p[1][axis], p[2][axis], p[3][axis] });
      box[2 * axis + 1] = std::max({ p[0][axis], p[1][axis], p[2][axis], p[3][axis] });
      bounds[2 * axis] = std::min(bounds[2 * axis], box[2 * axis] + anchor[axis]);
      bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], box[2 * axis + 1] + anchor[axis]);
    }
    cells.Planes.push_back(planes);
    cells.CanonicalInward.push_back(canonicalInward);
    cells.Field.push_back(field);
    boxes.push_back(box);
  }
  cells.Hierarchy.Build(boxes);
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
    volume.Selection != selection || volume.Matrix != matrix)
  {
    this->Changed = true;
    volume.CellsReady = false;
    volume.Parts.clear();
    volume.Skipped = 0;
    volume.Data = source.Data;
    volume.DataTime = dataTime;
    volume.Selection = selection;
    volume.Matrix = matrix;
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
      PrepareCells(meshes[l], source.Matrix, volume.Anchor, volume.Parts[l], volume.Bounds);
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
    if (!transferWarning.empty())
    {
      warning += (warning.empty() ? "" : "; ") + transferWarning;
    }
    if (!volume.TransferReady)
    {
      return false;
    }
  }
  return true;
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
  ExactRayResult result;
  result.TFirst = std::numeric_limits<double>::infinity();
  std::vector<RaySegment>& segments = workspace.Segments;
  segments.clear();
  std::vector<const TransferFunction*>& transfers = workspace.Transfers;
  transfers.assign(this->Volumes.size(), nullptr);
  const Vec3 direction = { ray.Direction[0], ray.Direction[1], ray.Direction[2] };
  double inverse[3];
  for (int i = 0; i < 3; ++i)
  {
    inverse[i] = 1.0 / direction[i];
  }
  const double tEnd = ray.TEnd;
  for (std::size_t m = 0; m < this->Volumes.size(); ++m)
  {
    const Volume* volume = this->Volumes[m].get();
    if (!volume || !volume->CellsReady || !volume->TransferReady)
    {
      continue;
    }
    transfers[m] = &volume->Transfer;
    const Vec3 origin = { ray.Origin[0] - volume->Anchor[0], ray.Origin[1] - volume->Anchor[1],
      ray.Origin[2] - volume->Anchor[2] };
    for (const Cells& cells : volume->Parts)
    {
      cells.Hierarchy.Traverse(origin.data(), inverse, 0.0, tEnd, [&](std::uint32_t t) {
        const std::array<double, 16>& planes = cells.Planes[t];
        double tIn = 0.0, tOut = tEnd;
        for (int f = 0; f < 4 && tIn < tOut; ++f)
        {
          const double* plane = &planes[4 * f];
          const double inside =
            plane[0] * origin[0] + plane[1] * origin[1] + plane[2] * origin[2] + plane[3];
          const double rate =
            plane[0] * direction[0] + plane[1] * direction[1] + plane[2] * direction[2];
          if (rate > 0.0)
          {
            tIn = std::max(tIn, -inside / rate);
          }
          else if (rate < 0.0)
          {
            tOut = std::min(tOut, -inside / rate);
          }
          else if (inside < 0.0 || (inside == 0.0 && !(cells.CanonicalInward[t] & (1u << f))))
          {
            tOut = -1.0; // parallel outside, or in the face but not ours
          }
        }
        if (!(tOut > tIn))
        {
          return;
        }
        const std::array<double, 7>& field = cells.Field[t];
        auto scalarAt = [&](double tRay) {
          double s = field[3];
          for (int i = 0; i < 3; ++i)
          {
            s += field[4 + i] * (origin[i] + tRay * direction[i] - field[i]);
          }
          return s;
        };
        const double sIn = scalarAt(tIn), sOut = scalarAt(tOut);
        if (volume->Transfer.IsTransparentOn(sIn, sOut))
        {
          return; // holds nothing; also keeps TFirst at the first medium
        }
        result.TFirst = std::min(result.TFirst, tIn);
        segments.push_back({ tIn, tOut, sIn, sOut, static_cast<int>(m) });
      });
    }
  }
  // Most rays cross cells that do not overlap: the cheaper exact integral;
  // where volumes overlap, the general mixture.
  if (!segments.empty() &&
    !IntegrateDisjointSegments(segments, transfers, tEnd, this->Tolerance, result.Integral))
  {
    result.Integral = IntegrateRay(segments, transfers, 0.0, tEnd, this->Tolerance);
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
      count += static_cast<vtkIdType>(volume->Parts[p].Planes.size());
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
      const Cells& cells = volume->Parts[p];
      bytes += cells.Planes.capacity() * sizeof(cells.Planes[0]) +
        cells.Field.capacity() * sizeof(cells.Field[0]) + cells.CanonicalInward.capacity() +
        cells.Hierarchy.GetMemoryBytes();
    }
  }
  return bytes;
}
}
