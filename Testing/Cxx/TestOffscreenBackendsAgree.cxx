// OSMesa and GLX windows in one process render the same scene to the same
// pixels, up to llvmpipe's own differences. Needs DISPLAY (run under Xvfb).
// Stricter than the baseline comparison, whose per-pixel tolerance is wide.
#include "sptTestSupport.h"

#include "vtkImageData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdlib>

namespace
{
vtkSmartPointer<vtkImageData> Render(vtkUnstructuredGrid* grid, int backend)
{
  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::Take(
    vtkOffscreenRenderWindowFactory::NewRenderWindow(backend));
  if (!window)
  {
    return nullptr;
  }
  window->SetSize(300, 300);
  window->AddRenderer(spt::test::NewProjectedTetrahedraScene(grid, "density"));
  // VTK 9.1's projected tetrahedra draw nothing in the first render of a
  // fresh window: a warm-up frame, then the frame compared.
  window->Render();
  window->Render();
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  capture->ShouldRerenderOff(); // the frame above, not one more
  capture->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(capture->GetOutput());
  return image;
}
}

int TestOffscreenBackendsAgree(int argc, char* argv[])
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = spt::test::ReadDataset(argc, argv, "spx.vtu");
  if (!grid)
  {
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkImageData> osmesa = Render(grid, vtkOffscreenRenderWindowFactory::OSMesa);
  vtkSmartPointer<vtkImageData> glx = Render(grid, vtkOffscreenRenderWindowFactory::GLX);
  if (!osmesa || !glx)
  {
    std::cerr << "ERROR: could not create both windows\n";
    return EXIT_FAILURE;
  }
  auto* a = vtkUnsignedCharArray::SafeDownCast(osmesa->GetPointData()->GetScalars());
  auto* b = vtkUnsignedCharArray::SafeDownCast(glx->GetPointData()->GetScalars());
  if (!a || !b || a->GetNumberOfValues() != b->GetNumberOfValues())
  {
    std::cerr << "ERROR: the two images differ in size or type\n";
    return EXIT_FAILURE;
  }
  double sum = 0.0, brightness = 0.0;
  int largest = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    const int difference = std::abs(int(a->GetValue(i)) - int(b->GetValue(i)));
    sum += difference;
    largest = std::max(largest, difference);
    brightness += a->GetValue(i);
  }
  const double mean = sum / a->GetNumberOfValues();
  brightness /= a->GetNumberOfValues();
  std::cout << "mean |OSMesa - GLX| = " << mean << " (8-bit), max = " << largest
            << ", mean brightness = " << brightness << "\n";
  // The image must show something, and the two paths must agree closely:
  // llvmpipe under both is the same rasterizer, so only rounding may differ.
  if (brightness < 10.0 || mean > 0.5 || largest > 32)
  {
    std::cerr << "ERROR: the OSMesa and GLX images differ (or are empty)\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
