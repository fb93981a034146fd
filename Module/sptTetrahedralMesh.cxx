#include "sptTetrahedralMesh.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace spt
{
namespace
{
bool IsLinearVolumeCell(int type)
{
  return type == VTK_TETRA || type == VTK_HEXAHEDRON || type == VTK_WEDGE ||
    type == VTK_PYRAMID || type == VTK_VOXEL;
}

std::string ListArrays(vtkDataSet* grid)
{
  std::ostringstream names;
  auto list = [&names](vtkFieldData* data, const char* where) {
    for (int i = 0; i < data->GetNumberOfArrays(); ++i)
    {
      const char* name = data->GetArrayName(i);
      names << " '" << (name ? name : "") << "' (" << where << ")";
    }
  };
  list(grid->GetPointData(), "point");
  list(grid->GetCellData(), "cell");
  const std::string all = names.str();
  return all.empty() ? " none" : all;
}

double ScalarOf(vtkDataArray* array, vtkIdType tuple, int component)
{
  const int components = array->GetNumberOfComponents();
  if (components == 1)
  {
    return array->GetComponent(tuple, 0);
  }
  if (component >= 0)
  {
    return array->GetComponent(tuple, component);
  }
  double sum = 0.0;
  for (int c = 0; c < components; ++c)
  {
    const double v = array->GetComponent(tuple, c);
    sum += v * v;
  }
  return std::sqrt(sum);
}
}

//------------------------------------------------------------------------------
bool BuildTetrahedralMesh(
  vtkDataSet* grid, const ScalarSelection& selection, TetrahedralMesh& mesh, std::string& error)
{
  mesh = TetrahedralMesh();
  if (!grid)
  {
    error = "no input grid";
    return false;
  }
  if (grid->GetNumberOfCells() == 0)
  {
    error = "the grid has no cells";
    return false;
  }
  vtkFieldData* data = selection.Association == ScalarSelection::CellData
    ? static_cast<vtkFieldData*>(grid->GetCellData())
    : static_cast<vtkFieldData*>(grid->GetPointData());
  const char* where = selection.Association == ScalarSelection::CellData ? "cell" : "point";
  vtkDataArray* array = nullptr;
  if (selection.ArrayName.empty())
  {
    array = selection.Association == ScalarSelection::CellData
      ? grid->GetCellData()->GetScalars()
      : grid->GetPointData()->GetScalars();
  }
  else
  {
    array = data->GetArray(selection.ArrayName.c_str());
  }
  if (!array && !selection.ArrayName.empty() && data->GetAbstractArray(selection.ArrayName.c_str()))
  {
    error = "the " + std::string(where) + " array '" + selection.ArrayName +
      "' is not numeric (" + data->GetAbstractArray(selection.ArrayName.c_str())->GetClassName() +
      ")";
    return false;
  }
  if (!array)
  {
    std::ostringstream message;
    message << "no " << where << " array named '" << selection.ArrayName
            << "'; the grid has:" << ListArrays(grid);
    error = message.str();
    return false;
  }
  if (array->GetNumberOfComponents() > 1 && selection.Component >= array->GetNumberOfComponents())
  {
    std::ostringstream message;
    message << "component " << selection.Component << " requested of '" << selection.ArrayName
            << "', which has " << array->GetNumberOfComponents() << " components";
    error = message.str();
    return false;
  }

  // Name every unsupported cell type once, and split the linear ones.
  std::set<int> unsupported;
  bool allTetrahedra = true;
  for (vtkIdType cell = 0; cell < grid->GetNumberOfCells(); ++cell)
  {
    const int type = grid->GetCellType(cell);
    allTetrahedra &= type == VTK_TETRA;
    if (!IsLinearVolumeCell(type))
    {
      unsupported.insert(type);
    }
  }
  if (!unsupported.empty())
  {
    std::ostringstream message;
    message << "unsupported cell type(s):";
    for (int type : unsupported)
    {
      const char* name = vtkCellTypes::GetClassNameFromTypeId(type);
      message << " " << (name ? name : "unknown") << " (" << type << ")";
    }
    message << "; only linear 3-D cells (tetrahedron, hexahedron, wedge, pyramid, voxel) "
               "can be volume rendered";
    error = message.str();
    return false;
  }

  vtkSmartPointer<vtkDataSet> tetrahedra = grid;
  if (!allTetrahedra)
  {
    vtkNew<vtkDataSetTriangleFilter> splitter;
    splitter->TetrahedraOnlyOn();
    splitter->SetInputData(grid);
    splitter->Update();
    tetrahedra = splitter->GetOutput();
    // The filter carries the arrays over; look the array up again there.
    vtkFieldData* splitData = selection.Association == ScalarSelection::CellData
      ? static_cast<vtkFieldData*>(tetrahedra->GetCellData())
      : static_cast<vtkFieldData*>(tetrahedra->GetPointData());
    array = selection.ArrayName.empty()
      ? (selection.Association == ScalarSelection::CellData
            ? tetrahedra->GetCellData()->GetScalars()
            : tetrahedra->GetPointData()->GetScalars())
      : splitData->GetArray(selection.ArrayName.c_str());
    if (!array)
    {
      error = "the array was lost while splitting cells into tetrahedra";
      return false;
    }
  }

  mesh.InputCells = grid->GetNumberOfCells();
  mesh.CellScalars = selection.Association == ScalarSelection::CellData;
  const vtkIdType numberOfPoints = tetrahedra->GetNumberOfPoints();
  mesh.Points.resize(3 * numberOfPoints);
  for (vtkIdType p = 0; p < numberOfPoints; ++p)
  {
    tetrahedra->GetPoint(p, &mesh.Points[3 * p]);
  }
  std::vector<double> values(array->GetNumberOfTuples());
  for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
  {
    values[t] = ScalarOf(array, t, selection.Component);
  }

  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < tetrahedra->GetNumberOfCells(); ++cell)
  {
    tetrahedra->GetCellPoints(cell, ids);
    bool finite = true;
    if (mesh.CellScalars)
    {
      finite = std::isfinite(values[cell]);
    }
    else
    {
      for (int v = 0; v < 4; ++v)
      {
        finite &= std::isfinite(values[ids->GetId(v)]);
      }
    }
    if (!finite)
    {
      ++mesh.SkippedNonFinite;
      continue;
    }
    for (int v = 0; v < 4; ++v)
    {
      mesh.Tetrahedra.push_back(ids->GetId(v));
      if (!mesh.CellScalars)
      {
        low = std::min(low, values[ids->GetId(v)]);
        high = std::max(high, values[ids->GetId(v)]);
      }
    }
    if (mesh.CellScalars)
    {
      mesh.Scalars.push_back(values[cell]);
      low = std::min(low, values[cell]);
      high = std::max(high, values[cell]);
    }
  }
  if (!mesh.CellScalars)
  {
    mesh.Scalars = std::move(values);
  }
  if (mesh.Tetrahedra.empty())
  {
    error = "no cell has finite scalars in '" + selection.ArrayName + "'";
    return false;
  }
  mesh.ScalarRange[0] = low;
  mesh.ScalarRange[1] = high;
  return true;
}
}
