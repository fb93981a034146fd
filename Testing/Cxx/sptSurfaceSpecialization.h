/**
 * @file sptSurfaceSpecialization.h
 * @brief The specialization test's translucent-surface part: a
 *        scene without translucent actors runs no surface pass and no
 *        surface shader, and the cells' shader is the same with or without
 *        them; with them, no pass of their own (they are drawn in the
 *        repetitions' and the coverage pass's), only the features the scene
 *        needs in their shader, and no upload when only the camera moves.
 *        (Called from TestStochasticMapperSpecialization.)
 */
#ifndef sptSurfaceSpecialization_h
#define sptSurfaceSpecialization_h

#include "sptMapperView.h"

#include "vtkActor.h"
#include "vtkOpenGLStochasticTetrahedraMapper.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"

#include <string>

namespace spt
{
namespace test
{
inline void TestTranslucentSurfaceSpecialization(vtkUnstructuredGrid* grid, Expectations& expect)
{
  MapperView view(grid, 4, 3);
  view.Mapper->ProgressiveRefinementOff();
  auto* gl = vtkOpenGLStochasticTetrahedraMapper::SafeDownCast(view.Mapper);
  if (!gl)
  {
    expect(false, "the OpenGL mapper");
    return;
  }
  view.Window->Render();
  const std::string cellsWithout = gl->GetShaderDefines();
  const vtkIdType coverage = gl->GetNumberOfCoveragePasses();
  const vtkIdType accumulations = gl->GetNumberOfAccumulationPasses();
  expect(gl->GetNumberOfSurfaceDraws() == 0 && gl->GetSurfaceShaderDefines().empty() &&
      gl->GetNumberOfSurfaceUploads() == 0 && gl->GetNumberOfDrawnTriangles() == 0,
    "no surface pass, shader or upload without translucent actors");
  const vtkIdType bytesWithout = gl->GetGPUMemoryInBytes();

  // A plane of opacity 0.4 through the volume's centre, facing the camera.
  vtkCamera* camera = view.Renderer->GetActiveCamera();
  vtkNew<vtkPlaneSource> source;
  source->SetCenter(grid->GetCenter());
  source->SetNormal(camera->GetDirectionOfProjection());
  source->Update();
  vtkNew<vtkPolyDataMapper> polyMapper;
  polyMapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkActor> plane;
  plane->SetMapper(polyMapper);
  plane->SetScale(grid->GetLength());
  plane->GetProperty()->SetOpacity(0.4);
  plane->GetProperty()->LightingOff();
  view.Mapper->AddTranslucentActor(plane);
  view.Window->Render();
  expect(gl->GetShaderDefines() == cellsWithout,
    "the cells' shader the same with translucent actors (no surface code in it)");
  expect(gl->GetNumberOfCoveragePasses() == coverage + 1 &&
      gl->GetNumberOfAccumulationPasses() == accumulations + 4,
    "no pass of the surfaces' own: one coverage pass and four repetitions per frame");
  expect(gl->GetNumberOfSurfaceDraws() == 5,
    "the surfaces drawn once in each repetition and in the coverage pass");
  expect(gl->GetSurfaceShaderDefines() == "#define SPT_STRATIFIED\n",
    "the surface shader with the stratified numbers only (no opaque geometry)");
  expect(gl->GetGPUMemoryInBytes() == bytesWithout + 2 * 3 * 7 * 4,
    "the plane's two triangles counted in the GPU memory (7 floats a vertex)");
  camera->Azimuth(5.0);
  view.Window->Render();
  expect(gl->GetNumberOfSurfaceUploads() == 1, "no surface upload when only the camera moves");

  // Plain numbers, and opaque geometry: the surface shader follows.
  view.Mapper->SetEstimatorToPlain();
  vtkNew<vtkPolyDataMapper> opaqueMapper;
  opaqueMapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkActor> opaque;
  opaque->SetMapper(opaqueMapper);
  opaque->SetPosition(1e3 * grid->GetLength(), 0.0, 0.0); // off screen, still opaque geometry
  view.Renderer->AddActor(opaque);
  view.Window->Render();
  expect(gl->GetSurfaceShaderDefines() == "#define SPT_OPAQUE_DEPTH\n",
    "the surface shader with the opaque-depth test and plain numbers");
  view.Renderer->RemoveActor(opaque);

  // Gone again: no surface pass.
  view.Mapper->RemoveAllTranslucentActors();
  const vtkIdType draws = gl->GetNumberOfSurfaceDraws();
  view.Window->Render();
  expect(gl->GetNumberOfSurfaceDraws() == draws && gl->GetNumberOfDrawnTriangles() == 0,
    "no surface draw once the translucent actors are removed");
}
}
}

#endif
