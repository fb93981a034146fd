/**
 * @class   vtkTetrahedraVolumeMapper
 * @brief   The inputs of the project's unstructured-grid volume mappers
 *          (vtkStochasticTetrahedraMapper, vtkExactTetrahedraMapper): up to
 *          16 volumes, each with its own array.
 *
 * Port 0 is the one volume a vtkVolume shows; ports 1... are the further
 * volumes of a vtkMultiVolume (use vtkStochasticMultiVolume, whose bounds
 * know these mappers): the volume on port p gives that input's property and
 * matrix. Every port accepts a vtkUnstructuredGridBase or a composite
 * dataset of them (vtkMultiBlockDataSet, vtkPartitionedDataSet(Collection))
 * shown with one property. Each port may show its own array
 * (SelectInputScalarArray); otherwise the mapper's ScalarMode, array
 * selection and ArrayComponent apply to every port.
 *
 * For subclasses: ResolveDrawnInputs() turns the vtkVolume being rendered
 * into the (port, vtkVolume) pairs to draw, GetScalarSelection() gives the
 * array each port shows, and ReportInput() reports what an input's
 * preparation found, in the same words for both mappers.
 *
 * @sa vtkStochasticTetrahedraMapper vtkExactTetrahedraMapper
 * vtkStochasticMultiVolume vtkUnstructuredGridVolumeMapper
 */
#ifndef vtkTetrahedraVolumeMapper_h
#define vtkTetrahedraVolumeMapper_h

#include "sptDrawnInput.h"                // For ResolveDrawnInputs
#include "sptRenderingStochasticModule.h" // For export macro
#include "vtkUnstructuredGridVolumeMapper.h"

#include <string> // For ReportInput
#include <vector> // For ResolveDrawnInputs

class vtkAlgorithm;
class vtkImageData;
namespace spt
{
struct HalfSpace;
struct ScalarSelection;
}

class SPTRENDERINGSTOCHASTIC_EXPORT vtkTetrahedraVolumeMapper
  : public vtkUnstructuredGridVolumeMapper
{
public:
  vtkTypeMacro(vtkTetrahedraVolumeMapper, vtkUnstructuredGridVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Input ports: the most volumes one vtkMultiVolume can show.
  enum
  {
    MaximumNumberOfInputs = 16
  };

  ///@{
  /// Component of a vector array to show; -1 (the default) shows the magnitude.
  vtkSetClampMacro(ArrayComponent, int, -1, VTK_INT_MAX);
  vtkGetMacro(ArrayComponent, int);
  ///@}

  ///@{
  /**
   * Shade with point normals: at a point of a cell the normal is the linear
   * interpolation of the vertices' gradients, a vertex's gradient the
   * volume-weighted mean of its cells' gradients. Off (the default): the
   * cell's own gradient, constant in a linear tetrahedron. Only a property
   * with Shade on uses it; the gradient opacity keeps the cell's gradient.
   * The exact mapper integrates it exactly; the stochastic mapper shades
   * each particle with the normal at its point, and takes the colour of the
   * analytic passes at one node per segment or piece (docs/model.md section 8).
   */
  vtkSetMacro(PointNormals, vtkTypeBool);
  vtkGetMacro(PointNormals, vtkTypeBool);
  vtkBooleanMacro(PointNormals, vtkTypeBool);
  ///@}

  /**
   * The array the input on port shows, when the ports of a vtkMultiVolume
   * differ: name, vtkDataObject::FIELD_ASSOCIATION_POINTS or _CELLS, and the
   * component of a vector array (-1: magnitude). The same as
   * SetInputArrayToProcess(port, port, 0, association, name), plus the
   * component. Ports without one use ScalarMode, the array selection and
   * ArrayComponent.
   */
  void SelectInputScalarArray(int port, const char* name, int association, int component = -1);

  /**
   * The last rendered image as a float RGBA vtkImageData (point array
   * "RGBA"): premultiplied colour, and alpha the coverage 1 - transmittance
   * (what was blended over the scene). False before the first render. The
   * stochastic mapper's is the ensemble's estimate over the renderer's
   * viewport, as its Estimator forms it; the exact mapper's the integral,
   * one pixel per block of a coarse interactive frame.
   */
  virtual bool GetLastImage(vtkImageData* image);

  /// Bounds of the input on port 0, composite inputs included.
  double* GetBounds() VTK_SIZEHINT(6) override;
  using Superclass::GetBounds;

  /// Bounds of the input on port (data coordinates); false when it has none.
  bool GetInputBounds(int port, double bounds[6]);

  /**
   * Bounds of the input on port of any algorithm (a dataset or a composite
   * of them); false when it has none. GetInputBounds for mappers that are
   * not of this class.
   */
  static bool ComputeInputBounds(vtkAlgorithm* algorithm, int port, double bounds[6]);

protected:
  vtkTetrahedraVolumeMapper();
  ~vtkTetrahedraVolumeMapper() override;

  /// Accepts vtkUnstructuredGridBase and composite datasets of them; ports > 0 optional.
  int FillInputPortInformation(int port, vtkInformation* info) override;

  /**
   * The array selected for port by SelectInputScalarArray (or
   * SetInputArrayToProcess(port, port, ...)): false when there is none.
   */
  bool GetInputScalarArray(int port, const char*& name, int& association, int& component);

  /**
   * The array port shows: SelectInputScalarArray's, else the mapper's own
   * selection read as VTK's mappers read it (ScalarMode, ArrayAccessMode,
   * ArrayName/ArrayId, ArrayComponent; point scalars if any, else cell
   * scalars). An array chosen by id is looked up on input's first dataset.
   */
  spt::ScalarSelection GetScalarSelection(int port, vtkDataObject* input);

  /// An input drawn this frame: its port and the vtkVolume that shows it.
  using DrawnInput = spt::DrawnInput;

  /**
   * The inputs volume shows: port 0 of a plain vtkVolume (a warning, once,
   * when other ports are connected), every connected port of a
   * vtkMultiVolume that has a volume for it (an error names a port without
   * one). The inputs of ports > 0 are updated (vtkVolume updates port 0).
   */
  std::vector<DrawnInput> ResolveDrawnInputs(vtkVolume* volume);

  /**
   * Reports what preparing input found: the warning, if any, and when it is
   * not ready, "Nothing is drawn for <port p | this volume>: <error>."
   */
  void ReportInput(
    const DrawnInput& input, bool ready, const std::string& error, const std::string& warning);

  /**
   * One warning (per mapper) when a drawn input is shaded and the renderer's
   * lights are not the one headlight the model lights with (several lights,
   * or one that is not a headlight): the image is lit by the camera's
   * headlight alone (sptShading.h).
   */
  void WarnUnmodelledLighting(vtkRenderer* renderer, const std::vector<DrawnInput>& inputs);

  /**
   * The half-spaces the mapper's clipping planes keep
   * (vtkAbstractMapper::SetClippingPlanes, world coordinates; (x - origin) .
   * normal >= 0 is kept, as VTK's volume mappers keep it). They clip the
   * volume of every input port alike. False, after an error naming the
   * plane, for more than 6 planes or a zero normal: nothing is drawn then.
   */
  bool GetClipHalfSpaces(std::vector<spt::HalfSpace>& planes);

  int ArrayComponent = -1;
  vtkTypeBool PointNormals = 0;
  /// Components set by SelectInputScalarArray; -1 (magnitude) by default.
  int InputComponents[MaximumNumberOfInputs];

private:
  vtkTetrahedraVolumeMapper(const vtkTetrahedraVolumeMapper&) = delete;
  void operator=(const vtkTetrahedraVolumeMapper&) = delete;

  bool WarnedPlainVolume = false;
  bool WarnedLighting = false;
};

#endif
