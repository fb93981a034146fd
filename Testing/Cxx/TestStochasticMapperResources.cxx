// What the mapper uploads, and the memory it holds.
// - Nothing re-uploaded when only the camera or the volume moves; a new colour
//   map re-uploads the tables only, a new zero-opacity range the cells too, a
//   property modified without change nothing, new scalars both.
// - The GPU and host memory it holds: none before the first render, more for a
//   larger mesh, listed by PrintSelf.
#include "sptMapperView.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkExtractCells.h"
#include "vtkIdList.h"
#include "vtkOpenGLStochasticTetrahedraMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <sstream>

namespace
{
spt::test::Expectations Expect;

vtkOpenGLStochasticTetrahedraMapper* OpenGL(vtkStochasticTetrahedraMapper* mapper)
{
  return vtkOpenGLStochasticTetrahedraMapper::SafeDownCast(mapper);
}

void TestUploads(vtkUnstructuredGrid* source)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->DeepCopy(source); // its scalars change below
  spt::test::MapperView view(grid, 1);
  vtkOpenGLStochasticTetrahedraMapper* mapper = OpenGL(view.Mapper);
  vtkIdType cells = 0, tables = 0;
  // Renders, then checks the uploads since the last check.
  auto expectUploads = [&](int cellUploads, int tableUploads, const char* what) {
    view.Window->Render();
    const vtkIdType c = mapper->GetNumberOfCellUploads(), t = mapper->GetNumberOfTableUploads();
    std::cout << what << ": " << c - cells << " cell and " << t - tables << " table uploads\n";
    Expect(c - cells == cellUploads && t - tables == tableUploads, what);
    cells = c;
    tables = t;
  };
  expectUploads(1, 1, "cells and tables uploaded by the first render");
  view.Renderer->GetActiveCamera()->Azimuth(20.0);
  expectUploads(0, 0, "no upload when the camera moves");
  view.Renderer->GetActiveCamera()->Zoom(1.2);
  view.Volume()->SetPosition(0.01, 0.0, 0.0);
  expectUploads(0, 0, "no upload when the camera zooms and the volume moves");
  vtkVolumeProperty* property = view.Property();
  property->Modified();
  expectUploads(0, 0, "no upload for a property modified without change");
  property->GetRGBTransferFunction()->AddRGBPoint(0.5, 1.0, 1.0, 0.0);
  expectUploads(0, 1, "the tables only for a new colour map");
  vtkNew<vtkPiecewiseFunction> gap; // density < 0.6 transparent: fewer cells
  gap->AddPoint(0.2, 0.0);
  gap->AddPoint(0.6, 0.0);
  gap->AddPoint(1.0, 0.8);
  property->SetScalarOpacity(gap);
  expectUploads(1, 1, "cells and tables for a new zero-opacity range");
  vtkDataArray* density = grid->GetPointData()->GetArray("density");
  for (vtkIdType p = 0; p < density->GetNumberOfTuples(); ++p)
  {
    density->SetTuple1(p, 1.5 * density->GetTuple1(p)); // a new scalar range
  }
  density->Modified();
  grid->Modified();
  expectUploads(1, 1, "cells and tables for new scalars");
}

/// The first half of grid's cells.
vtkSmartPointer<vtkUnstructuredGrid> HalfOf(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells() / 2; ++c)
  {
    ids->InsertNextId(c);
  }
  vtkNew<vtkExtractCells> extract;
  extract->SetInputData(grid);
  extract->SetCellList(ids);
  extract->Update();
  auto half = vtkSmartPointer<vtkUnstructuredGrid>::New();
  half->ShallowCopy(extract->GetOutput());
  return half;
}

void TestMemory(vtkUnstructuredGrid* grid)
{
  vtkIdType gpu[2] = { 0, 0 }, host[2] = { 0, 0 };
  vtkSmartPointer<vtkUnstructuredGrid> half = HalfOf(grid);
  for (int g = 0; g < 2; ++g)
  {
    spt::test::MapperView view(g ? grid : half.GetPointer(), 1);
    vtkOpenGLStochasticTetrahedraMapper* mapper = OpenGL(view.Mapper);
    Expect(mapper != nullptr, "the OpenGL mapper from the factory");
    if (!mapper)
    {
      return;
    }
    Expect(mapper->GetGPUMemoryInBytes() == 0 && mapper->GetHostMemoryInBytes() == 0,
      "no memory held before the first render");
    view.Window->Render();
    gpu[g] = mapper->GetGPUMemoryInBytes();
    host[g] = mapper->GetHostMemoryInBytes();
    std::ostringstream printed;
    mapper->PrintSelf(printed, vtkIndent());
    Expect(printed.str().find("GPUMemoryInBytes: " + std::to_string(gpu[g])) != std::string::npos,
      "PrintSelf to list the GPU memory");
    // At least a float vertex per point and 64 bytes of cell texture per cell.
    Expect(gpu[g] > 64 * view.Mapper->GetNumberOfDrawnCells(), "the cells' GPU bytes counted");
  }
  std::cout << "memory: half of spx " << gpu[0] << " B GPU, " << host[0] << " B host; spx "
            << gpu[1] << " B GPU, " << host[1] << " B host\n";
  Expect(gpu[0] > 0 && host[0] > 0, "GPU and host memory > 0 after a render");
  Expect(gpu[1] > gpu[0] && host[1] > host[0], "more memory for the larger mesh");
}
}

int TestStochasticMapperResources(int argc, char* argv[])
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = spt::test::ReadDataset(argc, argv, "spx.vtu");
  if (!grid)
  {
    return EXIT_FAILURE;
  }
  TestUploads(grid);
  TestMemory(grid);
  return Expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
