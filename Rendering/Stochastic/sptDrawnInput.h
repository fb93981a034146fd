/**
 * @file sptDrawnInput.h
 * @brief An input a tetrahedra mapper draws this frame: its port and the
 *        vtkVolume that shows it (vtkTetrahedraVolumeMapper::ResolveDrawnInputs).
 */
#ifndef sptDrawnInput_h
#define sptDrawnInput_h

class vtkVolume;

namespace spt
{
struct DrawnInput
{
  int Port;
  vtkVolume* Volume;  ///< gives the property and the matrix
  bool InMultiVolume; ///< shown by a vtkMultiVolume: messages name the port
};
}

#endif
