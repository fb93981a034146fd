// Writes the bad inputs the command-line tests feed to spt-render: datasets
// that are empty, cell-less, NaN-valued, non-numeric or quadratic, and scene
// files naming them (plus malformed ones).
//   sptMakeBadInputs OUTPUT_DIR
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <cmath>
#include <fstream>
#include <string>

namespace
{
vtkSmartPointer<vtkUnstructuredGrid> Tetrahedron(double scalar)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(0, 0, 1);
  grid->SetPoints(points);
  const vtkIdType ids[4] = { 0, 1, 2, 3 };
  grid->InsertNextCell(VTK_TETRA, 4, ids);
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  for (int i = 0; i < 4; ++i)
  {
    s->InsertNextValue(i == 0 ? scalar : 0.5);
  }
  grid->GetPointData()->AddArray(s);
  return grid;
}

void Write(vtkUnstructuredGrid* grid, const std::string& path)
{
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAscii();
  writer->Write();
}

void Scene(const std::string& path, const std::string& file, const std::string& array)
{
  std::ofstream(path) << "{ \"size\": [16, 16], \"volumes\": [ { \"file\": \"" << file
                      << "\", \"array\": \"" << array
                      << "\", \"opacity\": [[0, 0.5], [1, 0.5]] } ] }\n";
}
}

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    return 2;
  }
  const std::string dir = argv[1];
  Write(Tetrahedron(0.5), dir + "/good.vtu");
  vtkNew<vtkUnstructuredGrid> empty;
  Write(empty, dir + "/empty.vtu");
  auto pointsOnly = vtkSmartPointer<vtkUnstructuredGrid>::New();
  pointsOnly->SetPoints(Tetrahedron(0.5)->GetPoints());
  Write(pointsOnly, dir + "/points-only.vtu");
  Write(Tetrahedron(std::nan("")), dir + "/nan.vtu");
  auto text = Tetrahedron(0.5);
  vtkNew<vtkStringArray> words;
  words->SetName("words");
  for (int i = 0; i < 4; ++i)
  {
    words->InsertNextValue("x");
  }
  text->GetPointData()->AddArray(words);
  Write(text, dir + "/text.vtu");
  auto quadratic = Tetrahedron(0.5);
  for (int i = 0; i < 6; ++i)
  {
    quadratic->GetPoints()->InsertNextPoint(0.3, 0.3, 0.3);
    vtkDoubleArray::SafeDownCast(quadratic->GetPointData()->GetArray("s"))->InsertNextValue(0.5);
  }
  const vtkIdType ids[10] = { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 };
  quadratic->InsertNextCell(VTK_QUADRATIC_TETRA, 10, ids);
  Write(quadratic, dir + "/quadratic.vtu");

  Scene(dir + "/good.json", "good.vtu", "s");
  Scene(dir + "/missing-file.json", "no-such-file.vtu", "s");
  Scene(dir + "/missing-array.json", "good.vtu", "no-such-array");
  Scene(dir + "/empty.json", "empty.vtu", "s");
  Scene(dir + "/points-only.json", "points-only.vtu", "s");
  Scene(dir + "/nan.json", "nan.vtu", "s");
  Scene(dir + "/text.json", "text.vtu", "words");
  Scene(dir + "/quadratic.json", "quadratic.vtu", "s");
  std::ofstream(dir + "/malformed.json") << "{ \"size\": [16, 16], \"volumes\": [ { \"file\": ";
  std::ofstream(dir + "/typo.json")
    << "{ \"volumes\": [ { \"file\": \"good.vtu\", \"array\": \"s\", \"opacty\": [[0, 1]] } ] }";
  std::ofstream(dir + "/shade-typo.json")
    << "{ \"volumes\": [ { \"file\": \"good.vtu\", \"array\": \"s\", \"opacity\": [[0, 1]],"
    << " \"shade\": { \"ambiant\": 0.2 } } ] }";
  std::ofstream(dir + "/clip-zero-normal.json")
    << "{ \"volumes\": [ { \"file\": \"good.vtu\", \"array\": \"s\", \"opacity\": [[0, 1]] } ],"
    << " \"clip\": [ { \"origin\": [0, 0, 0], \"normal\": [0, 0, 0] } ] }";
  std::ofstream(dir + "/surface-opacity.json")
    << "{ \"volumes\": [ { \"file\": \"good.vtu\", \"array\": \"s\", \"opacity\": [[0, 1]] } ],"
    << " \"surfaces\": [ { \"file\": \"good.vtu\", \"opacity\": 1.5 } ] }";
  return 0;
}
