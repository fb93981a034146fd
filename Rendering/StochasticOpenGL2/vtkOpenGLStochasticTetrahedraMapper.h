/**
 * @class   vtkOpenGLStochasticTetrahedraMapper
 * @brief   OpenGL2 implementation of vtkStochasticTetrahedraMapper.
 *
 * Returned by vtkStochasticTetrahedraMapper::New() through VTK's object
 * factory once SPT::RenderingStochasticOpenGL2 is loaded. Render() runs the
 * algorithm in the order it happens (design note: README, "The mapper"):
 *
 * 1. the input becomes tetrahedra and scalars (spt::BuildTetrahedralMesh,
 *    cached until the input or the array selection changes);
 * 2. the property becomes tables of S(s), sigma(s), c(s) (cached per property);
 * 3. the scene's opaque depth is captured;
 * 4. per repetition: every cell's back faces are rasterized, each fragment
 *    intersects its own ray with its cell and becomes a particle or not
 *    (sptStochasticTetrahedraFS.glsl), and the particles are added to a float sum;
 * 5. the mean is blended over the scene.
 *
 * GL objects live in spt::CellBuffers and spt::EnsembleBuffers and are freed
 * by ReleaseGraphicsResources().
 *
 * @sa vtkStochasticTetrahedraMapper
 */
#ifndef vtkOpenGLStochasticTetrahedraMapper_h
#define vtkOpenGLStochasticTetrahedraMapper_h

#include "sptRenderingStochasticOpenGL2Module.h" // For export macro
#include "vtkStochasticTetrahedraMapper.h"

#include <memory> // For the internals

class vtkCamera;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
namespace spt
{
struct ScalarSelection;
}

class SPTRENDERINGSTOCHASTICOPENGL2_EXPORT vtkOpenGLStochasticTetrahedraMapper
  : public vtkStochasticTetrahedraMapper
{
public:
  static vtkOpenGLStochasticTetrahedraMapper* New();
  vtkTypeMacro(vtkOpenGLStochasticTetrahedraMapper, vtkStochasticTetrahedraMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(vtkRenderer* renderer, vtkVolume* volume) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  bool GetEnsembleImage(vtkImageData* image) override;

  ///@{
  /**
   * Benchmark aid, off by default: draws the same proxy geometry (the same
   * vertex shader, draw calls, depth test and repetitions) with a trivial
   * fragment shader (a constant colour at gl_FragCoord's depth), so a frame
   * costs what rasterizing the cells alone costs: the lower bound a
   * repetition can reach. The image is meaningless while it is on.
   */
  vtkSetMacro(RasterLimitMode, bool);
  vtkGetMacro(RasterLimitMode, bool);
  vtkBooleanMacro(RasterLimitMode, bool);
  ///@}

  /**
   * Bytes of GPU memory this mapper holds, computed from the sizes it
   * allocated: every input's cell buffers (vertices, indices, the cell
   * texture) and transfer-function tables, and the ensemble buffers (opaque
   * depth, particle colour and depth, float sum) of the last viewport.
   * Shader programs and driver overhead are not counted. 0 before a render.
   */
  vtkIdType GetGPUMemoryInBytes();

  /**
   * Bytes of host memory the mapper keeps between renders: every input's
   * cached tetrahedral mesh (points, cell ids, scalars), its tables and its
   * per-cell visibility mask. 0 before a render.
   */
  vtkIdType GetHostMemoryInBytes();

protected:
  vtkOpenGLStochasticTetrahedraMapper();
  ~vtkOpenGLStochasticTetrahedraMapper() override;

private:
  vtkOpenGLStochasticTetrahedraMapper(const vtkOpenGLStochasticTetrahedraMapper&) = delete;
  void operator=(const vtkOpenGLStochasticTetrahedraMapper&) = delete;

  /// The array port shows: SelectInputScalarArray's, else the mapper's selection.
  spt::ScalarSelection SelectScalars(int port, vtkDataObject* input);

  /**
   * Collects the inputs volume shows (port 0 of a vtkVolume, every registered
   * port of a vtkMultiVolume) and builds their meshes; bad inputs are
   * reported and left out. False when nothing can be drawn.
   */
  bool PrepareVolumes(vtkVolume* volume);

  /// Tables and cells of the prepared inputs on the GPU (cached); false when none is left.
  bool UploadVolumes(vtkOpenGLRenderWindow* window);

  /// The shader variant for this mapper's settings and camera.
  vtkShaderProgram* ReadyProgram(vtkOpenGLRenderWindow* window, vtkCamera* camera);

  bool RasterLimitMode = false;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
