#include "sptTetrahedraSubdivision.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <array>
#include <unordered_map>

namespace spt
{
namespace
{
/// Six times the signed volume of the tetrahedron (a, b, c, d).
double SignedVolume6(vtkPoints* points, vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType d)
{
  double pa[3], pb[3], pc[3], pd[3];
  points->GetPoint(a, pa);
  points->GetPoint(b, pb);
  points->GetPoint(c, pc);
  points->GetPoint(d, pd);
  const double u[3] = { pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2] };
  const double v[3] = { pc[0] - pa[0], pc[1] - pa[1], pc[2] - pa[2] };
  const double w[3] = { pd[0] - pa[0], pd[1] - pa[1], pd[2] - pa[2] };
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
    u[2] * (v[0] * w[1] - v[1] * w[0]);
}

/// The midpoint of each edge, made once and shared by every cell around it.
class EdgeMidpoints
{
public:
  EdgeMidpoints(vtkUnstructuredGrid* in, vtkPoints* points, vtkPointData* data)
    : InPoints(in->GetPoints())
    , InData(in->GetPointData())
    , Points(points)
    , Data(data)
  {
  }

  vtkIdType Get(vtkIdType a, vtkIdType b)
  {
    if (a > b)
    {
      std::swap(a, b);
    }
    const unsigned long long key =
      (static_cast<unsigned long long>(a) << 32) | static_cast<unsigned long long>(b);
    const auto found = this->Ids.find(key);
    if (found != this->Ids.end())
    {
      return found->second;
    }
    double pa[3], pb[3];
    this->InPoints->GetPoint(a, pa);
    this->InPoints->GetPoint(b, pb);
    const vtkIdType id =
      this->Points->InsertNextPoint(0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), 0.5 * (pa[2] + pb[2]));
    // Every point array averaged on the edge: exact for a linear field.
    this->Data->InterpolateEdge(this->InData, id, a, b, 0.5);
    this->Ids.emplace(key, id);
    return id;
  }

private:
  vtkPoints* InPoints;
  vtkPointData* InData;
  vtkPoints* Points;
  vtkPointData* Data;
  std::unordered_map<unsigned long long, vtkIdType> Ids;
};
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkUnstructuredGrid> SubdivideTetrahedra(vtkUnstructuredGrid* grid, std::string& error)
{
  if (!grid || !grid->GetPoints())
  {
    error = "subdivide: no grid";
    return nullptr;
  }
  const vtkIdType cells = grid->GetNumberOfCells();
  for (vtkIdType c = 0; c < cells; ++c)
  {
    if (grid->GetCellType(c) != VTK_TETRA)
    {
      error = "subdivide: cell " + std::to_string(c) + " is not a tetrahedron";
      return nullptr;
    }
  }
  // Edge keys pack two point ids into 64 bits.
  if (grid->GetNumberOfPoints() >= (vtkIdType(1) << 32))
  {
    error = "subdivide: too many points";
    return nullptr;
  }

  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(grid->GetPoints()->GetDataType());
  points->DeepCopy(grid->GetPoints()); // the corners keep their ids
  vtkPointData* outPoints = out->GetPointData();
  outPoints->InterpolateAllocate(grid->GetPointData(), 2 * grid->GetNumberOfPoints());
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    outPoints->CopyData(grid->GetPointData(), p, p);
  }
  vtkCellData* outCells = out->GetCellData();
  outCells->CopyAllocate(grid->GetCellData(), 8 * cells);
  out->Allocate(8 * cells);

  EdgeMidpoints midpoints(grid, points, outPoints);
  for (vtkIdType c = 0; c < cells; ++c)
  {
    vtkIdType count;
    const vtkIdType* v;
    grid->GetCellPoints(c, count, v);
    const vtkIdType m01 = midpoints.Get(v[0], v[1]), m02 = midpoints.Get(v[0], v[2]),
                    m03 = midpoints.Get(v[0], v[3]), m12 = midpoints.Get(v[1], v[2]),
                    m13 = midpoints.Get(v[1], v[3]), m23 = midpoints.Get(v[2], v[3]);
    // Four corners, then the octahedron around its diagonal m02-m13, whose
    // ring is m01, m03, m23, m12 (consecutive pairs share a corner).
    std::array<std::array<vtkIdType, 4>, 8> children = { { { v[0], m01, m02, m03 },
      { m01, v[1], m12, m13 }, { m02, m12, v[2], m23 }, { m03, m13, m23, v[3] },
      { m02, m13, m01, m03 }, { m02, m13, m03, m23 }, { m02, m13, m23, m12 },
      { m02, m13, m12, m01 } } };
    const bool positive = SignedVolume6(points, v[0], v[1], v[2], v[3]) >= 0.0;
    for (auto& child : children)
    {
      if ((SignedVolume6(points, child[0], child[1], child[2], child[3]) >= 0.0) != positive)
      {
        std::swap(child[2], child[3]);
      }
      const vtkIdType id = out->InsertNextCell(VTK_TETRA, 4, child.data());
      outCells->CopyData(grid->GetCellData(), c, id);
    }
  }
  out->SetPoints(points);
  outPoints->Squeeze();
  return out;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkUnstructuredGrid> AsTetrahedra(vtkUnstructuredGrid* grid)
{
  bool tetrahedra = true;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells() && tetrahedra; ++c)
  {
    tetrahedra = grid->GetCellType(c) == VTK_TETRA;
  }
  if (tetrahedra)
  {
    return grid;
  }
  vtkNew<vtkDataSetTriangleFilter> split;
  split->SetInputData(grid);
  split->TetrahedraOnlyOn();
  split->Update();
  return vtkUnstructuredGrid::SafeDownCast(split->GetOutput());
}

//------------------------------------------------------------------------------
std::vector<vtkSmartPointer<vtkUnstructuredGrid>> InterleaveCells(vtkUnstructuredGrid* grid, int n)
{
  std::vector<vtkSmartPointer<vtkUnstructuredGrid>> parts;
  for (int part = 0; part < n; ++part)
  {
    auto piece = vtkSmartPointer<vtkUnstructuredGrid>::New();
    piece->SetPoints(grid->GetPoints());
    piece->GetPointData()->ShallowCopy(grid->GetPointData());
    piece->GetCellData()->CopyAllocate(grid->GetCellData());
    piece->Allocate(grid->GetNumberOfCells() / n + 1);
    for (vtkIdType c = part; c < grid->GetNumberOfCells(); c += n)
    {
      vtkIdType count;
      const vtkIdType* ids;
      grid->GetCellPoints(c, count, ids);
      const vtkIdType added = piece->InsertNextCell(grid->GetCellType(c), count, ids);
      piece->GetCellData()->CopyData(grid->GetCellData(), c, added);
    }
    parts.push_back(piece);
  }
  return parts;
}
}
