#include "spacecurve/curves/curve_ordering.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <numeric>
#include <string>
#include <tuple>

#include <Eigen/Geometry>

#include "spacecurve/common/error.h"
#include "spacecurve/common/kd_tree.h"
#include "spacecurve/common/parallel.h"
#include "spacecurve/common/statistics.h"

namespace spacecurve::curves {
namespace {

struct Edge {
  std::size_t a, b;
  double length;
};



// Indices of `points` sorted by the Morton code of their cell in a 2^21 grid over the bounding box.
std::vector<std::size_t> mortonOrder(const Points3& points) {
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double scale = 2097151.0 / std::max((hi - lo).maxCoeff(), 1e-300);
  const auto spread = [](std::uint64_t v) {  // 21 bits -> every third of 63
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffull;
    v = (v | v << 16) & 0x1f0000ff0000ffull;
    v = (v | v << 8) & 0x100f00f00f00f00full;
    v = (v | v << 4) & 0x10c30c30c30c30c3ull;
    v = (v | v << 2) & 0x1249249249249249ull;
    return v;
  };
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed(points.size());
  parallelFor(points.size(), 0, [&](std::size_t i) {
    const Eigen::Vector3d c = (points[i] - lo) * scale;
    keyed[i] = {spread(static_cast<std::uint64_t>(c.x())) | spread(static_cast<std::uint64_t>(c.y())) << 1 |
                    spread(static_cast<std::uint64_t>(c.z())) << 2,
                i};
  });
  parallelSort(keyed.begin(), keyed.end(), std::less<>());
  std::vector<std::size_t> order(points.size());
  for (std::size_t j = 0; j < order.size(); ++j) order[j] = keyed[j].second;
  return order;
}

// Minimum spanning forest of the k-nearest-neighbour graph.
std::vector<Edge> spanningForest(const Points3& points, int k) {
  // The tree and its queries work on a copy in Morton (Z-curve) order: shuffled input then stays cache
  // friendly. Edges are stated in the caller's indices, so the result does not depend on the copy.
  const std::vector<std::size_t> perm = mortonOrder(points);
  Points3 sorted(points.size());
  for (std::size_t j = 0; j < perm.size(); ++j) sorted[j] = points[perm[j]];
  const KdTree3 tree(sorted);
  // The queries in parallel, each point's edges in its own slots (k per point, unused ones marked), so
  // the edge list is the same for any thread count; then one parallel sort on a total order.
  const std::size_t per = static_cast<std::size_t>(k), none = std::numeric_limits<std::size_t>::max();
  std::vector<Edge> slots(points.size() * per, Edge{none, none, 0.0});
  parallelFor(points.size(), 0, [&](std::size_t j) {
    std::size_t used = 0;
    const std::size_t i = perm[j];
    for (const auto& n : tree.nearest(sorted[j], per + 1)) {
      const std::size_t other = perm[n.index];
      if (other == i || used == per) continue;
      slots[j * per + used++] = other > i ? Edge{i, other, n.distance} : Edge{other, i, n.distance};
    }
  });
  std::vector<Edge> edges;
  edges.reserve(slots.size());
  for (const Edge& e : slots)
    if (e.a != none) edges.push_back(e);
  std::vector<Edge>().swap(slots);
  parallelSort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return std::tie(x.length, x.a, x.b) < std::tie(y.length, y.a, y.b);
  });
  edges.erase(std::unique(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) { return x.a == y.a && x.b == y.b; }),
              edges.end());
  DisjointSets sets(points.size());
  std::vector<Edge> forest;
  for (const Edge& e : edges)
    if (sets.join(e.a, e.b)) forest.push_back(e);
  return forest;
}

using Adjacency = std::vector<std::vector<std::pair<std::size_t, double>>>;

// Farthest vertex from `from` along the tree and the parent links of the search.
std::size_t farthest(const Adjacency& adj, std::size_t from, std::vector<std::size_t>& parent) {
  std::vector<double> dist(adj.size(), -1.0);
  parent.assign(adj.size(), std::numeric_limits<std::size_t>::max());
  std::deque<std::size_t> queue{from};
  dist[from] = 0.0;
  std::size_t best = from;
  while (!queue.empty()) {
    const std::size_t v = queue.front();
    queue.pop_front();
    if (dist[v] > dist[best] || (dist[v] == dist[best] && v < best)) best = v;
    for (const auto& [w, len] : adj[v])
      if (dist[w] < 0.0) {
        dist[w] = dist[v] + len;
        parent[w] = v;
        queue.push_back(w);
      }
  }
  return best;
}

// Reverses the travel direction, keeping the parameter increasing.
void reverseOrder(CurveOrderingResult& r) {
  std::reverse(r.order.order.begin(), r.order.order.end());
  std::reverse(r.parameter.begin(), r.parameter.end());
  const double total = r.parameter.empty() ? 0.0 : r.parameter.front();
  for (double& t : r.parameter) t = total - t;
}

}  // namespace


CurveOrderingResult orderAlongCurve(const Points3& points, const CurveOrderingConfig& config) {
  if (config.neighbours < 2 || !(config.max_gap > 1.0) || !(config.max_closing_gap > 0.0))
    throw ConfigError("curve ordering: neighbours >= 2, max gap > 1, max closing gap > 0");
  const std::size_t n = points.size();
  if (n < 2) throw DataError("ordering needs at least 2 points, got " + std::to_string(n));
  const std::vector<Edge> forest = spanningForest(points, config.neighbours);
  std::vector<double> lengths;  // repeated points give zero-length edges: they do not set the spacing
  for (const Edge& e : forest)
    if (e.length > 0.0) lengths.push_back(e.length);
  const double typical = median(lengths);
  if (!(typical > 0.0) && std::all_of(points.begin(), points.end(), [&](const auto& p) { return p == points[0]; }))
    throw DegenerateError("all " + std::to_string(n) + " points are at the same place, they define no curve; expected points spread along a curve");

  // Separate curves: components of the forest without its too-long edges.
  DisjointSets sets(n);
  Adjacency adj(n);
  for (const Edge& e : forest) {
    if (e.length > config.max_gap * typical) continue;
    sets.join(e.a, e.b);
    adj[e.a].push_back({e.b, e.length});
    adj[e.b].push_back({e.a, e.length});
  }
  std::vector<std::size_t> size_of(n, 0);
  for (std::size_t i = 0; i < n; ++i) ++size_of[sets.find(i)];
  CurveOrderingResult result;
  std::size_t root = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (size_of[i] > 0) {
      result.curve_sizes.push_back(size_of[i]);
      if (size_of[i] > size_of[root]) root = i;
    }
  std::sort(result.curve_sizes.rbegin(), result.curve_sizes.rend());
  if (result.curve_sizes.size() > 1 && !config.keep_largest) {
    // At most 10 sizes: one line, however many stray points a dense scan has.
    std::string sizes;
    const std::size_t shown = std::min<std::size_t>(10, result.curve_sizes.size());
    for (std::size_t k = 0; k < shown; ++k) sizes += (k == 0 ? "" : ", ") + std::to_string(result.curve_sizes[k]);
    if (shown < result.curve_sizes.size()) sizes += " and " + std::to_string(result.curve_sizes.size() - shown) + " more";
    throw DataError("the points form " + std::to_string(result.curve_sizes.size()) + " separate curves (sizes " +
                    sizes + "); expected one curve, or --largest-curve to keep the biggest");
  }
  result.dropped = n - size_of[root];

  // Backbone: the longest path of the tree.
  std::vector<std::size_t> parent;
  const std::size_t end_a = farthest(adj, root, parent);
  const std::size_t end_b = farthest(adj, end_a, parent);
  std::vector<std::size_t> path;
  for (std::size_t v = end_b; v != std::numeric_limits<std::size_t>::max(); v = parent[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());  // from end_a to end_b

  // Arc length along the backbone and its local direction (over a window, so noise averages out).
  const std::size_t m = path.size();
  std::vector<double> s(m, 0.0);
  for (std::size_t i = 1; i < m; ++i) s[i] = s[i - 1] + (points[path[i]] - points[path[i - 1]]).norm();
  std::vector<std::size_t> on_path(n, std::numeric_limits<std::size_t>::max());
  for (std::size_t i = 0; i < m; ++i) on_path[path[i]] = i;
  const auto direction = [&](std::size_t i) {
    const std::size_t lo = i >= 3 ? i - 3 : 0, hi = std::min(m - 1, i + 3);
    const Eigen::Vector3d d = points[path[hi]] - points[path[lo]];
    return d.norm() > 0.0 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::Zero();
  };

  // Every point of the curve gets a parameter: its backbone vertex's arc length plus its projection.
  std::vector<std::pair<double, std::size_t>> keyed;
  keyed.reserve(size_of[root]);
  std::vector<std::size_t> anchor(n, std::numeric_limits<std::size_t>::max());
  std::deque<std::size_t> queue;
  for (std::size_t i = 0; i < m; ++i) {
    anchor[path[i]] = i;
    queue.push_back(path[i]);
  }
  while (!queue.empty()) {  // branches inherit the backbone vertex they hang from
    const std::size_t v = queue.front();
    queue.pop_front();
    for (const auto& [w, len] : adj[v])
      if (anchor[w] == std::numeric_limits<std::size_t>::max()) {
        anchor[w] = anchor[v];
        queue.push_back(w);
      }
  }
  for (std::size_t v = 0; v < n; ++v) {
    if (anchor[v] == std::numeric_limits<std::size_t>::max()) continue;
    const std::size_t i = anchor[v];
    const double offset = on_path[v] == i ? 0.0 : (points[v] - points[path[i]]).dot(direction(i));
    keyed.push_back({s[i] + offset, v});
  }
  std::sort(keyed.begin(), keyed.end());
  CurveOrder& order = result.order;
  for (const auto& [key, v] : keyed) {
    order.order.push_back(v);
    result.parameter.push_back(key);
  }

  // Steps, closure.
  const std::size_t k = order.order.size();
  std::vector<double> steps;
  for (std::size_t j = 0; j + 1 < k; ++j) steps.push_back((points[order.order[j + 1]] - points[order.order[j]]).norm());
  order.median_step = median(steps);
  const double closing = (points[order.order.back()] - points[order.order.front()]).norm();
  order.largest_gap = std::max(closing, steps.empty() ? 0.0 : *std::max_element(steps.begin(), steps.end()));
  switch (config.closure) {
    case Closure::kClosed: order.closed = k >= 3; break;
    case Closure::kOpen: order.closed = false; break;
    default: {  // ends close by, in steps and against the whole length (a short straight run is open)
      const double length = std::accumulate(steps.begin(), steps.end(), 0.0);
      order.closed = k >= 3 && closing <= config.max_closing_gap * order.median_step && closing <= 0.2 * length;
    }
  }

  // Orientation and start.
  auto& o = order.order;
  if (config.axis) {
    double turn = 0.0;  // net angle travelled about the axis
    for (std::size_t j = 0; j + 1 < k; ++j) {
      double d = angleAbout(*config.axis, points[o[j + 1]]) - angleAbout(*config.axis, points[o[j]]);
      if (d > M_PI) d -= 2 * M_PI;
      if (d < -M_PI) d += 2 * M_PI;
      turn += d;
    }
    if (turn < 0.0) reverseOrder(result);
    if (order.closed) {
      const auto start = std::min_element(o.begin(), o.end(), [&](std::size_t a, std::size_t b) {
        return angleAbout(*config.axis, points[a]) < angleAbout(*config.axis, points[b]);
      });
      std::rotate(o.begin(), start, o.end());
    }
  } else if (order.closed) {
    std::rotate(o.begin(), std::min_element(o.begin(), o.end()), o.end());
    if (k > 2 && o.back() < o[1]) std::reverse(o.begin() + 1, o.end());
  } else if (o.back() < o.front()) {
    reverseOrder(result);
  }
  if (order.closed) result.parameter.clear();  // after a rotation the backbone parameter no longer applies
  return result;
}

}  // namespace spacecurve::curves
