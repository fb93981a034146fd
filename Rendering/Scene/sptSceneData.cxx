#include "sptSceneData.h"

#include "sptSceneDescription.h"
#include "sptTransferFunction.h"

#include "vtkDataObject.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLGenericDataObjectReader.h"
#include "vtksys/SystemTools.hxx"

#include <vector>

namespace spt
{
//------------------------------------------------------------------------------
bool ApplySceneShading(const SceneVolume& volume, vtkVolumeProperty* property, std::string& error)
{
  property->SetShade(0, volume.Shade ? 1 : 0);
  property->SetAmbient(0, volume.Ambient);
  property->SetDiffuse(0, volume.Diffuse);
  property->SetSpecular(0, volume.Specular);
  property->SetSpecularPower(0, volume.SpecularPower);
  if (!volume.GradientOpacity.empty())
  {
    vtkNew<vtkPiecewiseFunction> gradientOpacity;
    for (const auto& node : volume.GradientOpacity)
    {
      gradientOpacity->AddPoint(node[0], node[1]);
    }
    property->SetGradientOpacity(0, gradientOpacity);
    property->SetDisableGradientOpacity(0, 0);
  }
  return true;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkVolumeProperty> NewExtinctionProperty(vtkVolumeProperty* property)
{
  spt::TransferFunction tf;
  std::string error, warning;
  auto converted = vtkSmartPointer<vtkVolumeProperty>::New();
  converted->DeepCopy(property);
  if (!tf.Build(property, error, warning) || tf.Breakpoints().empty())
  {
    return converted; // nothing to convert; the mapper reports what is wrong
  }
  std::vector<double> samples = tf.Breakpoints();
  const double low = samples.front(), high = samples.back();
  for (int i = 0; i <= 512; ++i)
  {
    samples.push_back(low + (high - low) * i / 512.0);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  for (double s : samples)
  {
    opacity->AddPoint(s, tf.Extinction(s) * tf.GetUnitDistance());
  }
  opacity->SetClamping(property->GetScalarOpacity()->GetClamping());
  converted->SetScalarOpacity(opacity);
  converted->SetScalarOpacityUnitDistance(tf.GetUnitDistance());
  return converted;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkDataObject> ReadDataObject(const std::string& path, std::string& error)
{
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    error = "file not found: " + path;
    return nullptr;
  }
  const std::string extension = vtksys::SystemTools::GetFilenameLastExtension(path);
  vtkSmartPointer<vtkDataObject> data;
  if (extension == ".vtk")
  {
    vtkNew<vtkGenericDataObjectReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    data = reader->GetOutput();
  }
  else
  {
    vtkNew<vtkXMLGenericDataObjectReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    data = reader->GetOutput();
  }
  if (!data)
  {
    error = "cannot read " + path + " as a VTK dataset";
    return nullptr;
  }
  return data;
}
}
