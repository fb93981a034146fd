/**
 * @file sptBoundingVolumeHierarchy.h
 * @brief A bounding volume hierarchy over axis-aligned boxes, for finding the
 *        cells (or triangles) a ray may cross without scanning them all.
 *
 * Built once per volume by median splits along the longest axis of the box
 * centres; traversal is a stack walk with the slab test, reporting the index
 * of every primitive whose box the ray's [tMin, tMax] interval meets. The
 * caller does the exact primitive test.
 */
#ifndef sptBoundingVolumeHierarchy_h
#define sptBoundingVolumeHierarchy_h

#include "sptRenderingReferenceModule.h" // For export macro

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace spt
{
class SPTRENDERINGREFERENCE_EXPORT BoundingVolumeHierarchy
{
public:
  /// xmin, xmax, ymin, ymax, zmin, zmax (VTK's bounds order).
  using Box = std::array<double, 6>;

  /// leafSize: at most that many primitives per leaf (fewer nodes, more tests per leaf).
  void Build(const std::vector<Box>& boxes, std::uint32_t leafSize = 4);

  /**
   * Calls visit(index) for each primitive whose box the ray
   * origin + t * direction, t in [tMin, tMax], meets. inverseDirection holds
   * 1 / direction per axis (infinite for a zero component).
   */
  template <typename Visitor>
  void Traverse(const double origin[3], const double inverseDirection[3], double tMin, double tMax,
    Visitor&& visit) const;

  std::size_t GetNumberOfNodes() const { return this->Nodes.size(); }
  /// Host memory of the nodes and the primitive order, in bytes.
  std::size_t GetMemoryBytes() const
  {
    return this->Nodes.capacity() * sizeof(Node) + this->Order.capacity() * sizeof(std::uint32_t);
  }

private:
  struct Node
  {
    Box Bounds;
    std::uint32_t First; ///< leaf: first entry in Order; inner: index of the second child
    std::uint32_t Count; ///< leaf: number of primitives; inner: 0
  };

  std::uint32_t BuildRange(
    std::uint32_t begin, std::uint32_t end, const std::vector<Box>& boxes, const std::vector<std::array<double, 3>>& centers);
  static bool Hits(const Box& box, const double origin[3], const double inverseDirection[3],
    double tMin, double tMax);

  std::vector<Node> Nodes;
  std::vector<std::uint32_t> Order; ///< primitive indices, grouped by leaf
  std::uint32_t LeafSize = 4;
};

//------------------------------------------------------------------------------
inline bool BoundingVolumeHierarchy::Hits(const Box& box, const double origin[3],
  const double inverseDirection[3], double tMin, double tMax)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    double t0 = (box[2 * axis] - origin[axis]) * inverseDirection[axis];
    double t1 = (box[2 * axis + 1] - origin[axis]) * inverseDirection[axis];
    if (t0 > t1)
    {
      std::swap(t0, t1);
    }
    // A NaN from 0 * inf (ray in the slab's plane) must not reject the box.
    if (t0 == t0)
    {
      tMin = std::max(tMin, t0);
    }
    if (t1 == t1)
    {
      tMax = std::min(tMax, t1);
    }
    if (tMin > tMax)
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
template <typename Visitor>
void BoundingVolumeHierarchy::Traverse(const double origin[3], const double inverseDirection[3],
  double tMin, double tMax, Visitor&& visit) const
{
  if (this->Nodes.empty())
  {
    return;
  }
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[stack[--top]];
    if (!Hits(node.Bounds, origin, inverseDirection, tMin, tMax))
    {
      continue;
    }
    if (node.Count > 0)
    {
      for (std::uint32_t i = 0; i < node.Count; ++i)
      {
        visit(this->Order[node.First + i]);
      }
    }
    else
    {
      const std::uint32_t self = static_cast<std::uint32_t>(&node - this->Nodes.data());
      stack[top++] = self + 1;
      stack[top++] = node.First;
    }
  }
}
}

#endif
