// vtkExactTetrahedraMapper's behaviour (docs/exact-mapper.md): the cells are
// built once per data change and reused by camera moves; an unchanged frame
// reuses its image; a composite input gives the single grid's image; coarse
// pixels while interacting, full resolution when still; the depth read back
// only with opaque geometry; progress events and abort; graphics resources
// released and made again; PrintSelf; bad input is an error, nothing drawn.
#include "../Cxx/sptStochasticRun.h"
#include "../Cxx/sptTestSupport.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkExactTetrahedraMapper.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"
#include "vtkStochasticScene.h"
#include "vtkTestErrorObserver.h"
#include "vtkVolume.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
std::vector<float> LastImage(vtkExactTetrahedraMapper* mapper)
{
  vtkNew<vtkImageData> image;
  if (!mapper->GetLastImage(image))
  {
    return {};
  }
  auto* rgba = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  return std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + rgba->GetNumberOfValues());
}

double LargestDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  if (a.size() != b.size() || a.empty())
  {
    return 1e30;
  }
  double largest = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    largest = std::max(largest, double(std::abs(a[i] - b[i])));
  }
  return largest;
}

struct Progress
{
  int Events = 0;
  double Last = -1.0;
  bool Abort = false;
  static void Observe(vtkObject* caller, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<Progress*>(clientData);
    ++self->Events;
    self->Last = *static_cast<double*>(callData);
    if (self->Abort && self->Last > 0.0 && self->Last < 1.0)
    {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  }
};
}

int TestExactMapperBehaviour(int argc, char* argv[])
{
  spt::test::Expectations expect;
  vtkNew<vtkStochasticScene> scene;
  if (argc < 2 || !scene->ReadFile(argv[1]))
  {
    std::cerr << "ERROR: usage: TestExactMapperBehaviour bluntfin.json: "
              << scene->GetErrorMessage() << "\n";
    return EXIT_FAILURE;
  }
  vtkUnstructuredGrid* grid = scene->GetVolumeGrid(0);
  const int size = 48;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCamera> camera;
  scene->SetSize(size, size);
  scene->ConfigureCamera(camera);
  renderer->SetActiveCamera(camera);
  vtkNew<vtkExactTetrahedraMapper> mapper;
  auto volume = vtkSmartPointer<vtkVolume>::Take(scene->NewVolume(0, mapper));
  renderer->AddVolume(volume);
  vtkSmartPointer<vtkRenderWindow> window = spt::test::NewRenderWindow();
  window->SetSize(size, size);
  window->AddRenderer(renderer);

  // Progress events: several, ending at 1.
  Progress progress;
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetCallback(&Progress::Observe);
  onProgress->SetClientData(&progress);
  mapper->AddObserver(vtkCommand::ProgressEvent, onProgress);
  window->Render();
  expect(progress.Events >= 10 && progress.Last == 1.0, "10+ progress events ending at 1");
  expect(mapper->GetNumberOfCellBuilds() == 1, "one cell build after the first frame");
  const std::vector<float> first = LastImage(mapper);

  // The depth is read back only for a scene with opaque geometry; an opaque
  // cube that covers no pixel leaves the image as it is.
  expect(!mapper->GetLastOpaqueDepthRead(), "no depth read back without opaque geometry");
  {
    vtkNew<vtkCubeSource> cube;
    cube->SetCenter(camera->GetPosition()[0] - 1e3 * camera->GetDirectionOfProjection()[0],
      camera->GetPosition()[1] - 1e3 * camera->GetDirectionOfProjection()[1],
      camera->GetPosition()[2] - 1e3 * camera->GetDirectionOfProjection()[2]); // behind the camera
    vtkNew<vtkPolyDataMapper> cubeMapper;
    cubeMapper->SetInputConnection(cube->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(cubeMapper);
    renderer->AddActor(actor);
    camera->Modified();
    window->Render();
    expect(mapper->GetLastOpaqueDepthRead(), "the depth read back with an opaque actor");
    expect(LargestDifference(first, LastImage(mapper)) < 1e-6,
      "an opaque actor covering nothing to leave the image as it is");
    renderer->RemoveActor(actor);
    camera->Modified();
    window->Render();
    expect(!mapper->GetLastOpaqueDepthRead(), "no depth read back once the actor is gone");
  }

  // An unchanged frame redraws the image without integrating.
  window->Render();
  expect(mapper->GetLastIntegrationSeconds() == 0.0, "an unchanged frame to reuse its image");

  // A camera move integrates again on the same cells; moving back repeats the image.
  camera->Azimuth(30.0);
  window->Render();
  const std::vector<float> moved = LastImage(mapper);
  expect(mapper->GetNumberOfCellBuilds() == 1, "a camera move to reuse the cells");
  expect(LargestDifference(first, moved) > 0.05, "the moved camera to see another image");
  camera->Azimuth(-30.0);
  window->Render();
  expect(LargestDifference(first, LastImage(mapper)) < 1e-6, "the camera moved back to repeat the image");

  // A new transfer function keeps the cells; a modified grid rebuilds them.
  vtkPiecewiseFunction* opacity = volume->GetProperty()->GetScalarOpacity();
  const double node = opacity->GetValue(2.0);
  opacity->AddPoint(2.0, std::min(1.0, node * 2.0));
  window->Render();
  expect(mapper->GetNumberOfCellBuilds() == 1, "a property change to keep the cells");
  expect(LargestDifference(first, LastImage(mapper)) > 1e-3, "a property change to change the image");
  opacity->AddPoint(2.0, node);
  grid->Modified();
  window->Render();
  expect(mapper->GetNumberOfCellBuilds() == 2, "a modified grid to rebuild the cells");
  expect(LargestDifference(first, LastImage(mapper)) < 1e-6, "the same image after the rebuild");

  // A composite input (interleaved partitions) gives the single grid's image.
  {
    vtkNew<vtkExactTetrahedraMapper> parts;
    parts->SetInputDataObject(spt::test::SplitInterleaved(grid, 3));
    parts->SetScalarModeToUsePointFieldData();
    parts->SelectScalarArray(scene->GetVolumeArrayName(0));
    volume->SetMapper(parts);
    window->Render();
    std::cout << "partitioned vs single grid: largest difference "
              << LargestDifference(first, LastImage(parts)) << "\n";
    expect(LargestDifference(first, LastImage(parts)) < 1e-4, "3 partitions to give the grid's image");
    volume->SetMapper(mapper);
  }

  // Interactive: a full frame takes longer than the time allotted, so coarse
  // pixels; still again: full resolution.
  window->SetDesiredUpdateRate(1e5);
  camera->Azimuth(10.0);
  window->Render();
  std::cout << "interactive pixel size " << mapper->GetLastPixelSize() << "\n";
  expect(mapper->GetLastPixelSize() >= 2, "coarse pixels while interacting");
  expect(LastImage(mapper).size() < first.size() / 3, "a coarse image while interacting");
  window->SetDesiredUpdateRate(0.0001); // vtkRenderWindowInteractor's still rate
  window->Render();
  expect(mapper->GetLastPixelSize() == 1, "full resolution when still");
  expect(LastImage(mapper).size() == first.size(), "the full image when still");
  camera->Azimuth(-10.0);

  // Abort from a progress observer: the next frame renders the whole image.
  progress.Abort = true;
  camera->Azimuth(5.0);
  window->Render();
  progress.Abort = false;
  window->Render();
  camera->Azimuth(-5.0);
  window->Render();
  expect(LargestDifference(first, LastImage(mapper)) < 1e-6, "a complete frame after an abort");

  // Released graphics resources are made again: the window shows the volume.
  mapper->ReleaseGraphicsResources(window);
  camera->Modified();
  window->Render();
  {
    vtkNew<vtkFloatArray> pixels;
    window->GetRGBAPixelData(0, 0, size - 1, size - 1, 0, pixels);
    int lit = 0;
    for (vtkIdType p = 0; p < pixels->GetNumberOfTuples(); ++p)
    {
      lit += pixels->GetComponent(p, 0) + pixels->GetComponent(p, 1) + pixels->GetComponent(p, 2) >
        0.05;
    }
    expect(lit > size * size / 20, "the volume drawn again after ReleaseGraphicsResources");
  }

  // PrintSelf lists the settings.
  std::ostringstream printed;
  mapper->Print(printed);
  expect(printed.str().find("Tolerance") != std::string::npos &&
      printed.str().find("InteractivePixelSize") != std::string::npos,
    "PrintSelf to list Tolerance and InteractivePixelSize");

  // Bad input: an empty grid is an error, and nothing is drawn.
  {
    vtkNew<vtkUnstructuredGrid> empty;
    vtkNew<vtkExactTetrahedraMapper> bad;
    bad->SetInputData(empty);
    vtkNew<vtkTest::ErrorObserver> errors;
    bad->AddObserver(vtkCommand::ErrorEvent, errors);
    volume->SetMapper(bad);
    window->Render();
    expect(errors->GetError() && errors->GetErrorMessage().find("no cells") != std::string::npos,
      "an error saying the grid has no cells");
    expect(LastImage(bad).empty(), "no image from an empty grid");
    volume->SetMapper(mapper);
  }
  return expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
