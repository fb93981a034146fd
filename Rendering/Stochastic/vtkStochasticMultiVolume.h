/**
 * @class   vtkStochasticMultiVolume
 * @brief   A vtkMultiVolume for vtkStochasticTetrahedraMapper: several
 *          unstructured volumes, each with its own property and transform, in
 *          one shared stochastic buffer.
 *
 * Used exactly like vtkMultiVolume with vtkGPUVolumeRayCastMapper: the grids
 * go to the mapper's input ports, and SetVolume(volume, port) gives port's
 * property and matrix:
 *
 * @code
 * mapper->SetInputConnection(0, density->GetOutputPort());
 * mapper->SetInputConnection(1, pressure->GetOutputPort());
 * multiVolume->SetMapper(mapper);
 * multiVolume->SetVolume(densityVolume, 0);   // property + transform of port 0
 * multiVolume->SetVolume(pressureVolume, 1);
 * renderer->AddVolume(multiVolume);
 * @endcode
 *
 * It differs from vtkMultiVolume only in its bounds: VTK's class computes them
 * for vtkGPUVolumeRayCastMapper alone (and reports an error for any other
 * mapper); this one takes each port's bounds from the stochastic mapper and
 * transforms them by that port's volume matrix. The mapper also renders with
 * a plain vtkMultiVolume, but the renderer then gets no bounds for camera
 * resets and clipping ranges.
 *
 * @sa vtkStochasticTetrahedraMapper vtkMultiVolume
 */
#ifndef vtkStochasticMultiVolume_h
#define vtkStochasticMultiVolume_h

#include "sptRenderingStochasticModule.h" // For export macro
#include "vtkMultiVolume.h"

class SPTRENDERINGSTOCHASTIC_EXPORT vtkStochasticMultiVolume : public vtkMultiVolume
{
public:
  static vtkStochasticMultiVolume* New();
  vtkTypeMacro(vtkStochasticMultiVolume, vtkMultiVolume);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// World bounds of all registered volumes' inputs, each after its matrix.
  double* GetBounds() VTK_SIZEHINT(6) override;
  using Superclass::GetBounds;

  /// The volume registered for port, or nullptr (unlike GetVolume, no error).
  vtkVolume* FindVolumeOfPort(int port) { return this->FindVolume(port); }

protected:
  vtkStochasticMultiVolume();
  ~vtkStochasticMultiVolume() override;

private:
  vtkStochasticMultiVolume(const vtkStochasticMultiVolume&) = delete;
  void operator=(const vtkStochasticMultiVolume&) = delete;
};

#endif
