/**
 * @class   vtkOpenGLStochasticTetrahedraMapper
 * @brief   OpenGL2 implementation of vtkStochasticTetrahedraMapper.
 *
 * Returned by vtkStochasticTetrahedraMapper::New() through VTK's object
 * factory once SPT::RenderingStochasticOpenGL2 is loaded.
 *
 * @note This first version validates its input and reports that the GPU path
 * is not yet implemented; it draws nothing.
 *
 * @sa vtkStochasticTetrahedraMapper
 */
#ifndef vtkOpenGLStochasticTetrahedraMapper_h
#define vtkOpenGLStochasticTetrahedraMapper_h

#include "sptRenderingStochasticOpenGL2Module.h" // For export macro
#include "vtkStochasticTetrahedraMapper.h"

class SPTRENDERINGSTOCHASTICOPENGL2_EXPORT vtkOpenGLStochasticTetrahedraMapper
  : public vtkStochasticTetrahedraMapper
{
public:
  static vtkOpenGLStochasticTetrahedraMapper* New();
  vtkTypeMacro(vtkOpenGLStochasticTetrahedraMapper, vtkStochasticTetrahedraMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(vtkRenderer* renderer, vtkVolume* volume) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkOpenGLStochasticTetrahedraMapper();
  ~vtkOpenGLStochasticTetrahedraMapper() override;

private:
  vtkOpenGLStochasticTetrahedraMapper(const vtkOpenGLStochasticTetrahedraMapper&) = delete;
  void operator=(const vtkOpenGLStochasticTetrahedraMapper&) = delete;
};

#endif
