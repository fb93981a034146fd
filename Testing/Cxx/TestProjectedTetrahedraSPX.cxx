// The harness's first image test: spx (density) through VTK's own
// vtkProjectedTetrahedraMapper, compared with a baseline. It runs once through
// OSMesa without DISPLAY and once through GLX under Xvfb, against the same
// baseline, which checks that both windows render the same image.
#include "sptTestSupport.h"

#include "vtkRegressionTestImage.h"
#include "vtkRenderer.h"

int TestProjectedTetrahedraSPX(int argc, char* argv[])
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = spt::test::ReadDataset(argc, argv, "spx.vtu");
  if (!grid)
  {
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkRenderWindow> window = spt::test::NewRenderWindow();
  if (!window)
  {
    return EXIT_FAILURE;
  }
  window->SetSize(300, 300);
  window->AddRenderer(spt::test::NewProjectedTetrahedraScene(grid, "density"));
  window->Render();

  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
