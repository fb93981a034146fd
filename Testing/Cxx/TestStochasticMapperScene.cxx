// Regression baseline of the mapper on a scene file:
//   TestStochasticMapperScene SCENE.json SIZE LR ESTIMATOR [extinction FACTOR]
//     [shade off] [clip off]
//   (-D, -T, -V BASELINE.png from the driver)
// A fixed seed makes the image the same run after run; the scene's
// agreement with the exact reference is TestStochasticConvergence's job.
// The estimator is named by the test (never the mapper's default, which may
// change): the baseline was rendered with it.
//
// Two comparisons with the baseline must pass: VTK's regression comparison
// (vtkRegressionTestImage's, on the image already rendered:
// sptRegressionImage.h; its failure images), and a strict one (spt::test::CompareStrict,
// sptStrictImageCompare.h), because VTK 9.1's threshold (0.15 of its fuzzy
// error) lets twice the extinction pass on most scenes.
//
// "extinction FACTOR" is the negative control: the volumes' extinction times
// FACTOR (their ScalarOpacityUnitDistance divided by it). Then the strict
// comparison must fail, and the test passes only if it does (by the margins
// it prints); VTK's comparison is not run. "shade off" (every volume
// unshaded) and "clip off" (the scene's clipping planes removed from the
// mapper) are negative controls of the same kind for a shaded or a clipped
// scene: the baseline must see its shading and its planes.
//
// "write FILE.png" writes the image to FILE.png (to render a baseline).
#include "sptRegressionImage.h"
#include "sptStrictImageCompare.h"
#include "sptTestSupport.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPlaneCollection.h"
#include "vtkRenderer.h"
#include "vtkStochasticScene.h"
#include "vtkStochasticTetrahedraMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdlib>
#include <string>

int TestStochasticMapperScene(int argc, char* argv[])
{
  if (argc < 5)
  {
    std::cerr << "ERROR: usage: TestStochasticMapperScene SCENE.json SIZE LR ESTIMATOR"
                 " [extinction FACTOR] [shade off] [clip off]\n";
    return EXIT_FAILURE;
  }
  const int estimator = vtkStochasticTetrahedraMapper::GetEstimatorFromName(argv[4]);
  if (estimator < 0)
  {
    std::cerr << "ERROR: unknown estimator " << argv[4] << "\n";
    return EXIT_FAILURE;
  }
  double extinction = 1.0;
  bool shadeOff = false, clipOff = false;
  const char* baseline = nullptr;
  const char* writePath = nullptr;
  for (int i = 5; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "extinction")
    {
      extinction = std::atof(argv[i + 1]);
    }
    else if (std::string(argv[i]) == "shade" || std::string(argv[i]) == "clip")
    {
      if (std::string(argv[i + 1]) != "off")
      {
        std::cerr << "ERROR: " << argv[i] << " takes 'off'\n";
        return EXIT_FAILURE;
      }
      (std::string(argv[i]) == "shade" ? shadeOff : clipOff) = true;
    }
    else if (std::string(argv[i]) == "write")
    {
      writePath = argv[i + 1];
    }
    else if (std::string(argv[i]) == "-V")
    {
      baseline = argv[i + 1];
    }
  }
  if (!baseline || !(extinction > 0.0))
  {
    std::cerr << "ERROR: needs -V BASELINE.png and a positive extinction factor\n";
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
  for (int v = 0; v < scene->GetNumberOfVolumes(); ++v)
  {
    vtkVolumeProperty* property = scene->GetVolumeProperty(v);
    for (int c = 0; c < VTK_MAX_VRCOMP; ++c)
    {
      property->SetScalarOpacityUnitDistance(
        c, property->GetScalarOpacityUnitDistance(c) / extinction);
    }
    if (shadeOff)
    {
      if (!property->GetShade())
      {
        std::cerr << "ERROR: shade off: volume " << v << " of the scene is not shaded\n";
        return EXIT_FAILURE;
      }
      property->ShadeOff();
    }
  }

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
  mapper->SetEstimator(estimator);
  std::cout << "estimator: " << vtkStochasticTetrahedraMapper::GetEstimatorName(estimator)
            << ", extinction x " << extinction << (shadeOff ? ", shade off" : "")
            << (clipOff ? ", clip off" : "") << "\n";
  scene->AddTranslucentSurfaceActors(mapper);
  auto volume = vtkSmartPointer<vtkVolume>::Take(scene->GetNumberOfVolumes() > 1
      ? scene->NewMultiVolume(mapper)
      : scene->NewVolume(0, mapper));
  renderer->AddVolume(volume);
  if (clipOff)
  {
    if (!mapper->GetClippingPlanes() || mapper->GetClippingPlanes()->GetNumberOfItems() == 0)
    {
      std::cerr << "ERROR: clip off: the scene has no clipping planes\n";
      return EXIT_FAILURE;
    }
    mapper->RemoveAllClippingPlanes();
  }

  vtkSmartPointer<vtkRenderWindow> window = spt::test::NewRenderWindow();
  if (!window)
  {
    return EXIT_FAILURE;
  }
  window->SetSize(scene->GetWidth(), scene->GetHeight());
  window->AddRenderer(renderer);
  window->Render();
  if (writePath)
  {
    spt::test::WritePNG(window, writePath);
  }

  const spt::test::StrictComparison strict = spt::test::CompareStrict(window, baseline);
  if (!strict.Valid)
  {
    return EXIT_FAILURE;
  }
  if (extinction != 1.0 || shadeOff || clipOff)
  {
    if (strict.Passes())
    {
      std::cerr << "ERROR: negative control: the image with the extinction x " << extinction
                << (shadeOff ? ", shade off" : "") << (clipOff ? ", clip off" : "")
                << " passes the strict comparison with the baseline\n";
      return EXIT_FAILURE;
    }
    std::cout << "negative control fails the strict comparison, as it must\n";
    return EXIT_SUCCESS;
  }
  const int result = spt::test::RegressionTestRenderedImage(argc, argv, window);
  if (!strict.Passes())
  {
    std::cerr << "ERROR: the image differs from the baseline beyond the strict limits\n";
    return EXIT_FAILURE;
  }
  return result == vtkTesting::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
