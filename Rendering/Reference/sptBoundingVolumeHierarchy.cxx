#include "sptBoundingVolumeHierarchy.h"

#include <limits>

namespace spt
{
namespace
{

BoundingVolumeHierarchy::Box EmptyBox()
{
  const double inf = std::numeric_limits<double>::infinity();
  return { inf, -inf, inf, -inf, inf, -inf };
}

void Grow(BoundingVolumeHierarchy::Box& box, const BoundingVolumeHierarchy::Box& other)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    box[2 * axis] = std::min(box[2 * axis], other[2 * axis]);
    box[2 * axis + 1] = std::max(box[2 * axis + 1], other[2 * axis + 1]);
  }
}
}

//------------------------------------------------------------------------------
void BoundingVolumeHierarchy::Build(const std::vector<Box>& boxes, std::uint32_t leafSize)
{
  this->Nodes.clear();
  this->Order.resize(boxes.size());
  if (boxes.empty())
  {
    return;
  }
  std::vector<std::array<double, 3>> centers(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i)
  {
    this->Order[i] = static_cast<std::uint32_t>(i);
    for (int axis = 0; axis < 3; ++axis)
    {
      centers[i][axis] = 0.5 * (boxes[i][2 * axis] + boxes[i][2 * axis + 1]);
    }
  }
  this->LeafSize = std::max<std::uint32_t>(1, leafSize);
  this->Nodes.reserve(2 * boxes.size() / this->LeafSize + 1);
  this->BuildRange(0, static_cast<std::uint32_t>(boxes.size()), boxes, centers);
  this->Nodes.shrink_to_fit(); // median splits leave fewer per leaf than the reserve assumed
}

//------------------------------------------------------------------------------
// Depth-first layout: a node's first child follows it, First holds the second.
std::uint32_t BoundingVolumeHierarchy::BuildRange(std::uint32_t begin, std::uint32_t end,
  const std::vector<Box>& boxes, const std::vector<std::array<double, 3>>& centers)
{
  const std::uint32_t index = static_cast<std::uint32_t>(this->Nodes.size());
  this->Nodes.push_back(Node{ EmptyBox(), begin, end - begin });
  Box bounds = EmptyBox();
  Box centerBounds = EmptyBox();
  for (std::uint32_t i = begin; i < end; ++i)
  {
    Grow(bounds, boxes[this->Order[i]]);
    const auto& c = centers[this->Order[i]];
    Grow(centerBounds, { c[0], c[0], c[1], c[1], c[2], c[2] });
  }
  this->Nodes[index].Bounds = bounds;
  if (end - begin <= this->LeafSize)
  {
    return index;
  }
  int axis = 0;
  double extent = -1.0;
  for (int a = 0; a < 3; ++a)
  {
    if (centerBounds[2 * a + 1] - centerBounds[2 * a] > extent)
    {
      extent = centerBounds[2 * a + 1] - centerBounds[2 * a];
      axis = a;
    }
  }
  if (!(extent > 0.0))
  {
    return index; // all centres coincide: keep them in one leaf
  }
  const std::uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(this->Order.begin() + begin, this->Order.begin() + middle,
    this->Order.begin() + end, [&centers, axis](std::uint32_t a, std::uint32_t b) {
      return centers[a][axis] < centers[b][axis];
    });
  this->BuildRange(begin, middle, boxes, centers);
  const std::uint32_t second = this->BuildRange(middle, end, boxes, centers);
  this->Nodes[index].First = second;
  this->Nodes[index].Count = 0;
  return index;
}
}
