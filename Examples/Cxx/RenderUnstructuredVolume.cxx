// spt-volume: render one array of an unstructured grid as a volume, offscreen,
// to a PNG. The first example of the project and the program behind
// scripts/demo; it also proves that an installed StochasticTetra can be used
// from another CMake project.
//
//   spt-volume INPUT.vtu ARRAY OUTPUT.png [--size WxH] [--mapper pt|spt]
//
// The render window comes from vtkOffscreenRenderWindowFactory
// (SPT_RENDER_WINDOW=osmesa|glx).
#include "vtkOffscreenRenderWindowFactory.h"
#include "vtkStochasticTetrahedraMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkProjectedTetrahedraMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <cstdio>
#include <cstring>
#include <string>

namespace
{
int Usage(const char* program)
{
  std::fprintf(stderr,
    "usage: %s INPUT.vtu ARRAY OUTPUT.png [--size WxH] [--mapper pt|spt]\n"
    "  pt:  VTK's vtkProjectedTetrahedraMapper (default)\n"
    "  spt: vtkStochasticTetrahedraMapper\n",
    program);
  return 2;
}
}

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    return Usage(argv[0]);
  }
  const std::string inputPath = argv[1];
  const std::string arrayName = argv[2];
  const std::string outputPath = argv[3];
  int width = 512, height = 512;
  std::string mapperName = "pt";
  for (int i = 4; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--size") == 0 && i + 1 < argc &&
      std::sscanf(argv[i + 1], "%dx%d", &width, &height) == 2 && width > 0 && height > 0)
    {
      ++i;
    }
    else if (std::strcmp(argv[i], "--mapper") == 0 && i + 1 < argc)
    {
      mapperName = argv[++i];
    }
    else
    {
      return Usage(argv[0]);
    }
  }

  vtkNew<vtkXMLUnstructuredGridReader> reader;
  if (!reader->CanReadFile(inputPath.c_str()))
  {
    std::fprintf(stderr, "error: cannot read '%s' as a VTK XML unstructured grid\n",
      inputPath.c_str());
    return 1;
  }
  reader->SetFileName(inputPath.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  vtkDataArray* scalars = grid->GetPointData()->GetArray(arrayName.c_str());
  if (!scalars || grid->GetNumberOfCells() == 0)
  {
    std::fprintf(stderr, "error: '%s' has no cells or no point array named '%s'\n",
      inputPath.c_str(), arrayName.c_str());
    return 1;
  }
  grid->GetPointData()->SetActiveScalars(arrayName.c_str());
  double range[2];
  scalars->GetRange(range, -1);

  // A blue-to-red ramp; opacity rises with the scalar.
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(range[0], 0.1, 0.2, 1.0);
  color->AddRGBPoint(0.5 * (range[0] + range[1]), 0.2, 1.0, 0.3);
  color->AddRGBPoint(range[1], 1.0, 0.1, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(range[0], 0.0);
  opacity->AddPoint(range[1], 0.8);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.1 * grid->GetLength());

  vtkSmartPointer<vtkUnstructuredGridVolumeMapper> mapper;
  if (mapperName == "pt")
  {
    mapper = vtkSmartPointer<vtkProjectedTetrahedraMapper>::New();
  }
  else if (mapperName == "spt")
  {
    mapper = vtkSmartPointer<vtkStochasticTetrahedraMapper>::New();
  }
  else
  {
    return Usage(argv[0]);
  }
  if (!mapper)
  {
    std::fprintf(stderr, "error: no OpenGL implementation of the '%s' mapper is loaded\n",
      mapperName.c_str());
    return 1;
  }
  mapper->SetInputData(grid);

  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->ResetCameraClippingRange();

  vtkSmartPointer<vtkRenderWindow> window =
    vtkSmartPointer<vtkRenderWindow>::Take(vtkOffscreenRenderWindowFactory::NewRenderWindow());
  if (!window)
  {
    return 1;
  }
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  if (mapperName == "pt")
  {
    // VTK 9.1's projected tetrahedra draw nothing in the first render of a
    // fresh window: a warm-up frame first.
    window->Render();
  }
  window->Render();

  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  capture->ShouldRerenderOff(); // the frame above, not one more
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(outputPath.c_str());
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    std::fprintf(stderr, "error: could not write '%s'\n", outputPath.c_str());
    return 1;
  }
  std::printf("%s\n", outputPath.c_str());
  return 0;
}
