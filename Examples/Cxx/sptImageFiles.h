/**
 * @file sptImageFiles.h
 * @brief The image files of the command-line tools (docs/scene-format.md section 5):
 *        --raw .vti with the linear float "RGBA" point array, and 8-bit PNG.
 */
#ifndef sptImageFiles_h
#define sptImageFiles_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkImageData;

namespace spt
{
/// Writes image (with its "RGBA" float array) as VTK XML image data.
bool WriteRawImage(vtkImageData* image, const std::string& path, std::string& error);

/// Writes the RGB of a float RGBA image as an 8-bit PNG (rounded, clamped to [0, 1]).
bool WritePNGFromFloat(vtkImageData* image, const std::string& path, std::string& error);

/// Reads a --raw .vti; rgba receives width * height * 4 floats.
bool ReadRawImage(const std::string& path, int& width, int& height, std::vector<float>& rgba,
  std::string& error);

/// Reads a --raw .vti (ReadRawImage) or an 8-bit PNG (RGB / 255; alpha / 255
/// where the PNG has it, else 1), as spt-compare's TEST and REFERENCE.
bool ReadImage(const std::string& path, int& width, int& height, std::vector<float>& rgba,
  std::string& error);

/// Reads a mask: a .vti (first component of its scalars or first array) or a
/// .png (first channel); nonzero is inside.
bool ReadMask(const std::string& path, int width, int height, std::vector<unsigned char>& mask,
  std::string& error);
}

#endif
