/**
 * @file sptEnsembleKey.h
 * @brief What the mapper's accumulated ensemble depends on: progressive
 *        refinement keeps adding repetitions while it stays equal, and
 *        restarts when any part of it changes.
 */
#ifndef sptEnsembleKey_h
#define sptEnsembleKey_h

#include "vtkType.h"

#include <algorithm>
#include <string>
#include <vector>

class vtkWindow;

namespace spt
{
/// What the accumulated ensemble depends on; any change restarts it.
/// (The repetition counts are not in it: changing them keeps accumulating.)
struct EnsembleKey
{
  std::string Settings;             // what of the mapper and the inputs changes the image
  std::vector<vtkMTimeType> Times;  // camera, and per volume its property
  std::vector<double> Matrices;     // per volume its matrix, by value
  int Viewport[4] = { 0, 0, 0, 0 };
  int Region[4] = { 0, 0, 0, 0 }; // the passes' scissor: outside it nothing is kept
  vtkWindow* Window = nullptr;

  bool operator==(const EnsembleKey& other) const
  {
    return this->Settings == other.Settings && this->Times == other.Times &&
      this->Matrices == other.Matrices &&
      std::equal(this->Viewport, this->Viewport + 4, other.Viewport) &&
      std::equal(this->Region, this->Region + 4, other.Region) &&
      this->Window == other.Window;
  }
};
}

#endif
