#include "sptBenchResample.h"

#include "vtkStochasticScene.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkPlaneCollection.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiVolume.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkResampleToImage.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace spt
{
namespace
{
/// Volume v's property for the ray caster: the same colours, opacity, unit
/// distance, shading and gradient opacity, and zero opacity from the
/// sentinel up to just below lo.
vtkSmartPointer<vtkVolumeProperty> SentinelProperty(
  vtkVolumeProperty* original, double sentinel, double lo)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> colour;
  colour->DeepCopy(original->GetRGBTransferFunction());
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->DeepCopy(original->GetScalarOpacity());
  // Below lo nothing of the volume exists; opacity 0 there, then the
  // function's own value from lo on (it clamps to its first point).
  const double first = opacity->GetValue(lo);
  opacity->AddPoint(sentinel, 0.0);
  // The step to lo over 1e-3 of the gap: VTK sizes its opacity table by the
  // smallest point spacing (1e-6 asked for a million entries).
  opacity->AddPoint(lo - 1e-3 * (lo - sentinel), 0.0);
  opacity->AddPoint(lo, first);
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(original->GetScalarOpacityUnitDistance());
  property->SetInterpolationTypeToLinear();
  // Shading and gradient opacity as the scene gives them, so that the row
  // compares like with like: the ray caster takes its normals and gradient
  // magnitudes from the resampled image (and scales each sample's alpha by
  // the gradient opacity, where the model scales the extinction).
  property->SetShade(original->GetShade());
  property->SetAmbient(original->GetAmbient());
  property->SetDiffuse(original->GetDiffuse());
  property->SetSpecular(original->GetSpecular());
  property->SetSpecularPower(original->GetSpecularPower());
  if (original->HasGradientOpacity() && !original->GetDisableGradientOpacity())
  {
    vtkNew<vtkPiecewiseFunction> gradientOpacity;
    gradientOpacity->DeepCopy(original->GetStoredGradientOpacity());
    property->SetGradientOpacity(gradientOpacity);
  }
  return property;
}
}

//------------------------------------------------------------------------------
bool ResampleScene(vtkStochasticScene* scene, const std::vector<vtkUnstructuredGrid*>& grids,
  const int dimensions[3], ResampledScene& out, std::string& error)
{
  out = ResampledScene();
  std::copy(dimensions, dimensions + 3, out.Dimensions);
  double smallestSpacing = VTK_DOUBLE_MAX;
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  for (int v = 0; v < scene->GetNumberOfVolumes(); ++v)
  {
    vtkNew<vtkResampleToImage> resample;
    resample->SetInputDataObject(grids[v]);
    resample->UseInputBoundsOn();
    resample->SetSamplingDimensions(dimensions[0], dimensions[1], dimensions[2]);
    resample->Update();
    vtkImageData* image = resample->GetOutput();
    const char* name = scene->GetVolumeArrayName(v);
    // Cell arrays are probed into point arrays of the same name.
    vtkDataArray* values = image->GetPointData()->GetArray(name);
    vtkDataArray* mask = image->GetPointData()->GetArray(resample->GetMaskArrayName());
    if (!values || !mask)
    {
      error = std::string("vtk-resample: no array '") + name + "' or no valid-point mask after "
                                                              "vtkResampleToImage";
      return false;
    }
    // One float scalar per point: the scene's component, or the magnitude.
    const int component = scene->GetVolumeComponent(v);
    const vtkIdType count = values->GetNumberOfTuples();
    vtkNew<vtkFloatArray> scalar;
    scalar->SetName("scalar");
    scalar->SetNumberOfTuples(count);
    double lo = VTK_DOUBLE_MAX, hi = -VTK_DOUBLE_MAX;
    for (vtkIdType p = 0; p < count; ++p)
    {
      double s = 0.0;
      if (values->GetNumberOfComponents() == 1 || component >= 0)
      {
        s = values->GetComponent(p, values->GetNumberOfComponents() == 1 ? 0 : component);
      }
      else
      {
        for (int c = 0; c < values->GetNumberOfComponents(); ++c)
        {
          s += values->GetComponent(p, c) * values->GetComponent(p, c);
        }
        s = std::sqrt(s);
      }
      scalar->SetValue(p, static_cast<float>(s));
      if (mask->GetComponent(p, 0) != 0.0)
      {
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
    }
    if (lo > hi)
    {
      error = "vtk-resample: no sample of volume " + std::to_string(v) + " lies inside its mesh";
      return false;
    }
    vtkVolumeProperty* original = scene->GetVolumeProperty(v);
    double range[2];
    original->GetScalarOpacity()->GetRange(range);
    lo = std::min(lo, range[0]);
    hi = std::max(hi, range[1]);
    const double sentinel = lo - std::max(hi - lo, 1e-6);
    for (vtkIdType p = 0; p < count; ++p)
    {
      if (mask->GetComponent(p, 0) == 0.0)
      {
        scalar->SetValue(p, static_cast<float>(sentinel));
      }
    }
    // A fresh image holding only the scalar: nothing else for the mapper to pick.
    auto clean = vtkSmartPointer<vtkImageData>::New();
    clean->CopyStructure(image);
    clean->GetPointData()->SetScalars(scalar);
    out.Images.push_back(clean);
    out.Properties.push_back(SentinelProperty(original, sentinel, lo));
    const double* spacing = clean->GetSpacing();
    smallestSpacing = std::min({ smallestSpacing, spacing[0], spacing[1], spacing[2] });
  }
  timer->StopTimer();
  out.Seconds = timer->GetElapsedTime();
  out.SampleDistance = 0.5 * smallestSpacing;
  return true;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkGPUVolumeRayCastMapper> AddRayCastVolumes(
  vtkStochasticScene* scene, const ResampledScene& resampled, vtkRenderer* renderer)
{
  auto mapper = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
  mapper->AutoAdjustSampleDistancesOff();
  mapper->LockSampleDistanceToInputSpacingOff();
  mapper->UseJitteringOff();
  mapper->SetSampleDistance(static_cast<float>(resampled.SampleDistance));
  mapper->SetBlendModeToComposite();
  if (scene->GetClippingPlanes()->GetNumberOfItems() > 0)
  {
    mapper->SetClippingPlanes(scene->GetClippingPlanes()); // the scene's, as the others get
  }
  const int count = static_cast<int>(resampled.Images.size());
  std::vector<vtkSmartPointer<vtkVolume>> volumes;
  for (int v = 0; v < count; ++v)
  {
    auto volume = vtkSmartPointer<vtkVolume>::New();
    volume->SetProperty(resampled.Properties[v]);
    if (scene->GetVolumeMatrix(v))
    {
      volume->SetUserMatrix(scene->GetVolumeMatrix(v));
    }
    volumes.push_back(volume);
    mapper->SetInputDataObject(v, resampled.Images[v]);
  }
  if (count == 1)
  {
    volumes[0]->SetMapper(mapper);
    renderer->AddVolume(volumes[0]);
    return mapper;
  }
  // VTK 9.1's multi-volume mode of the GPU ray caster: one input port per
  // image, each vtkVolume giving its port's property and matrix.
  vtkNew<vtkMultiVolume> multi;
  for (int v = 0; v < count; ++v)
  {
    multi->SetVolume(volumes[v], v);
  }
  multi->SetMapper(mapper);
  renderer->AddVolume(multi);
  return mapper;
}

//------------------------------------------------------------------------------
std::string DescribeResampling(const ResampledScene& resampled)
{
  char text[160];
  std::snprintf(text, sizeof(text), "%dx%dx%d image%s, step %.4g, outside = sentinel",
    resampled.Dimensions[0], resampled.Dimensions[1], resampled.Dimensions[2],
    resampled.Images.size() > 1 ? "s, vtkMultiVolume" : "", resampled.SampleDistance);
  // What the ray caster was given (its own properties, not the scene's).
  std::string out = text;
  const bool shaded = std::any_of(resampled.Properties.begin(), resampled.Properties.end(),
    [](const vtkSmartPointer<vtkVolumeProperty>& p) { return p->GetShade() != 0; });
  const bool gradientOpacity = std::any_of(resampled.Properties.begin(),
    resampled.Properties.end(), [](const vtkSmartPointer<vtkVolumeProperty>& p) {
      return p->HasGradientOpacity() && !p->GetDisableGradientOpacity();
    });
  if (shaded || gradientOpacity)
  {
    out += std::string(", ") + (shaded ? "shaded" : "") + (shaded && gradientOpacity ? ", " : "") +
      (gradientOpacity ? "gradient opacity" : "");
  }
  return out;
}
}
