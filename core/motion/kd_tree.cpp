#include "motion/kd_tree.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace intent::motion {

KdTree::KdTree(std::span<const Vec2> positions) : points_(positions.begin(), positions.end()) {
  assert(points_.size() < kLeaf);
  order_.resize(points_.size());
  for (std::uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
  if (!points_.empty()) {
    nodes_.reserve(2 * points_.size() / kLeafSize + 1);
    build(nodes_, 0, static_cast<std::uint32_t>(points_.size()), -1, nullptr);
  }
}

KdTree::KdTree(std::span<const Vec2> positions, ParallelFor& executor) : points_(positions.begin(), positions.end()) {
  assert(points_.size() < kLeaf);
  order_.resize(points_.size());
  for (std::uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
  if (points_.empty()) return;
  nodes_.reserve(2 * points_.size() / kLeafSize + 1);
  // The top splits here, then about four subtrees a worker, each into nodes of its own: their
  // ranges of order_ are disjoint. Then each is appended, its links moved by where it lands.
  int levels = 0;
  while ((std::size_t{1} << levels) < 4 * executor.workerCount()) ++levels;
  std::vector<Pending> pending;
  build(nodes_, 0, static_cast<std::uint32_t>(points_.size()), executor.workerCount() > 1 ? levels : -1, &pending);
  std::vector<std::vector<Node>> subtrees(pending.size());
  executor.run(pending.size(), [&](std::size_t, std::size_t first, std::size_t last) {
    for (std::size_t k = first; k < last; ++k) build(subtrees[k], pending[k].begin, pending[k].end, -1, nullptr);
  });
  for (std::size_t k = 0; k < pending.size(); ++k) {
    const auto offset = static_cast<std::uint32_t>(nodes_.size());
    for (Node node : subtrees[k]) {
      if (node.left != kLeaf) node.left += offset, node.right += offset;
      nodes_.push_back(node);
    }
    nodes_[pending[k].node] = nodes_[offset];  // the placeholder becomes the subtree's root
  }
}

std::uint32_t KdTree::build(std::vector<Node>& nodes, std::uint32_t begin, std::uint32_t end, int levels,
                            std::vector<Pending>* pending) {
  const auto id = static_cast<std::uint32_t>(nodes.size());
  nodes.push_back({begin, end, kLeaf, kLeaf, 0.0, 0});
  if (end - begin <= kLeafSize) return id;
  if (levels == 0 && pending) {
    pending->push_back({id, begin, end});
    return id;
  }

  double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x;
  double min_y = min_x, max_y = -min_x;
  for (std::uint32_t i = begin; i < end; ++i) {
    const Vec2 p = points_[order_[i]];
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  const std::uint8_t axis = (max_x - min_x) >= (max_y - min_y) ? 0 : 1;
  const auto coord = [&](std::uint32_t i) { return axis == 0 ? points_[i].x : points_[i].y; };
  const std::uint32_t mid = begin + (end - begin) / 2;
  // Total order (coordinate, index) so the tree's shape never depends on the library's
  // handling of equal keys.
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) {
                     const double ca = coord(a), cb = coord(b);
                     return ca < cb || (ca == cb && a < b);
                   });
  const double split = coord(order_[mid]);
  const std::uint32_t left = build(nodes, begin, mid, levels - 1, pending);
  const std::uint32_t right = build(nodes, mid, end, levels - 1, pending);
  nodes[id].left = left;
  nodes[id].right = right;
  nodes[id].split = split;
  nodes[id].axis = axis;
  return id;
}

namespace {
bool closer(const NeighbourHit& a, const NeighbourHit& b) {
  return a.distance_sq < b.distance_sq || (a.distance_sq == b.distance_sq && a.index < b.index);
}
}  // namespace

void KdTree::nearest(Vec2 query, std::size_t exclude, double radius_m, std::size_t max_count,
                     std::vector<NeighbourHit>& out) const {
  out.clear();
  if (nodes_.empty() || max_count == 0 || !(radius_m > 0.0)) return;
  search(0, query, exclude, radius_m * radius_m, max_count, out);
}

void KdTree::search(std::uint32_t node_id, Vec2 query, std::size_t exclude, double radius_sq, std::size_t max_count,
                    std::vector<NeighbourHit>& out) const {
  const Node& node = nodes_[node_id];
  if (node.left == kLeaf) {
    for (std::uint32_t i = node.begin; i < node.end; ++i) {
      const std::uint32_t index = order_[i];
      if (index == exclude) continue;
      const NeighbourHit hit{index, normSq(points_[index] - query)};
      if (out.size() < max_count) {
        if (!(hit.distance_sq < radius_sq)) continue;
      } else if (!closer(hit, out.back())) {
        continue;
      } else {
        out.pop_back();
      }
      out.insert(std::upper_bound(out.begin(), out.end(), hit, closer), hit);
    }
    return;
  }
  const double diff = (node.axis == 0 ? query.x : query.y) - node.split;
  const std::uint32_t near = diff < 0.0 ? node.left : node.right;
  const std::uint32_t far = diff < 0.0 ? node.right : node.left;
  search(near, query, exclude, radius_sq, max_count, out);
  const double worst_sq = out.size() < max_count ? radius_sq : out.back().distance_sq;
  // <= because a point at exactly the worst distance can still win on a smaller index.
  if (diff * diff <= worst_sq) search(far, query, exclude, radius_sq, max_count, out);
}

}  // namespace intent::motion
