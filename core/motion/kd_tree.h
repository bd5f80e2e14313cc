#pragma once
// Static 2-d tree over agent positions, rebuilt once per step (O(N log N)), answering
// "the k nearest agents within r of this one" in O(log N + k).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/parallel_for.h"
#include "geometry/vec2.h"

namespace intent::motion {

struct NeighbourHit {
  std::size_t index;   // into the positions the tree was built from
  double distance_sq;  // m^2
};

class KdTree {
 public:
  KdTree() = default;
  explicit KdTree(std::span<const Vec2> positions);
  // The same tree, its lower subtrees built on the executor's workers (the tree's shape, and so
  // every answer, is the serial one's; only where nodes are stored differs).
  KdTree(std::span<const Vec2> positions, ParallelFor& executor);

  // Up to max_count points nearest to query with distance < radius, excluding index `exclude`
  // (pass size() to exclude nothing). Written to out sorted by (distance, index), so ties are
  // broken the same way on every run.
  void nearest(Vec2 query, std::size_t exclude, double radius_m, std::size_t max_count,
               std::vector<NeighbourHit>& out) const;

  std::size_t size() const { return points_.size(); }

 private:
  struct Node {
    std::uint32_t begin;  // range in order_
    std::uint32_t end;
    std::uint32_t left;  // child node ids; kLeaf when this is a leaf
    std::uint32_t right;
    double split;       // coordinate of the splitting line
    std::uint8_t axis;  // 0 = x, 1 = y
  };
  static constexpr std::uint32_t kLeaf = 0xffffffffu;
  static constexpr std::uint32_t kLeafSize = 8;

  // A subtree left for later: its node, and its range in order_.
  struct Pending {
    std::uint32_t node, begin, end;
  };
  // Builds [begin, end) into nodes; below `levels` splits (when pending is given) a node is left
  // as a placeholder in pending instead.
  std::uint32_t build(std::vector<Node>& nodes, std::uint32_t begin, std::uint32_t end, int levels,
                      std::vector<Pending>* pending);
  void search(std::uint32_t node, Vec2 query, std::size_t exclude, double radius_sq, std::size_t max_count,
              std::vector<NeighbourHit>& out) const;

  std::vector<Vec2> points_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace intent::motion
