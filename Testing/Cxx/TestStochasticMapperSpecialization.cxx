// What the mapper leaves out of a scene that does not need it, and what it
// tells a benchmark.
// - Shader variants: the opaque-depth test only with visible opaque geometry,
//   the cell-scalar path for cell data, the per-volume offset only for several
//   volumes; each switches with the scene and none changes the image (an
//   opaque actor that covers nothing, cell data against the same cells as
//   point data).
// - No accumulation pass for LR = 1 without progressive refinement: the same
//   image (ensemble and window pixels) as through the sum, with no pass run.
// - The ensemble passes scissored to the volume's screen rectangle: smaller
//   than the viewport for a distant volume, the whole viewport with the
//   camera inside, and the same image as a mapper that runs them over the
//   whole viewport (which shows nothing outside the rectangle); the opaque
//   depth is copied right for a viewport away from the window's origin.
// - Clipping planes: the clipping variant only with planes, the same image
//   for a plane that keeps everything.
// - Point normals: SPT_POINT_NORMALS and the vertex-gradient buffer (64
//   bytes a drawn cell) only for a shaded volume with PointNormals on;
//   unshaded, or shaded with cell normals, neither, and the same image.
// - (What it uploads and the memory it holds: TestStochasticMapperResources.)
// - The raster-limit mode (the same geometry with a trivial fragment shader:
//   constant colour wherever a cell covers the pixel).
// - Translucent surfaces (sptSurfaceSpecialization.h): none of their pass,
//   shader or upload in a scene without them, the cells' shader the same
//   with them, and in theirs only what the scene needs.
// - Depth compositing (docs/depth-compositing.md) only with a controller of several processes:
//   a one-process controller with PerRepetition set gives the serial variant,
//   the same image, no bytes composited.
#include "sptMapperView.h"
#include "sptSurfaceSpecialization.h"

#include "sptImageMetrics.h"

#include "vtkActor.h"
#include "vtkCubeSource.h"
#include "vtkIdList.h"
#include "vtkOpenGLStochasticTetrahedraMapper.h"
#include "vtkPlane.h"
#include "vtkPointDataToCellData.h"
#include "vtkPolyDataMapper.h"
#include "vtkShrinkFilter.h"
#include "vtkStochasticMultiVolume.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkDummyController.h"
#include "vtkPiecewiseFunction.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
spt::test::Expectations Expect;

vtkOpenGLStochasticTetrahedraMapper* OpenGL(vtkStochasticTetrahedraMapper* mapper)
{
  return vtkOpenGLStochasticTetrahedraMapper::SafeDownCast(mapper);
}

bool Has(vtkStochasticTetrahedraMapper* mapper, const char* define)
{
  auto* gl = vtkOpenGLStochasticTetrahedraMapper::SafeDownCast(mapper);
  return gl && gl->GetShaderDefines().find(define) != std::string::npos;
}

double ColorRMSE(const std::vector<float>& a, const std::vector<float>& b)
{
  if (a.empty() || a.size() != b.size())
  {
    return 1e30;
  }
  return spt::CompareImages(a.data(), b.data(), static_cast<vtkIdType>(a.size() / 4)).ColorRMSE();
}

/// An opaque cube of the given edge centred at centre.
vtkSmartPointer<vtkActor> Cube(const double centre[3], double edge)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetCenter(centre[0], centre[1], centre[2]);
  cube->SetXLength(edge);
  cube->SetYLength(edge);
  cube->SetZLength(edge);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(cube->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

void TestOpaqueDepthVariant(vtkUnstructuredGrid* grid)
{
  spt::test::MapperView view(grid, 8, 3);
  view.Mapper->ProgressiveRefinementOff();
  Expect(OpenGL(view.Mapper)->GetShaderDefines().empty(), "no shader variant before a render");
  view.Window->Render();
  const std::vector<float> without = spt::test::EnsembleOf(view.Mapper);
  Expect(!Has(view.Mapper, "SPT_OPAQUE_DEPTH") && Has(view.Mapper, "SPT_DEPTH_MODE 0"),
    "no opaque-depth variant for volumes alone");
  // A cube far behind the far plane: opaque geometry that covers nothing.
  vtkCamera* camera = view.Renderer->GetActiveCamera();
  double behind[3];
  for (int i = 0; i < 3; ++i)
  {
    behind[i] = camera->GetFocalPoint()[i] +
      10.0 * (camera->GetFocalPoint()[i] - camera->GetPosition()[i]);
  }
  vtkSmartPointer<vtkActor> far = Cube(behind, 0.1 * grid->GetLength());
  view.Renderer->AddActor(far);
  view.Window->Render();
  Expect(Has(view.Mapper, "SPT_OPAQUE_DEPTH"), "the opaque-depth variant once an actor is added");
  const double rmse = ColorRMSE(spt::test::EnsembleOf(view.Mapper), without);
  std::cout << "opaque-depth variant, nothing covered: colour RMSE against without " << rmse
            << "\n";
  Expect(rmse < 1e-6, "the same image with and without the opaque-depth variant (RMSE < 1e-6)");
  far->VisibilityOff();
  view.Window->Render();
  Expect(!Has(view.Mapper, "SPT_OPAQUE_DEPTH"), "no opaque-depth variant once it is hidden");
  // A cube in the middle of the volume is seen: the variant follows it.
  far->VisibilityOn();
  view.Window->Render();
  const std::vector<float> farImage = spt::test::EnsembleOf(view.Mapper);
  view.Renderer->RemoveActor(far);
  view.Renderer->AddActor(Cube(grid->GetCenter(), 0.3 * grid->GetLength()));
  view.Window->Render();
  Expect(Has(view.Mapper, "SPT_OPAQUE_DEPTH") &&
      ColorRMSE(spt::test::EnsembleOf(view.Mapper), farImage) > 1e-3,
    "a cube inside the volume to cut it");
}

// Clipping code (SPT_CLIP_PLANES, its uniforms in sptClipPlanes.glsl) only
// while the mapper has planes; a plane that keeps everything draws the same image.
void TestClipPlaneVariant(vtkUnstructuredGrid* grid)
{
  spt::test::MapperView view(grid, 4, 3);
  view.Window->Render();
  const std::vector<float> without = spt::test::EnsembleOf(view.Mapper);
  Expect(!Has(view.Mapper, "SPT_CLIP"), "no clipping variant without clipping planes");
  vtkNew<vtkPlane> below;
  below->SetOrigin(0.0, 0.0, grid->GetBounds()[4] - grid->GetLength());
  below->SetNormal(0.0, 0.0, 1.0);
  view.Mapper->AddClippingPlane(below);
  view.Window->Render();
  const double rmse = ColorRMSE(spt::test::EnsembleOf(view.Mapper), without);
  Expect(Has(view.Mapper, "#define SPT_CLIP_PLANES 1\n") && rmse < 1e-6,
    "the one-plane variant, the same image for a plane that keeps everything");
  view.Mapper->RemoveAllClippingPlanes();
  view.Window->Render();
  Expect(!Has(view.Mapper, "SPT_CLIP"), "no clipping variant once the planes are removed");
}

// Vertex gradients (SPT_POINT_NORMALS, sptCellBuffers' second buffer) only
// for a shaded volume with point normals.
void TestPointNormalsVariant(vtkUnstructuredGrid* grid)
{
  spt::test::MapperView view(grid, 4, 3);
  view.Mapper->ProgressiveRefinementOff(); // every render the same 4 repetitions
  vtkOpenGLStochasticTetrahedraMapper* gl = OpenGL(view.Mapper);
  view.Window->Render();
  const std::vector<float> unshaded = spt::test::EnsembleOf(view.Mapper);
  const vtkIdType bytes = gl->GetGPUMemoryInBytes();
  const vtkIdType uploads = gl->GetNumberOfCellUploads();
  view.Mapper->PointNormalsOn(); // changes nothing while the volume is unshaded
  view.Window->Render();
  Expect(!Has(view.Mapper, "SPT_SHADE") && !Has(view.Mapper, "SPT_POINT_NORMALS") &&
      gl->GetGPUMemoryInBytes() == bytes && gl->GetNumberOfCellUploads() == uploads &&
      ColorRMSE(spt::test::EnsembleOf(view.Mapper), unshaded) == 0.0,
    "unshaded with PointNormals on: no point-normal variant, no vertex gradients, the same image");
  view.Mapper->PointNormalsOff();
  view.Property()->ShadeOn();
  view.Window->Render();
  const std::vector<float> cellNormals = spt::test::EnsembleOf(view.Mapper);
  Expect(Has(view.Mapper, "SPT_SHADE") && !Has(view.Mapper, "SPT_POINT_NORMALS") &&
      gl->GetGPUMemoryInBytes() == bytes && gl->GetNumberOfCellUploads() == uploads,
    "cell normals: the shaded variant without point normals, no vertex gradients");
  view.Mapper->PointNormalsOn();
  view.Window->Render();
  const vtkIdType gradientBytes = gl->GetGPUMemoryInBytes() - bytes;
  std::cout << "point normals: " << gradientBytes << " more GPU bytes for "
            << view.Mapper->GetNumberOfDrawnCells() << " drawn cells\n";
  Expect(Has(view.Mapper, "#define SPT_POINT_NORMALS\n") &&
      gradientBytes == 64 * view.Mapper->GetNumberOfDrawnCells() &&
      gl->GetNumberOfCellUploads() == uploads + 1 &&
      ColorRMSE(spt::test::EnsembleOf(view.Mapper), cellNormals) > 1e-4,
    "point normals: their variant, 64 bytes of vertex gradients a cell, another image");
  view.Mapper->PointNormalsOff();
  view.Window->Render();
  Expect(!Has(view.Mapper, "SPT_POINT_NORMALS") && gl->GetGPUMemoryInBytes() == bytes &&
      ColorRMSE(spt::test::EnsembleOf(view.Mapper), cellNormals) == 0.0,
    "point normals off again: their buffer gone, the cell-normal image");
}

void TestCellScalarVariant(vtkUnstructuredGrid* grid)
{
  // spx's density per cell, and the same cells with their own points
  // carrying their cell's value: the same field, as point data.
  vtkNew<vtkPointDataToCellData> toCells;
  toCells->SetInputData(grid);
  toCells->Update();
  auto cellGrid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  cellGrid->ShallowCopy(toCells->GetOutput());
  cellGrid->GetPointData()->Initialize();
  cellGrid->GetCellData()->SetActiveScalars("density");
  vtkNew<vtkShrinkFilter> explode; // one set of points per cell, cells in order
  explode->SetShrinkFactor(1.0);
  explode->SetInputData(cellGrid);
  explode->Update();
  auto pointGrid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  pointGrid->DeepCopy(explode->GetOutput());
  vtkDataArray* cellDensity = pointGrid->GetCellData()->GetArray("density");
  vtkNew<vtkDoubleArray> pointDensity;
  pointDensity->SetName("density");
  pointDensity->SetNumberOfTuples(pointGrid->GetNumberOfPoints());
  // (A degenerate cell leaves a point unused: give it a value in range.)
  pointDensity->Fill(cellDensity->GetRange()[0]);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < pointGrid->GetNumberOfCells(); ++c)
  {
    pointGrid->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      pointDensity->SetValue(ids->GetId(k), cellDensity->GetTuple1(c));
    }
  }
  pointGrid->GetCellData()->Initialize();
  pointGrid->GetPointData()->Initialize();
  pointGrid->GetPointData()->SetScalars(pointDensity);

  // Same seed: the same cells draw the same random numbers, so the images
  // differ only where the point path's rounding moves a particle: its
  // interpolated scalar is constant only up to float error, so ds is not
  // exactly 0 and, above the limit's switch width (1e-3 of a table entry
  // when this was written; one entry now), takes the difference quotient. Another seed gives the noise level. (At
  // LR = 256 the cell variant is the closer to the reference: see
  // TestStochasticMapperBehaviour, "cell data".)
  std::vector<float> images[3];
  for (int g = 0; g < 3; ++g)
  {
    spt::test::MapperView view(
      g == 1 ? pointGrid.GetPointer() : cellGrid.GetPointer(), 8, g < 2 ? 4 : 5);
    view.Window->Render();
    images[g] = spt::test::EnsembleOf(view.Mapper);
    Expect(Has(view.Mapper, "SPT_CELL_SCALARS") == (g != 1),
      g == 1 ? "the point variant for point scalars" : "the cell variant for cell scalars");
  }
  const double rmse = ColorRMSE(images[0], images[1]), noise = ColorRMSE(images[0], images[2]);
  std::cout << "cell variant: colour RMSE against the same cells as point data " << rmse
            << ", against another seed " << noise << " (LR = 8)\n";
  Expect(rmse < 0.2 * noise,
    "the cell variant to render the point variant's image (RMSE < 1/5 of the noise)");
}

void TestMultiVolumeVariant(vtkUnstructuredGrid* grid)
{
  spt::test::MapperView view(grid, 2);
  view.Window->Render();
  Expect(!Has(view.Mapper, "SPT_MULTI_VOLUME"), "the one-volume variant for one volume");
  // The same mapper, two ports, through a vtkStochasticMultiVolume.
  vtkVolume* volume = view.Volume();
  vtkNew<vtkVolume> second;
  second->SetProperty(volume->GetProperty());
  second->SetPosition(0.2 * grid->GetLength(), 0.0, 0.0);
  vtkNew<vtkStochasticMultiVolume> both;
  both->SetMapper(view.Mapper);
  both->SetVolume(volume, 0);
  both->SetVolume(second, 1);
  view.Mapper->SetInputDataObject(1, grid);
  view.Renderer->RemoveVolume(volume);
  view.Renderer->AddVolume(both);
  view.Window->Render();
  Expect(Has(view.Mapper, "SPT_MULTI_VOLUME"), "the several-volume variant for two ports");
  view.Mapper->RemoveAllInputConnections(1);
  view.Window->Render();
  Expect(!Has(view.Mapper, "SPT_MULTI_VOLUME"), "the one-volume variant once port 1 is gone");
}

void TestSerialControllerIsSerial(vtkUnstructuredGrid* grid)
{
  spt::test::MapperView view(grid, 4, 5);
  view.Mapper->ProgressiveRefinementOff();
  view.Window->Render();
  const std::string serialDefines = OpenGL(view.Mapper)->GetShaderDefines();
  const std::vector<float> serial = spt::test::EnsembleOf(view.Mapper);
  vtkNew<vtkDummyController> one;
  view.Mapper->SetController(one);
  view.Mapper->SetParallelCompositing(vtkStochasticTetrahedraMapper::PerRepetition);
  view.Window->Render();
  Expect(OpenGL(view.Mapper)->GetShaderDefines() == serialDefines &&
      !Has(view.Mapper, "SPT_MULTI_VOLUME"),
    "a one-process controller: the serial shader variant");
  Expect(view.Mapper->GetCompositedBytes() == 0, "a one-process controller composites nothing");
  Expect(!serial.empty() && spt::test::EnsembleOf(view.Mapper) == serial,
    "a one-process controller: the serial image");
  view.Mapper->SetController(nullptr);
}

/// The window's pixels, from its back buffer, as the last render left them.
std::vector<unsigned char> Pixels(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  capture->ShouldRerenderOff(); // what the last render left
  capture->Update();
  auto* pixels =
    vtkUnsignedCharArray::SafeDownCast(capture->GetOutput()->GetPointData()->GetScalars());
  return std::vector<unsigned char>(
    pixels->GetPointer(0), pixels->GetPointer(0) + pixels->GetNumberOfValues());
}

void TestSingleRepetition(vtkUnstructuredGrid* grid)
{
  std::vector<float> ensembles[2];
  std::vector<unsigned char> pixels[2];
  vtkIdType passes[2] = { -1, -1 };
  for (int accumulated = 0; accumulated < 2; ++accumulated)
  {
    // Progressive refinement on keeps a sum to add to: the accumulated path.
    spt::test::MapperView view(grid, 1, 21);
    view.Mapper->SetProgressiveRefinement(accumulated == 1);
    view.Window->Render();
    ensembles[accumulated] = spt::test::EnsembleOf(view.Mapper);
    pixels[accumulated] = Pixels(view.Window);
    passes[accumulated] = OpenGL(view.Mapper)->GetNumberOfAccumulationPasses();
    if (accumulated == 0)
    {
      // Switched on, progressive refinement starts a sum: nothing to add to.
      view.Mapper->ProgressiveRefinementOn();
      view.Window->Render();
      Expect(view.Mapper->GetAccumulatedRepetitionCount() == 1 &&
          spt::test::EnsembleOf(view.Mapper) == ensembles[0],
        "a restart, to the same image, when progressive refinement follows a direct frame");
      view.Mapper->ProgressiveRefinementOff();
      view.Mapper->SetRepetitionCount(2); // two repetitions need the sum again
      view.Window->Render();
      Expect(OpenGL(view.Mapper)->GetNumberOfAccumulationPasses() == 3,
        "two accumulation passes for LR = 2 (after one for the restart)");
    }
  }
  std::cout << "LR = 1: accumulation passes " << passes[0] << " direct, " << passes[1]
            << " through the sum; ensemble RMSE "
            << ColorRMSE(ensembles[0], ensembles[1]) << "\n";
  Expect(passes[0] == 0 && passes[1] == 1,
    "no accumulation pass for LR = 1 without progressive refinement (one with it)");
  Expect(!ensembles[0].empty() && ensembles[0] == ensembles[1],
    "the same ensemble with and without the accumulation pass");
  const bool lit =
    std::any_of(pixels[0].begin(), pixels[0].end(), [](unsigned char v) { return v > 0; });
  Expect(lit && pixels[0] == pixels[1],
    "the same (non-black) window pixels with and without the accumulation pass");
}

/// The OpenGL mapper with its passes over the whole viewport, as before
/// they were scissored: what the scissored image must equal.
class WholeViewportMapper : public vtkOpenGLStochasticTetrahedraMapper
{
public:
  static WholeViewportMapper* New();
  vtkTypeMacro(WholeViewportMapper, vtkOpenGLStochasticTetrahedraMapper);

protected:
  void ComputeScreenRegion(vtkRenderer*, int width, int height, int region[4]) override
  {
    region[0] = region[1] = 0;
    region[2] = width;
    region[3] = height;
  }
};
vtkStandardNewMacro(WholeViewportMapper);

void TestScreenRegion(vtkUnstructuredGrid* grid, int estimator)
{
  std::vector<float> ensembles[2];
  std::vector<unsigned char> pixels[2];
  int region[2][4];
  for (int whole = 0; whole < 2; ++whole)
  {
    spt::test::MapperView view(grid, 4, 8);
    view.Mapper->SetEstimator(estimator);
    if (whole)
    {
      vtkNew<WholeViewportMapper> mapper;
      mapper->SetEstimator(estimator);
      mapper->SetRepetitionCount(4);
      mapper->SetSeed(8);
      mapper->SetInputData(grid);
      view.Volume()->SetMapper(mapper);
      view.Mapper = mapper.GetPointer();
    }
    view.Renderer->GetActiveCamera()->Dolly(0.5); // spx at half its size
    view.Renderer->ResetCameraClippingRange();
    view.Window->Render();
    ensembles[whole] = spt::test::EnsembleOf(view.Mapper);
    pixels[whole] = Pixels(view.Window);
    OpenGL(view.Mapper)->GetScreenRegion(region[whole]);
    if (!whole)
    {
      // The camera inside the volume: its box crosses the near plane.
      vtkSmartPointer<vtkRenderer> inside = view.Renderer;
      double centre[3];
      grid->GetCenter(centre);
      inside->GetActiveCamera()->SetPosition(centre);
      inside->GetActiveCamera()->SetFocalPoint(centre[0] + 1.0, centre[1], centre[2]);
      inside->ResetCameraClippingRange();
      view.Window->Render();
      int around[4];
      OpenGL(view.Mapper)->GetScreenRegion(around);
      Expect(around[0] == 0 && around[1] == 0 && around[2] == 64 && around[3] == 64,
        "the whole viewport as region with the camera inside the volume");
    }
  }
  const int* r = region[0];
  std::cout << "screen region of spx at half size: [" << r[0] << ", " << r[2] << ") x [" << r[1]
            << ", " << r[3] << ") of 64 x 64\n";
  Expect(r[0] > 0 && r[1] > 0 && r[2] < 64 && r[3] < 64 && r[2] - r[0] > 10,
    "a screen region inside the viewport for a distant volume");
  bool outsideDark = !ensembles[1].empty();
  for (int y = 0; y < 64; ++y)
  {
    for (int x = 0; x < 64; ++x)
    {
      const bool inside = x >= r[0] && x < r[2] && y >= r[1] && y < r[3];
      outsideDark &= inside || ensembles[1][4 * (64 * y + x) + 3] == 0.0f;
    }
  }
  Expect(outsideDark, "no particle outside the region over the whole viewport");
  Expect(!ensembles[0].empty() && ensembles[0] == ensembles[1] && pixels[0] == pixels[1],
    "the same ensemble and pixels scissored to the region as over the whole viewport");
}

void TestOpaqueDepthInSecondViewport(vtkUnstructuredGrid* grid)
{
  // Two viewports side by side, each with a cube inside the volume: the
  // right one's depth is copied from x = 64 on, under VTK's scissor.
  spt::test::SideBySideViews views(grid);
  for (const auto& half : views.Renderers)
  {
    half->AddActor(Cube(grid->GetCenter(), 0.3 * grid->GetLength()));
  }
  views.Window->Render();
  const std::vector<float> left = spt::test::EnsembleOf(views.Mappers[0]),
                           right = spt::test::EnsembleOf(views.Mappers[1]);
  // (A few cube-edge pixels may round differently at another window x.)
  const double rmse = ColorRMSE(left, right);
  std::cout << "two viewports with a cube each: colour RMSE between them " << rmse << "\n";
  Expect(Has(views.Mappers[1], "SPT_OPAQUE_DEPTH") && rmse < 1e-3,
    "the same ensemble in both viewports, each cut by its cube (RMSE < 1e-3)");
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

/// Specializations off, one at a time (the benchmark's general path): each
/// does the work it otherwise saves and draws the same image, same seed;
/// without culling every cell is drawn (so other random numbers: the image
/// is only checked to be there).
void TestGeneralPath(vtkUnstructuredGrid* grid)
{
  using Mapper = vtkOpenGLStochasticTetrahedraMapper;
  spt::test::MapperView view(grid, 1, 3);
  auto* mapper = Mapper::SafeDownCast(view.Mapper);
  if (!mapper)
  {
    Expect(false, "the OpenGL mapper from the factory");
    return;
  }
  mapper->ProgressiveRefinementOff();
  // Density below the middle transparent (cells to cull), the volume small
  // on screen (a region to scissor to).
  double range[2];
  grid->GetPointData()->GetArray("density")->GetRange(range);
  vtkPiecewiseFunction* opacity = view.Property()->GetScalarOpacity();
  opacity->RemoveAllPoints();
  opacity->AddPoint(range[0], 0.0);
  opacity->AddPoint(0.5 * (range[0] + range[1]), 0.0);
  opacity->AddPoint(range[1], 0.8);
  view.Renderer->GetActiveCamera()->Dolly(0.5);
  view.Renderer->ResetCameraClippingRange();
  struct Frame
  {
    std::vector<float> Image;
    vtkIdType Drawn, Passes, Uploads;
    int Region[4];
    std::string Defines;
  };
  auto render = [&](int specializations) {
    mapper->SetSpecializations(specializations);
    view.Window->Render();
    const vtkIdType passes = mapper->GetNumberOfAccumulationPasses();
    const vtkIdType uploads = mapper->GetNumberOfCellUploads() + mapper->GetNumberOfTableUploads();
    view.Window->Render(); // the same frame again: what a still camera costs
    Frame frame;
    frame.Image = spt::test::EnsembleOf(mapper);
    frame.Drawn = mapper->GetNumberOfDrawnCells();
    frame.Passes = mapper->GetNumberOfAccumulationPasses() - passes;
    frame.Uploads = mapper->GetNumberOfCellUploads() + mapper->GetNumberOfTableUploads() - uploads;
    mapper->GetScreenRegion(frame.Region);
    frame.Defines = mapper->GetShaderDefines();
    return frame;
  };
  auto same = [](const Frame& a, const Frame& b) {
    return !a.Image.empty() && a.Image.size() == b.Image.size() &&
      spt::CompareImages(a.Image.data(), b.Image.data(), a.Image.size() / 4).ColorRMSE(false) < 1e-5;
  };
  const Frame special = render(Mapper::AllSpecializations);
  Expect(special.Drawn < grid->GetNumberOfCells() && special.Passes == 0 && special.Uploads == 0 &&
      special.Region[2] - special.Region[0] < 64 &&
      special.Defines.find("SPT_OPAQUE_DEPTH") == std::string::npos,
    "the specialized path: cells culled, no pass, no upload, a region, no opaque depth");

  const Frame unculled = render(Mapper::AllSpecializations & ~Mapper::CullTransparentCells);
  Expect(unculled.Drawn > special.Drawn &&
      std::any_of(unculled.Image.begin(), unculled.Image.end(), [](float v) { return v > 0.05f; }),
    "without culling: every cell drawn");
  const Frame general = render(Mapper::AllSpecializations & ~Mapper::ShaderVariants);
  Expect(same(general, special) && general.Defines.find("SPT_OPAQUE_DEPTH") != std::string::npos &&
      general.Defines.find("SPT_MULTI_VOLUME") != std::string::npos,
    "without shader variants: the general program, the same image");
  const Frame summed = render(Mapper::AllSpecializations & ~Mapper::DirectSingleRepetition);
  Expect(same(summed, special) && summed.Passes == 1,
    "without the direct single repetition: an accumulation pass, the same image");
  const Frame whole = render(Mapper::AllSpecializations & ~Mapper::ScreenRegion);
  Expect(same(whole, special) && whole.Region[0] == 0 && whole.Region[2] == 64 &&
      whole.Region[1] == 0 && whole.Region[3] == 64,
    "without the screen region: the whole viewport, the same image");
  const Frame uncached = render(Mapper::AllSpecializations & ~Mapper::UploadCache);
  Expect(same(uncached, special) && uncached.Uploads >= 2,
    "without the upload cache: cells and tables uploaded every frame, the same image");
  // Re-uploading the same content is no change: refinement goes on.
  mapper->ProgressiveRefinementOn();
  mapper->SetRepetitionCount(2);
  view.Window->Render();
  const int before = mapper->GetAccumulatedRepetitionCount();
  view.Window->Render();
  Expect(mapper->GetAccumulatedRepetitionCount() == before + 2,
    "without the upload cache: progressive refinement still accumulates");
}
}

int TestStochasticMapperSpecialization(int argc, char* argv[])
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = spt::test::ReadDataset(argc, argv, "spx.vtu");
  if (!grid)
  {
    return EXIT_FAILURE;
  }
  TestOpaqueDepthVariant(grid);
  TestCellScalarVariant(grid);
  TestClipPlaneVariant(grid);
  TestPointNormalsVariant(grid);
  TestMultiVolumeVariant(grid);
  TestSingleRepetition(grid);
  TestScreenRegion(grid, vtkStochasticTetrahedraMapper::StratifiedCoverage);
  TestScreenRegion(grid, vtkStochasticTetrahedraMapper::TrackLength);
  TestOpaqueDepthInSecondViewport(grid);
  TestRasterLimit(grid);
  TestGeneralPath(grid);
  spt::test::TestTranslucentSurfaceSpecialization(grid, Expect);
  TestSerialControllerIsSerial(grid);
  return Expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
