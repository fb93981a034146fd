/**
 * @file sptBenchExact.h
 * @brief spt-bench's cpu-exact methods (vtkExactTetrahedraMapper): the
 *        one-thread baseline and the camera-move timings of the row's note
 *        (the scene's volumes are wired into the mapper as for spt, in
 *        sptBenchMethods.cxx).
 */
#ifndef sptBenchExact_h
#define sptBenchExact_h

#include <string>

class vtkExactTetrahedraMapper;
class vtkRenderWindow;
class vtkRenderer;

namespace spt
{
/// vtkSMPTools on one thread while it lives (when one is true); the count
/// it found afterwards (Initialize(0) does not restore it with TBB).
class OneThreadScope
{
public:
  explicit OneThreadScope(bool one);
  ~OneThreadScope();
  OneThreadScope(const OneThreadScope&) = delete;
  OneThreadScope& operator=(const OneThreadScope&) = delete;

private:
  int Before;
  bool Limited;
};

/**
 * After a first frame of first ms (cells built): a still frame after a
 * camera move (reusing the cells), and the move back while interacting with
 * half the first frame's time allotted; the row's note.
 */
std::string TimeExactCameraMoves(vtkRenderWindow* window, vtkRenderer* renderer,
  vtkExactTetrahedraMapper* mapper, double first);
}

#endif
