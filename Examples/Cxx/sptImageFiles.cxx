#include "sptImageFiles.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>

namespace spt
{
namespace
{
vtkDataArray* FindRGBA(vtkImageData* image)
{
  vtkDataArray* rgba = image->GetPointData()->GetArray("RGBA");
  if (!rgba)
  {
    rgba = image->GetPointData()->GetScalars();
  }
  return rgba && rgba->GetNumberOfComponents() == 4 ? rgba : nullptr;
}
}

//------------------------------------------------------------------------------
bool WriteRawImage(vtkImageData* image, const std::string& path, std::string& error)
{
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  if (writer->Write() != 1)
  {
    error = "could not write " + path;
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool WritePNGFromFloat(vtkImageData* image, const std::string& path, std::string& error)
{
  vtkDataArray* rgba = FindRGBA(image);
  if (!rgba)
  {
    error = "the image has no 4-component RGBA array";
    return false;
  }
  vtkNew<vtkImageData> bytes;
  bytes->SetExtent(image->GetExtent());
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(rgba->GetNumberOfTuples());
  for (vtkIdType p = 0; p < rgba->GetNumberOfTuples(); ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double v = std::min(std::max(rgba->GetComponent(p, c), 0.0), 1.0);
      rgb->SetValue(3 * p + c, static_cast<unsigned char>(std::lround(255.0 * v)));
    }
  }
  bytes->GetPointData()->SetScalars(rgb);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(bytes);
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    error = "could not write " + path;
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool ReadRawImage(const std::string& path, int& width, int& height, std::vector<float>& rgba,
  std::string& error)
{
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    error = "file not found: " + path;
    return false;
  }
  vtkNew<vtkXMLImageDataReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    error = path + " is not a VTK XML image (.vti)";
    return false;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  vtkDataArray* array = image ? FindRGBA(image) : nullptr;
  if (!array)
  {
    error = path + " has no 4-component RGBA point array";
    return false;
  }
  int dimensions[3];
  image->GetDimensions(dimensions);
  width = dimensions[0];
  height = dimensions[1];
  rgba.resize(static_cast<size_t>(array->GetNumberOfTuples()) * 4);
  for (vtkIdType p = 0; p < array->GetNumberOfTuples(); ++p)
  {
    for (int c = 0; c < 4; ++c)
    {
      rgba[4 * p + c] = static_cast<float>(array->GetComponent(p, c));
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool ReadImage(const std::string& path, int& width, int& height, std::vector<float>& rgba,
  std::string& error)
{
  if (vtksys::SystemTools::GetFilenameLastExtension(path) != ".png")
  {
    return ReadRawImage(path, width, height, rgba, error);
  }
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    error = "file not found: " + path;
    return false;
  }
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    error = path + " is not a PNG image";
    return false;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  vtkDataArray* values = image ? image->GetPointData()->GetScalars() : nullptr;
  const int components = values ? values->GetNumberOfComponents() : 0;
  if (components < 3)
  {
    error = path + " is not an RGB or RGBA PNG";
    return false;
  }
  int dimensions[3];
  image->GetDimensions(dimensions);
  width = dimensions[0];
  height = dimensions[1];
  rgba.resize(static_cast<size_t>(values->GetNumberOfTuples()) * 4);
  for (vtkIdType p = 0; p < values->GetNumberOfTuples(); ++p)
  {
    for (int c = 0; c < 4; ++c)
    {
      rgba[4 * p + c] =
        c < components ? static_cast<float>(values->GetComponent(p, c) / 255.0) : 1.0f;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool ReadMask(const std::string& path, int width, int height, std::vector<unsigned char>& mask,
  std::string& error)
{
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    error = "mask not found: " + path;
    return false;
  }
  vtkSmartPointer<vtkImageData> image;
  if (vtksys::SystemTools::GetFilenameLastExtension(path) == ".png")
  {
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    image = reader->GetOutput();
  }
  else
  {
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    image = reader->GetOutput();
  }
  vtkDataArray* values = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!values && image && image->GetPointData()->GetNumberOfArrays() > 0)
  {
    values = image->GetPointData()->GetArray(0);
  }
  int dimensions[3] = { 0, 0, 0 };
  if (image)
  {
    image->GetDimensions(dimensions);
  }
  if (!values || dimensions[0] != width || dimensions[1] != height)
  {
    error = "mask " + path + " must be a " + std::to_string(width) + " x " +
      std::to_string(height) + " image";
    return false;
  }
  mask.resize(static_cast<size_t>(width) * height);
  for (vtkIdType p = 0; p < values->GetNumberOfTuples(); ++p)
  {
    mask[p] = values->GetComponent(p, 0) != 0.0 ? 1 : 0;
  }
  return true;
}
}
