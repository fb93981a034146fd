// What the mapper leaves out of a scene that does not need it, and what it
// tells a benchmark: the GPU and host memory it holds (more for a larger
// mesh), and the raster-limit mode (the same geometry with a trivial fragment
// shader: constant colour wherever a cell covers the pixel).
#include "sptMapperView.h"

#include "vtkExtractCells.h"
#include "vtkIdList.h"
#include "vtkOpenGLStochasticTetrahedraMapper.h"

#include <cmath>
#include <sstream>

namespace
{
spt::test::Expectations Expect;

vtkOpenGLStochasticTetrahedraMapper* OpenGL(vtkStochasticTetrahedraMapper* mapper)
{
  return vtkOpenGLStochasticTetrahedraMapper::SafeDownCast(mapper);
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

void TestRasterLimit(vtkUnstructuredGrid* grid)
{
  spt::test::MapperView view(grid, 2);
  vtkOpenGLStochasticTetrahedraMapper* mapper = OpenGL(view.Mapper);
  if (!mapper)
  {
    return;
  }
  mapper->RasterLimitModeOn();
  view.Window->Render();
  const std::vector<float> image = spt::test::EnsembleOf(mapper);
  Expect(mapper->GetAccumulatedRepetitionCount() == 2, "the raster limit to run the repetitions");
  int covered = 0;
  bool constant = !image.empty();
  for (std::size_t p = 0; p + 3 < image.size(); p += 4)
  {
    if (image[p + 3] > 0.0f)
    {
      ++covered;
      constant &= image[p] == 1.0f && image[p + 1] == 0.0f && image[p + 2] == 1.0f &&
        image[p + 3] == 1.0f;
    }
  }
  std::cout << "raster limit: " << covered << " pixels covered\n";
  Expect(covered > 100 && constant, "the raster limit to cover the cells in one constant colour");
  mapper->RasterLimitModeOff();
  view.Window->Render();
  const std::vector<float> real = spt::test::EnsembleOf(mapper);
  Expect(real != image, "a real image again once the raster limit is off");
}
}

int TestStochasticMapperSpecialization(int argc, char* argv[])
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = spt::test::ReadDataset(argc, argv, "spx.vtu");
  if (!grid)
  {
    return EXIT_FAILURE;
  }
  TestMemory(grid);
  TestRasterLimit(grid);
  return Expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
