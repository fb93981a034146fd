/**
 * @file sptTransferFunctionNodes.h
 * @brief VTK's transfer functions as piecewise-linear nodes, as VTK
 *        evaluates them (docs/model.md section 2).
 *
 * A function that is linear between its nodes (a vtkPiecewiseFunction with
 * midpoint 0.5 and sharpness below 0.01 on every interval and no log scale;
 * a vtkColorTransferFunction that, in addition, interpolates in RGB on a
 * linear scale) gives its own nodes, unchanged. Any other (colour spaces HSV,
 * Lab, CIEDE2000, Diverging, Step; other midpoints or sharpness; log scales)
 * is sampled through VTK's own evaluation (vtkPiecewiseFunction::GetValue,
 * vtkColorTransferFunction::GetTable, which GetColor and VTK's volume
 * mappers use) by spt::SamplePiecewiseLinear, within Tolerance per colour
 * channel and, for opacity, in extinction per unit distance
 * |ln(1 - a') - ln(1 - a)|, which bounds |a' - a| as well. The node scalars
 * and each interval's midpoint are breakpoints; a sharpness above 0.99 (a
 * step) puts VTK's switch, found to the double, among them. CIEDE2000, whose
 * colours VTK rounds to 8 bits and whose every GetTable call costs about
 * 0.1 s, is read from one dense GetTable, within one 8-bit step.
 */
#ifndef sptTransferFunctionNodes_h
#define sptTransferFunctionNodes_h

#include "sptStochasticModelModule.h" // For export macro

#include <array>
#include <cstddef>
#include <vector>

class vtkColorTransferFunction;
class vtkPiecewiseFunction;

namespace spt
{
/// How a function's nodes were read.
struct NodeReading
{
  bool Sampled = false;          ///< false: VTK's own nodes
  double LargestDeviation = 0.0; ///< measured at the sampler's test points
  bool WithinTolerance = true;
  std::size_t Nodes = 0;
};

/// The tolerance per channel (and in extinction per unit distance for opacity).
constexpr double TransferFunctionTolerance = 1.0 / 1024.0;

/// Whether VTK interpolates the function linearly between its nodes.
SPTSTOCHASTICMODEL_EXPORT bool IsLinearBetweenNodes(vtkPiecewiseFunction* function);
SPTSTOCHASTICMODEL_EXPORT bool IsLinearBetweenNodes(vtkColorTransferFunction* function);

/**
 * Nodes [s, value] of a piecewise function. asOpacity: the deviation is
 * measured in extinction, -ln(1 - a) with a clamped to [0, 1 - 1e-6] (the
 * scalar opacity); else in the value (a gray colour function).
 */
SPTSTOCHASTICMODEL_EXPORT std::vector<std::array<double, 2>> ReadPiecewiseNodes(
  vtkPiecewiseFunction* function, bool asOpacity, NodeReading& reading,
  double tolerance = TransferFunctionTolerance);

/**
 * Nodes [s, r, g, b] of a colour transfer function. With clamping on and a
 * below- or above-range colour in use, that colour holds outside the nodes:
 * one more node, one double beyond the first or last, carries it.
 */
SPTSTOCHASTICMODEL_EXPORT std::vector<std::array<double, 4>> ReadColorNodes(
  vtkColorTransferFunction* function, NodeReading& reading,
  double tolerance = TransferFunctionTolerance);
}

#endif
