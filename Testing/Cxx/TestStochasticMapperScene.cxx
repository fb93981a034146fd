// Regression baseline of the mapper on a scene file (vtkRegressionTestImage):
//   TestStochasticMapperScene SCENE.json SIZE LR  (-D, -T, -V from the driver)
// A fixed seed makes the image the same run after run; the scene's
// agreement with the exact reference is TestStochasticConvergence's job.
#include "sptTestSupport.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderer.h"
#include "vtkStochasticScene.h"
#include "vtkStochasticTetrahedraMapper.h"
#include "vtkVolume.h"

int TestStochasticMapperScene(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "ERROR: usage: TestStochasticMapperScene SCENE.json SIZE LR\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkStochasticScene> scene;
  if (!scene->ReadFile(argv[1]))
  {
    std::cerr << "ERROR: " << scene->GetErrorMessage() << "\n";
    return EXIT_FAILURE;
  }
  const int size = std::atoi(argv[2]);
  scene->SetSize(size, size * scene->GetHeight() / scene->GetWidth());

  vtkNew<vtkRenderer> renderer;
  double background[3];
  scene->GetBackground(background);
  renderer->SetBackground(background);
  vtkNew<vtkCamera> camera;
  scene->ConfigureCamera(camera);
  renderer->SetActiveCamera(camera);
  // Opaque surfaces in the renderer, translucent ones in the mapper's buffer.
  scene->AddSurfaceActors(renderer, vtkStochasticScene::OpaqueSurfaces);
  // Several volumes share the mapper and its buffer (vtkStochasticMultiVolume).
  auto mapper =
    vtkSmartPointer<vtkStochasticTetrahedraMapper>::Take(vtkStochasticTetrahedraMapper::New());
  mapper->SetRepetitionCount(std::atoi(argv[3]));
  mapper->SetSeed(1);
  scene->AddTranslucentSurfaceActors(mapper);
  auto volume = vtkSmartPointer<vtkVolume>::Take(scene->GetNumberOfVolumes() > 1
      ? scene->NewMultiVolume(mapper)
      : scene->NewVolume(0, mapper));
  renderer->AddVolume(volume);

  vtkSmartPointer<vtkRenderWindow> window = spt::test::NewRenderWindow();
  if (!window)
  {
    return EXIT_FAILURE;
  }
  window->SetSize(scene->GetWidth(), scene->GetHeight());
  window->AddRenderer(renderer);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
