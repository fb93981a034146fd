// The mapper's VTK API: the object factory returns the OpenGL override, the
// settings clamp as documented, PrintSelf lists them, and bad input is a
// clear error rather than a silent black image.
#include "sptTestSupport.h"
#include "vtkOpenGLStochasticTetrahedraMapper.h"
#include "vtkStochasticTetrahedraMapper.h"

#include "vtkNew.h"
#include "vtkRenderer.h"
#include "vtkTestErrorObserver.h"
#include "vtkVolume.h"

#include <sstream>

namespace
{
spt::test::Expectations Expect;
}

int TestStochasticMapperAPI(int, char*[])
{
  vtkSmartPointer<vtkStochasticTetrahedraMapper> mapper =
    vtkSmartPointer<vtkStochasticTetrahedraMapper>::Take(vtkStochasticTetrahedraMapper::New());
  Expect(mapper != nullptr, "the object factory to return a mapper");
  if (!mapper)
  {
    return EXIT_FAILURE;
  }
  Expect(vtkOpenGLStochasticTetrahedraMapper::SafeDownCast(mapper) != nullptr,
    "New() to return vtkOpenGLStochasticTetrahedraMapper");
  Expect(mapper->IsA("vtkUnstructuredGridVolumeMapper"), "a vtkUnstructuredGridVolumeMapper");

  Expect(mapper->GetDepthMode() == vtkStochasticTetrahedraMapper::Sampled, "DepthMode Sampled");
  Expect(mapper->GetRepetitionCount() == 32, "RepetitionCount 32");
  mapper->SetRepetitionCount(0);
  Expect(mapper->GetRepetitionCount() == 1, "RepetitionCount clamped to 1");
  mapper->SetDepthMode(17);
  Expect(mapper->GetDepthMode() == vtkStochasticTetrahedraMapper::Back, "DepthMode clamped");
  mapper->SetDepthModeToMiddle();
  mapper->SetSeed(1234);

  std::ostringstream printed;
  mapper->Print(printed);
  Expect(printed.str().find("DepthMode: Middle") != std::string::npos, "PrintSelf DepthMode");
  Expect(printed.str().find("RepetitionCount: 1") != std::string::npos, "PrintSelf LR");
  Expect(printed.str().find("Seed: 1234") != std::string::npos, "PrintSelf Seed");

  // An empty grid is an error that names the problem.
  vtkNew<vtkTest::ErrorObserver> errors;
  mapper->AddObserver(vtkCommand::ErrorEvent, errors);
  vtkNew<vtkUnstructuredGrid> empty;
  mapper->SetInputData(empty);
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkVolume> volume;
  mapper->Render(renderer, volume);
  Expect(errors->GetError() && errors->CheckErrorMessage("the grid has no cells") == 0,
    "an error about the empty input");

  return Expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
