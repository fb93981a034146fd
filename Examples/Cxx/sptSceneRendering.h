/**
 * @file sptSceneRendering.h
 * @brief Render a vtkStochasticScene with one method, the same way for every
 *        command-line tool (spt-render, and the benchmark after it).
 *
 * Methods: `reference` (vtkStochasticReferenceRenderer, exact, CPU), `spt`
 * (vtkStochasticTetrahedraMapper; several volumes share one mapper and one
 * buffer through vtkStochasticMultiVolume), `vtk-pt` (VTK's
 * vtkProjectedTetrahedraMapper, one vtkVolume per scene volume, composited
 * per prop, as a VTK user would; it reads a transfer-function opacity as an
 * extinction per unit distance, docs/model.md section 2, so the scene hands it
 * the opacity converted to that convention: vtkStochasticScene::NewVolume),
 * `cpu-exact` (vtkExactTetrahedraMapper: the exact integral on the CPU, drawn
 * into the window; several volumes share one mapper as for spt).
 */
#ifndef sptSceneRendering_h
#define sptSceneRendering_h

#include "vtkImageData.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkStochasticReferenceRenderer;
class vtkStochasticScene;

namespace spt
{
enum class Method
{
  Reference,
  Stochastic,
  ProjectedTetrahedra,
  ExactCPU
};

struct RenderOptions
{
  spt::Method Method = Method::Reference;
  double Tolerance = 1e-6; ///< reference: absolute error per channel
  int Repetitions = 32;    ///< spt: LR
  int DepthMode = 0;       ///< spt: vtkStochasticTetrahedraMapper::DepthModes
  unsigned int Seed = 0;   ///< spt
  int Estimator = -1;      ///< spt: vtkStochasticTetrahedraMapper::Estimators; -1: the mapper's default
  bool Progress = true;    ///< progress line on stderr
  /// GPU methods: also make the float image (--raw). Without it nothing is read
  /// back but the 8-bit capture, and a scene with surfaces is not rendered a
  /// second time without its volumes.
  bool FloatImage = true;
};

struct RenderedImage
{
  vtkSmartPointer<vtkImageData> RGBA;  ///< float "RGBA", docs/scene-format.md's --raw
  vtkSmartPointer<vtkImageData> Bytes; ///< GPU methods: the window as captured (8-bit RGB)
  /// Wall time of the whole rendering the user waits for: for the GPU methods
  /// the window and its context, uploads, every window render (warm-up
  /// included), the read-back and closing the window; for the reference its
  /// ray integration.
  double Seconds = 0.0;
  int WindowRenders = 0; ///< GPU methods: how many times the window rendered
};

bool ParseMethod(const std::string& name, Method& method);
bool ParseDepthMode(const std::string& name, int& mode);
/// The valid --estimator names, comma separated (as the mapper spells them).
std::string EstimatorNames();
const char* MethodName(Method method);

/// Gives reference the scene's volumes (all, or only volume `only`), surfaces,
/// camera, size and background.
void ConfigureReference(vtkStochasticScene* scene, vtkStochasticReferenceRenderer* reference,
  int only = -1);

/// Renders the scene at its size; false with error on failure.
bool RenderScene(vtkStochasticScene* scene, const RenderOptions& options, RenderedImage& image,
  std::string& error);

/// Writes the 8-bit PNG: the window capture for GPU methods, else the rounded float image.
bool WritePNG(const RenderedImage& image, const std::string& path, std::string& error);
}

#endif
