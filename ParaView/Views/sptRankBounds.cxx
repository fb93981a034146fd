#include "sptRankBounds.h"

#include "vtkMultiProcessController.h"

#include <algorithm>

namespace spt
{
//------------------------------------------------------------------------------
bool AnyBoxesOverlap(const std::vector<double>& boxes, double relative)
{
  const std::size_t count = boxes.size() / 6;
  auto empty = [&boxes](std::size_t i)
  {
    return boxes[6 * i] > boxes[6 * i + 1] || boxes[6 * i + 2] > boxes[6 * i + 3] ||
      boxes[6 * i + 4] > boxes[6 * i + 5];
  };
  double tolerance[3] = { 0.0, 0.0, 0.0 };
  for (int axis = 0; axis < 3; ++axis)
  {
    double low = 0.0, high = 0.0;
    bool any = false;
    for (std::size_t i = 0; i < count; ++i)
    {
      if (!empty(i))
      {
        low = any ? std::min(low, boxes[6 * i + 2 * axis]) : boxes[6 * i + 2 * axis];
        high = any ? std::max(high, boxes[6 * i + 2 * axis + 1]) : boxes[6 * i + 2 * axis + 1];
        any = true;
      }
    }
    tolerance[axis] = relative * (high - low);
  }
  for (std::size_t i = 0; i < count; ++i)
  {
    for (std::size_t j = i + 1; j < count; ++j)
    {
      if (empty(i) || empty(j))
      {
        continue;
      }
      bool overlap = true;
      for (int axis = 0; overlap && axis < 3; ++axis)
      {
        const double low = std::max(boxes[6 * i + 2 * axis], boxes[6 * j + 2 * axis]);
        const double high = std::min(boxes[6 * i + 2 * axis + 1], boxes[6 * j + 2 * axis + 1]);
        overlap = high - low > tolerance[axis];
      }
      if (overlap)
      {
        return true;
      }
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool RankBoundsOverlap(vtkMultiProcessController* controller, const double bounds[6])
{
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  if (ranks < 2)
  {
    return false;
  }
  double mine[6];
  std::copy(bounds, bounds + 6, mine);
  std::vector<double> all(6 * static_cast<std::size_t>(ranks));
  controller->AllGather(mine, all.data(), 6);
  return AnyBoxesOverlap(all);
}
}
