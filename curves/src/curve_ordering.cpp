#include "spacecurve/curves/curve_ordering.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <string>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "spacecurve/common/error.h"
#include "spacecurve/common/parallel.h"
#include "spacecurve/common/statistics.h"
#include "spacecurve/curves/helix_ordering.h"
#include "spacecurve/curves/morton_knn.h"
#include "spacecurve/curves/radix_sort.h"

namespace spacecurve::curves {
namespace {

// Everything below works on the points renumbered in Morton (Z-curve) order, "vertex" ids: neighbours
// in space are then neighbours in memory, which the k-NN queries, the union-find and the breadth-first
// searches over a million vertices need. Ties in the edge order are broken by the caller's indices
// (`perm`); ties among equally distant k-NN candidates by vertex id (MortonKnn), as the k-d tree before it
// broke them by its own order. Either way the result is deterministic and the same for any thread count.
using Id = std::uint32_t;
constexpr Id kNone = std::numeric_limits<Id>::max();

struct Edge {
  double length;
  Id a, b;        // vertex ids
  double weight;  // the length, longer across the curve's local direction (spanningForest)
};

// The points in vertex order and the caller's index of each vertex.
struct Renumbered {
  std::vector<std::size_t> perm;  // vertex -> caller's index
  Points3 points;                 // points[v] = caller's points[perm[v]]
};

// Principal direction of a few points (power iteration on their scatter about the mean); zero for none.
Eigen::Vector3d principalDirection(const Eigen::Vector3d* points, std::size_t count) {
  if (count < 2) return Eigen::Vector3d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < count; ++i) mean += points[i];
  mean /= static_cast<double>(count);
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < count; ++i) scatter += (points[i] - mean) * (points[i] - mean).transpose();
  Eigen::Vector3d d = points[count - 1] - points[0];  // farthest neighbour from the first: a good start
  if (!(d.squaredNorm() > 0.0)) d = Eigen::Vector3d::UnitX();
  for (int it = 0; it < 8; ++it) {
    d = scatter * d;
    const double norm = d.norm();
    if (!(norm > 0.0)) return Eigen::Vector3d::Zero();
    d /= norm;
  }
  return d;
}

// Weight of an edge for the spanning tree: its length, times up to 1 + kAcrossPenalty where it leaves the
// curve's local direction (at both ends) at right angles. Between the turns of a helix (or two branches of a
// seam) an edge runs across the curve; along a gap of the curve it runs with it. Without the penalty a
// gap as long as the turns' spacing is bridged across the turns as often as along the curve.
constexpr double kAcrossPenalty = 2.0;
constexpr std::size_t kDirectionNeighbours = 6;

// The k-nearest-neighbour graph: each vertex's neighbours in its own `per` slots, nearest first (unused
// ones marked kNone).
struct KnnGraph {
  std::size_t per = 0;
  std::vector<Id> other;
  std::vector<double> length;
  bool lists(std::size_t v, Id w) const {  // whether v's slots hold w
    for (std::size_t s = v * per; s < (v + 1) * per; ++s)
      if (other[s] == w) return true;
    return false;
  }
};

// The queries in parallel, in blocks of vertices.
KnnGraph knnGraph(const MortonKnn& knn, std::size_t n, std::size_t per) {
  KnnGraph g;
  g.per = per;
  g.other.assign(n * per, kNone);
  g.length.assign(n * per, 0.0);
  constexpr std::size_t kBlock = 4096;
  parallelFor((n + kBlock - 1) / kBlock, threadsForItems(n), [&](std::size_t block) {
    std::vector<Id> index(per + 1);
    std::vector<double> squared(per + 1);
    for (std::size_t v = block * kBlock; v < std::min(n, (block + 1) * kBlock); ++v) {
      const std::size_t found = knn.nearest(static_cast<Id>(v), per + 1, index.data(), squared.data());
      std::size_t used = 0;
      for (std::size_t q = 0; q < found; ++q) {
        if (index[q] == v || used == per) continue;
        g.other[v * per + used] = index[q];
        g.length[v * per + used++] = std::sqrt(squared[q]);
      }
    }
  });
  return g;
}

// Local directions from each vertex and its nearest neighbours (the queries return them nearest first).
std::vector<Eigen::Vector3f> localDirections(const Points3& at, const KnnGraph& g) {
  const std::size_t n = at.size(), per = g.per;
  std::vector<Eigen::Vector3f> direction(n);
  parallelFor(n, threadsForItems(n), [&](std::size_t v) {
    Eigen::Vector3d near[kDirectionNeighbours + 1];
    std::size_t count = 0;
    near[count++] = at[v];
    for (std::size_t s = v * per; s < (v + 1) * per && count <= kDirectionNeighbours; ++s)
      if (g.other[s] != kNone) near[count++] = at[g.other[s]];
    direction[v] = principalDirection(near, count).cast<float>();
  });
  return direction;
}

// A vertex whose neighbours all lie behind it along its direction is the end of a stretch: its k nearest
// may all be behind it, and the gap ahead (to where the curve goes on) would be missing from the graph
// while an edge across to a neighbouring turn is in it. Ends look further: their nearest points within
// 60 degrees ahead, out of 4k, join the graph (kEndCandidates of them), as (vertex, length) per end.
constexpr std::size_t kEndCandidates = 3;
using LookAhead = std::vector<std::vector<std::pair<Id, double>>>;

LookAhead endLookAhead(const Points3& at, const MortonKnn& knn, const KnnGraph& g,
                       const std::vector<Eigen::Vector3f>& direction) {
  const std::size_t n = at.size(), per = g.per;
  LookAhead ahead(n);
  parallelFor(n, threadsForItems(n), [&](std::size_t v) {
    const Eigen::Vector3d d = direction[v].cast<double>();
    if (!(d.squaredNorm() > 0.5)) return;
    double lo = 0.0, hi = 0.0;
    for (std::size_t s = v * per; s < (v + 1) * per; ++s)
      if (g.other[s] != kNone) {
        const double o = (at[g.other[s]] - at[v]).dot(d);
        lo = std::min(lo, o);
        hi = std::max(hi, o);
      }
    const double span = std::max(hi, -lo);
    if (!(span > 0.0) || (lo < -0.2 * span && hi > 0.2 * span)) return;  // neighbours on both sides
    const Eigen::Vector3d out = hi > -lo ? Eigen::Vector3d(-d) : d;
    const std::size_t wide = 4 * per + 1;
    std::vector<Id> index(wide);
    std::vector<double> squared(wide);
    const std::size_t found = knn.nearest(static_cast<Id>(v), wide, index.data(), squared.data());
    for (std::size_t q = 0; q < found && ahead[v].size() < kEndCandidates; ++q) {
      const double len = std::sqrt(squared[q]);
      if (index[q] == v || !(len > 0.0) || (at[index[q]] - at[v]).dot(out) < 0.5 * len) continue;
      ahead[v].emplace_back(index[q], len);
    }
  });
  return ahead;
}

// The weight of edge a-b of length `len` (kAcrossPenalty).
double edgeWeight(const Points3& at, const std::vector<Eigen::Vector3f>& direction, double len, Id a, Id b) {
  if (!(len > 0.0)) return len;
  const Eigen::Vector3f u = ((at[b] - at[a]) / len).cast<float>();
  const float ca = direction[a].dot(u), cb = direction[b].dot(u);
  return len * (1.0 + kAcrossPenalty * (1.0 - 0.5 * static_cast<double>(ca * ca + cb * cb)));
}

// The graph's edges and the ends' look ahead, weighted.
std::vector<Edge> weightedEdges(const Points3& at, const KnnGraph& g,
                                const std::vector<Eigen::Vector3f>& direction, const LookAhead& ahead) {
  const std::size_t n = at.size(), per = g.per;
  // Each undirected edge once: from its smaller vertex, or from the larger one when the smaller one's
  // list does not hold it. The distance is symmetric (squares of negated differences), so either end
  // gives the same length.
  std::vector<char> keep(n * per, 0);
  parallelFor(n, threadsForItems(n), [&](std::size_t v) {
    for (std::size_t s = v * per; s < (v + 1) * per; ++s) {
      const Id w = g.other[s];
      keep[s] = w != kNone && (w > v || !g.lists(w, static_cast<Id>(v)));
    }
  });
  std::vector<Edge> edges;
  edges.reserve(n * per / 2 + n);
  for (std::size_t s = 0; s < n * per; ++s)
    if (keep[s]) {
      const Id a = static_cast<Id>(s / per), b = g.other[s];
      edges.push_back({g.length[s], a, b, edgeWeight(at, direction, g.length[s], a, b)});
    }
  for (std::size_t v = 0; v < n; ++v)  // an end's look ahead: duplicates of graph edges do no harm
    for (const auto& [w, len] : ahead[v])
      edges.push_back({len, static_cast<Id>(v), w, edgeWeight(at, direction, len, static_cast<Id>(v), w)});
  return edges;
}

// The spanning tree's candidate edges, from `per` nearest neighbours a vertex (the graph, its local
// directions and the look ahead are freed on return, before the sort).
std::vector<Edge> candidateEdges(const Renumbered& r, std::size_t per) {
  const MortonKnn knn(r.points);
  const KnnGraph graph = knnGraph(knn, r.points.size(), per);
  const std::vector<Eigen::Vector3f> direction = localDirections(r.points, graph);
  const LookAhead ahead = endLookAhead(r.points, knn, graph, direction);
  return weightedEdges(r.points, graph, direction, ahead);
}

// Sorted by a key, equal keys (regular spacing, repeated points) by the caller's indices.
template <typename Key>
void sortEdgesBy(std::vector<Edge>& list, const std::vector<std::size_t>& perm, Key key) {
  const auto callers = [&](const Edge& e) { return std::minmax(perm[e.a], perm[e.b]); };
  radixSortByKey(list, [&](const Edge& e) { return orderedKey(key(e)); });
  for (std::size_t i = 0; i < list.size();) {
    std::size_t j = i + 1;
    while (j < list.size() && key(list[j]) == key(list[i])) ++j;
    if (j - i > 1)
      std::sort(list.begin() + static_cast<std::ptrdiff_t>(i), list.begin() + static_cast<std::ptrdiff_t>(j),
                [&](const Edge& x, const Edge& y) { return callers(x) < callers(y); });
    i = j;
  }
}

// Minimum spanning forest of the k-nearest-neighbour graph (Kruskal on the edge weights), in vertex ids,
// returned in the order (length, smaller caller index, larger caller index): a strict total order, so the
// forest is unique and the same for any thread count.
std::vector<Edge> spanningForest(const Renumbered& r, int k) {
  const std::size_t n = r.points.size();
  std::vector<Edge> edges = candidateEdges(r, static_cast<std::size_t>(k));
  sortEdgesBy(edges, r.perm, [](const Edge& e) { return e.weight; });
  BasicDisjointSets<Id> sets(n);
  std::vector<Edge> forest;
  forest.reserve(n - 1);
  for (const Edge& e : edges) {
    if (sets.join(e.a, e.b)) forest.push_back(e);
    if (forest.size() + 1 == n) break;  // one tree already
  }
  sortEdgesBy(forest, r.perm, [](const Edge& e) { return e.length; });
  return forest;
}

// Tree adjacency in compressed rows: the neighbours of v are to[first[v] .. first[v + 1]).
struct Adjacency {
  std::vector<std::size_t> first;
  std::vector<Id> to;
  std::vector<double> length;
  std::vector<std::size_t> edge;  // the edge's index in the list the adjacency was built from
};

Adjacency adjacency(std::size_t n, const std::vector<Edge>& edges) {
  Adjacency adj;
  adj.first.assign(n + 1, 0);
  for (const Edge& e : edges) {
    ++adj.first[e.a + 1];
    ++adj.first[e.b + 1];
  }
  for (std::size_t v = 0; v < n; ++v) adj.first[v + 1] += adj.first[v];
  adj.to.resize(adj.first[n]);
  adj.length.resize(adj.first[n]);
  adj.edge.resize(adj.first[n]);
  std::vector<std::size_t> fill(adj.first.begin(), adj.first.end() - 1);
  for (std::size_t j = 0; j < edges.size(); ++j) {
    const Edge& e = edges[j];
    adj.edge[fill[e.a]] = j;
    adj.to[fill[e.a]] = e.b;
    adj.length[fill[e.a]++] = e.length;
    adj.edge[fill[e.b]] = j;
    adj.to[fill[e.b]] = e.a;
    adj.length[fill[e.b]++] = e.length;
  }
  return adj;
}

// Farthest vertex from `from` along the tree (ties: the smaller caller index) and the parent links.
// In a tree the distances and parents do not depend on the visiting order.
Id farthest(const Adjacency& adj, const std::vector<std::size_t>& perm, Id from, std::vector<Id>& parent) {
  const std::size_t n = adj.first.size() - 1;
  std::vector<double> dist(n, -1.0);
  parent.assign(n, kNone);
  std::vector<Id> queue{from};
  queue.reserve(n);
  dist[from] = 0.0;
  Id best = from;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Id v = queue[head];
    if (dist[v] > dist[best] || (dist[v] == dist[best] && perm[v] < perm[best])) best = v;
    for (std::size_t e = adj.first[v]; e < adj.first[v + 1]; ++e) {
      const Id w = adj.to[e];
      if (dist[w] < 0.0) {
        dist[w] = dist[v] + adj.length[e];
        parent[w] = v;
        queue.push_back(w);
      }
    }
  }
  return best;
}

// Points of the tree side that holds `from` (the component the edges before edge `below` of the ascending
// forest form), within `radius` of it, at most `limit`, nearest in hops first. A tree: no visited set.
Points3 sideNear(const Adjacency& adj, const Points3& at, Id from, std::size_t below, double radius,
                 std::size_t limit) {
  Points3 out;
  std::vector<std::pair<Id, Id>> queue{{from, kNone}};  // (vertex, the vertex it was reached from)
  for (std::size_t head = 0; head < queue.size() && out.size() < limit; ++head) {
    const auto [v, parent] = queue[head];
    for (std::size_t e = adj.first[v]; e < adj.first[v + 1] && out.size() < limit; ++e) {
      const Id w = adj.to[e];
      if (w == parent || adj.edge[e] >= below || (at[w] - at[from]).norm() > radius) continue;
      out.push_back(at[w]);
      queue.emplace_back(w, v);
    }
  }
  return out;
}

// A lone target beyond a gap up to this many outlier limits may continue a curve's end (see below).
constexpr double kLoneGapFactor = 2.0;

// The Kruskal reconstruction tree of the ascending forest: node j joins the two components edge j
// connects, its children are the nodes on top of them (-1: a single vertex).
struct ReconstructionTree {
  std::vector<std::int64_t> left, right;
  std::vector<GapSums> sums;        // of the edges of node j's components and edge j itself
  std::vector<std::int64_t> roots;  // the top node of each tree, by its smallest vertex
  GapSums sumsOf(std::int64_t c) const { return c < 0 ? GapSums{} : sums[static_cast<std::size_t>(c)]; }
};

ReconstructionTree reconstructionTree(std::size_t n, const std::vector<Edge>& forest) {
  const std::size_t m = forest.size();
  ReconstructionTree t;
  t.left.resize(m);
  t.right.resize(m);
  t.sums.resize(m);
  std::vector<std::int64_t> top(n, -1);
  BasicDisjointSets<Id> sets(n);
  for (std::size_t j = 0; j < m; ++j) {
    const Id ra = sets.find(forest[j].a), rb = sets.find(forest[j].b);
    t.left[j] = top[ra];
    t.right[j] = top[rb];
    sets.join(ra, rb);
    top[sets.find(ra)] = static_cast<std::int64_t>(j);
    t.sums[j] = t.sumsOf(t.left[j]) + t.sumsOf(t.right[j]);
    t.sums[j].add(forest[j].length);
  }
  for (Id v = 0; v < n; ++v)
    if (sets.find(v) == v && top[v] >= 0) t.roots.push_back(top[v]);
  return t;
}

// How far the two sides of forest edge `e` (number j) are from continuing into each other, in degrees
// (continuationAngleDeg of each side's end direction); `outlier` is the edge's outlier limit.
double sidesAngle(const Adjacency& adj, const Points3& at, const Edge& e, std::size_t j, double outlier) {
  const Points3 near_a = sideNear(adj, at, e.a, j, e.length, 32);
  const Points3 near_b = sideNear(adj, at, e.b, j, e.length, 32);
  const auto da = endDirection(at[e.a], near_a), db = endDirection(at[e.b], near_b);
  // A lone point has no direction of its own: judged by whether the other side runs on to it, when its
  // gap is within kLoneGapFactor outlier limits (a stray far beyond, in line or not, stays a stray).
  const bool lone_near = e.length <= kLoneGapFactor * outlier;
  return !lone_near && (near_a.empty() || near_b.empty()) ? 180.0
         : near_a.empty() && db                           ? continuationAngleDeg(at[e.b], db, at[e.a], -*db)
         : near_b.empty() && da                           ? continuationAngleDeg(at[e.a], da, at[e.b], -*da)
                                                          : continuationAngleDeg(at[e.a], da, at[e.b], db);
}

// The edges of the ascending forest that separate curves (CurveOrderingConfig::max_gap). Automatic: on the
// reconstruction tree, from the longest edge down: an edge is an outlier among the edges of its two sides
// (their sums are the children's), and it separates when the sides do not continue into each other. Only
// below an outlier can another one hide, so the descent stops at an edge that is none.
std::vector<char> separatingEdges(const Renumbered& r, const std::vector<Edge>& forest,
                                  const CurveOrderingConfig& config, std::vector<Gap>& breaks) {
  const std::size_t n = r.points.size(), m = forest.size();
  std::vector<char> cut(m, 0);
  const auto record = [&](std::size_t j, double outlier, double angle) {
    const Edge& e = forest[j];
    cut[j] = 1;
    breaks.push_back({e.length, r.perm[e.a], r.perm[e.b], r.points[e.a], r.points[e.b], outlier, angle});
  };
  if (config.max_gap > 0.0) {
    for (std::size_t j = 0; j < m; ++j)
      if (forest[j].length > config.max_gap) record(j, config.max_gap, 0.0);
  } else {
    const ReconstructionTree tree = reconstructionTree(n, forest);
    const auto lengthOf = [&](std::int64_t c) {
      return c < 0 ? 0.0 : forest[static_cast<std::size_t>(c)].length;
    };
    std::vector<std::int64_t> stack = tree.roots;
    std::optional<Adjacency> adj;  // built at the first outlier
    while (!stack.empty()) {
      const auto j = static_cast<std::size_t>(stack.back());
      stack.pop_back();
      const GapSums others = tree.sumsOf(tree.left[j]) + tree.sumsOf(tree.right[j]);
      if (others.count + 2 < 6) continue;  // fewer than 6 points: no gap distribution to judge by
      const Edge& e = forest[j];
      const double outlier = outlierGapLength(others, config.evidence.alpha, others.count + 1);
      const double largest = std::max(lengthOf(tree.left[j]), lengthOf(tree.right[j]));
      if (!(e.length > outlier && e.length > config.evidence.largest_ratio * largest)) continue;
      if (!adj) adj = adjacency(n, forest);
      const double angle = sidesAngle(*adj, r.points, e, j, outlier);
      if (angle > config.evidence.continuation_deg) record(j, outlier, angle);
      for (const std::int64_t c : {tree.left[j], tree.right[j]})
        if (c >= 0) stack.push_back(c);
    }
  }
  std::sort(breaks.begin(), breaks.end(), [](const Gap& x, const Gap& y) { return x.length > y.length; });
  return cut;
}

// Direction in which the ordered points leave through their first (`front`) or last end: from the mean of
// the points within `radius` of it along the order (at most 32; at least 2 when there are) to the end.
// The order says which side is behind, so no test for an interior point is needed.
std::optional<Eigen::Vector3d> pathEnd(const Points3& points, const std::vector<std::size_t>& order,
                                       bool front, double radius) {
  const std::size_t k = order.size();
  const auto at = [&](std::size_t q) -> const Eigen::Vector3d& {
    return points[order[front ? q : k - 1 - q]];
  };
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (std::size_t q = 1; q < k && count < 32 && (count < 2 || (at(q) - at(0)).norm() <= radius);
       ++q, ++count)
    sum += at(q);
  if (count == 0) return std::nullopt;
  const Eigen::Vector3d away = at(0) - sum / static_cast<double>(count);
  if (!(away.norm() > 0.0)) return std::nullopt;
  return Eigen::Vector3d(away.normalized());
}

// The largest gaps between consecutive targets of the travel order (the closing one too), longest first.
std::vector<Gap> largestGaps(const Points3& points, const CurveOrder& order, std::size_t count) {
  const std::size_t k = order.order.size();
  std::vector<Gap> gaps;
  for (std::size_t q = 0; q + 1 < k + (order.closed ? 1 : 0); ++q) {
    const Eigen::Vector3d& a = points[order.order[q]];
    const Eigen::Vector3d& b = points[order.order[(q + 1) % k]];
    gaps.push_back({(b - a).norm(), q, (q + 1) % k, a, b, 0.0, 0.0});
  }
  const std::size_t shown = std::min(count, gaps.size());
  std::partial_sort(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(shown), gaps.end(),
                    [](const Gap& x, const Gap& y) {
                      return x.length > y.length || (x.length == y.length && x.before < y.before);
                    });
  gaps.resize(shown);
  return gaps;
}

// Two neighbours in the travel order that noise (or a side branch's projection) put the wrong way round make
// the path go back: swap them where that shortens the path (a, b, c, d -> a, c, b, d), until no swap helps
// (at most 8 passes over the order).
void untangleNeighbours(const Points3& at, std::vector<Id>& vertex, std::vector<std::size_t>& order) {
  const std::size_t k = vertex.size();
  const auto dist = [&](std::size_t x, std::size_t y) { return (at[vertex[x]] - at[vertex[y]]).norm(); };
  for (int pass = 0; pass < 8; ++pass) {
    bool swapped = false;
    for (std::size_t q = 0; q + 1 < k; ++q) {
      const bool has_a = q > 0, has_d = q + 2 < k;
      const double before = (has_a ? dist(q - 1, q) : 0.0) + (has_d ? dist(q + 1, q + 2) : 0.0);
      const double after = (has_a ? dist(q - 1, q + 1) : 0.0) + (has_d ? dist(q, q + 2) : 0.0);
      if (!(after < before * (1.0 - 1e-12))) continue;  // |b c| is the same either way
      std::swap(vertex[q], vertex[q + 1]);
      std::swap(order[q], order[q + 1]);
      swapped = true;
    }
    if (!swapped) return;
  }
}

// Reverses the travel direction, keeping the parameter increasing.
void reverseOrder(CurveOrderingResult& r) {
  std::reverse(r.order.order.begin(), r.order.order.end());
  std::reverse(r.parameter.begin(), r.parameter.end());
  const double total = r.parameter.empty() ? 0.0 : r.parameter.front();
  for (double& t : r.parameter) t = total - t;
}

void checkConfig(const CurveOrderingConfig& config) {
  if (config.neighbours < 2) throw ConfigError("neighbours", "must be >= 2");
  if (!(config.max_gap >= 0.0) || !std::isfinite(config.max_gap))
    throw ConfigError("max_gap", "must be finite and >= 0 (0: from the evidence)");
  if (!(config.evidence.alpha > 0.0 && config.evidence.alpha < 1.0))
    throw ConfigError("evidence.alpha", "must be in (0, 1)");
}

// The points in Morton order, as vertex ids.
Renumbered renumbered(const Points3& points) {
  const std::size_t n = points.size();
  Renumbered r;
  r.perm = mortonOrder(points);
  r.points.resize(n);
  parallelFor(n, threadsForItems(n), [&](std::size_t v) { r.points[v] = points[r.perm[v]]; });
  return r;
}

// Fails when all points coincide (the forest's edges are then all of length zero).
void checkSpread(const Points3& points, const std::vector<Edge>& forest) {
  std::vector<double> lengths;  // repeated points give zero-length edges: they do not set the spacing
  lengths.reserve(forest.size());
  for (const Edge& e : forest)
    if (e.length > 0.0) lengths.push_back(e.length);
  const double typical = median(std::move(lengths));
  if (!(typical > 0.0) &&
      std::all_of(points.begin(), points.end(), [&](const auto& p) { return p == points[0]; }))
    throw DegenerateError(
        "all " + std::to_string(points.size()) +
        " points are at the same place, they define no curve; expected points spread along a curve");
}

// The tree of the forest's edges that are not cut; `sets` joins their ends.
Adjacency keptAdjacency(std::size_t n, const std::vector<Edge>& forest, const std::vector<char>& cut,
                        BasicDisjointSets<Id>& sets) {
  std::vector<Edge> kept;
  kept.reserve(forest.size());
  for (std::size_t j = 0; j < forest.size(); ++j) {
    if (cut[j]) continue;
    sets.join(forest[j].a, forest[j].b);
    kept.push_back(forest[j]);
  }
  return adjacency(n, kept);
}

// The separate pieces of the forest (the sets' components), by their representative vertex.
struct Pieces {
  std::vector<std::size_t> size_of;  // points of each piece (0 for a vertex that represents none)
  Id root = kNone;   // the largest piece; of equal ones, the one with the smallest caller index
  Id start = kNone;  // the vertex of the root's smallest caller index (the backbone search starts there)
};

Pieces piecesOf(const std::vector<std::size_t>& perm, BasicDisjointSets<Id>& sets) {
  const std::size_t n = perm.size();
  Pieces p;
  p.size_of.assign(n, 0);
  std::vector<std::size_t> smallest(n, std::numeric_limits<std::size_t>::max());
  std::vector<Id> component(n);
  for (Id v = 0; v < n; ++v) {
    const Id c = component[v] = sets.find(v);
    ++p.size_of[c];
    smallest[c] = std::min(smallest[c], perm[v]);
  }
  for (Id c = 0; c < n; ++c)
    if (p.size_of[c] > 0 && (p.root == kNone || p.size_of[c] > p.size_of[p.root] ||
                             (p.size_of[c] == p.size_of[p.root] && smallest[c] < smallest[p.root])))
      p.root = c;
  p.start = p.root;
  for (Id v = 0; v < n; ++v)
    if (component[v] == p.root && perm[v] == smallest[p.root]) p.start = v;
  return p;
}

// Pieces too small to be a curve, apart from a larger one, are strays (points the surface's outlier rule
// kept): dropped and counted, not curves. Several curves fail unless the largest is to be kept.
void countCurves(const Pieces& pieces, const CurveOrderingConfig& config, CurveOrderingResult& result) {
  const std::size_t n = pieces.size_of.size();
  for (Id c = 0; c < n; ++c) {
    if (pieces.size_of[c] == 0) continue;
    if (c != pieces.root && pieces.size_of[c] < config.min_curve_points)
      result.strays += pieces.size_of[c];
    else
      result.curve_sizes.push_back(pieces.size_of[c]);
  }
  std::sort(result.curve_sizes.rbegin(), result.curve_sizes.rend());
  if (result.curve_sizes.size() > 1 && !config.keep_largest) {
    // At most 10 sizes: one line, however many stray points a dense scan has.
    std::string sizes;
    const std::size_t shown = std::min<std::size_t>(10, result.curve_sizes.size());
    for (std::size_t k = 0; k < shown; ++k)
      sizes += (k == 0 ? "" : ", ") + std::to_string(result.curve_sizes[k]);
    if (shown < result.curve_sizes.size())
      sizes += " and " + std::to_string(result.curve_sizes.size() - shown) + " more";
    throw DataError("the points form " + std::to_string(result.curve_sizes.size()) +
                    " separate curves (sizes " + sizes +
                    "); expected one curve, or `largest_curve` to keep the biggest");
  }
  result.dropped = n - pieces.size_of[pieces.root];
}

// Backbone: the longest path of the tree that holds `start`.
std::vector<Id> backbone(const Adjacency& adj, const std::vector<std::size_t>& perm, Id start) {
  std::vector<Id> parent;
  const Id end_a = farthest(adj, perm, start, parent);
  const Id end_b = farthest(adj, perm, end_a, parent);
  std::vector<Id> path;
  for (Id v = end_b; v != kNone; v = parent[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());  // from end_a to end_b
  return path;
}

// The curve's vertices (`queue`, the backbone's first), each with the backbone position its branch hangs
// from (`anchor`) and whether it is on the backbone.
struct Branches {
  std::vector<Id> anchor, queue;
  std::vector<char> on_path;
};

Branches hangBranches(const Adjacency& adj, const std::vector<Id>& path, std::size_t curve_size) {
  const std::size_t n = adj.first.size() - 1;
  Branches b;
  b.anchor.assign(n, kNone);
  b.on_path.assign(n, 0);
  b.queue.reserve(curve_size);
  for (std::size_t i = 0; i < path.size(); ++i) {
    b.anchor[path[i]] = static_cast<Id>(i);
    b.on_path[path[i]] = 1;
    b.queue.push_back(path[i]);
  }
  for (std::size_t head = 0; head < b.queue.size(); ++head) {  // branches inherit the backbone vertex
    const Id v = b.queue[head];
    for (std::size_t e = adj.first[v]; e < adj.first[v + 1]; ++e)
      if (b.anchor[adj.to[e]] == kNone) {
        b.anchor[adj.to[e]] = b.anchor[v];
        b.queue.push_back(adj.to[e]);
      }
  }
  return b;
}

// Every point of the curve gets a parameter: its backbone vertex's arc length along the backbone plus its
// projection on the backbone's local direction there (over a window, so noise averages out); sorted by
// (parameter, caller's index) into result.order and result.parameter. Returns the ordered vertex ids.
std::vector<Id> travelOrder(const Renumbered& r, const Adjacency& adj, const std::vector<Id>& path,
                            std::size_t curve_size, CurveOrderingResult& result) {
  const Points3& at = r.points;
  const std::size_t m = path.size();
  std::vector<double> s(m, 0.0);
  for (std::size_t i = 1; i < m; ++i) s[i] = s[i - 1] + (at[path[i]] - at[path[i - 1]]).norm();
  const Branches b = hangBranches(adj, path, curve_size);
  const auto direction = [&](std::size_t i) {
    const std::size_t lo = i >= 3 ? i - 3 : 0, hi = std::min(m - 1, i + 3);
    const Eigen::Vector3d d = at[path[hi]] - at[path[lo]];
    return d.norm() > 0.0 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::Zero();
  };
  struct Keyed {
    double key;
    std::size_t index;
    Id v;
  };
  const std::size_t n = at.size();
  std::vector<Keyed> keyed(b.queue.size());
  parallelFor(b.queue.size(), threadsForItems(n), [&](std::size_t q) {
    const Id v = b.queue[q];
    const std::size_t i = b.anchor[v];
    const double offset = b.on_path[v] ? 0.0 : (at[v] - at[path[i]]).dot(direction(i));
    keyed[q] = {s[i] + offset, r.perm[v], v};
  });
  parallelSort(
      keyed.begin(), keyed.end(),
      [](const Keyed& x, const Keyed& y) { return x.key < y.key || (x.key == y.key && x.index < y.index); },
      threadsForItems(n));
  std::vector<Id> vertex(keyed.size());
  result.order.order.resize(keyed.size());
  result.parameter.resize(keyed.size());
  for (std::size_t q = 0; q < keyed.size(); ++q) {
    result.order.order[q] = keyed[q].index;
    result.parameter[q] = keyed[q].key;
    vertex[q] = keyed[q].v;
  }
  return vertex;
}

// Targets on a helix about config.axis, a gap longer than the turns' spacing: by unrolled angle (the tree
// order bridges such a gap across to the next turn). The parameter becomes the arc length along the chords.
// Returns the turns; none where the points are no helix, or a step of the helix order is longer than
// config.max_gap.
std::optional<double> unrollHelix(const Points3& points, const Renumbered& r,
                                  const CurveOrderingConfig& config, std::vector<Id>& vertex,
                                  CurveOrderingResult& result) {
  if (!config.axis || !config.unroll_helix || config.closure == Closure::kClosed) return std::nullopt;
  const auto helix = orderAsHelix(points, *config.axis, result.order.order);
  if (!helix) return std::nullopt;  // (the tree's order may already be the helix's: it is open all the same)
  std::vector<Id> vertex_of(points.size(), kNone);
  for (const Id v : vertex) vertex_of[r.perm[v]] = v;
  std::vector<double> parameter(helix->order.size(), 0.0);
  for (std::size_t q = 1; q < helix->order.size(); ++q) {
    const double step = (points[helix->order[q]] - points[helix->order[q - 1]]).norm();
    if (config.max_gap > 0.0 && step > config.max_gap) return std::nullopt;  // the user's break
    parameter[q] = parameter[q - 1] + step;
  }
  result.order.order = helix->order;
  result.parameter = std::move(parameter);
  for (std::size_t q = 0; q < vertex.size(); ++q) vertex[q] = vertex_of[helix->order[q]];
  return helix->turns;
}

// Steps, closure: whether the ordered curve closes (config.closure, or the evidence of its ends).
void decideClosure(const Points3& points, const Points3& at, const std::vector<Id>& vertex,
                   const CurveOrderingConfig& config, CurveOrderingResult& result) {
  CurveOrder& order = result.order;
  const std::size_t k = order.order.size();
  std::vector<double> steps(k - 1);
  parallelFor(k - 1, threadsForItems(k),
              [&](std::size_t j) { steps[j] = (at[vertex[j + 1]] - at[vertex[j]]).norm(); });
  order.median_step = median(steps);
  const double closing = (points[order.order.back()] - points[order.order.front()]).norm();
  GapSums step_sums;
  for (const double step : steps) step_sums.add(step);
  const double largest_step = steps.empty() ? 0.0 : *std::max_element(steps.begin(), steps.end());
  order.largest_gap = std::max(closing, largest_step);
  const double end_radius = 3.0 * step_sums.mean();
  result.closure = closureEvidence(
      points[order.order.front()], pathEnd(points, order.order, true, end_radius), points[order.order.back()],
      pathEnd(points, order.order, false, end_radius), step_sums, largest_step, config.evidence);
  if (config.closure != Closure::kAuto) {
    const bool closed = config.closure == Closure::kClosed && k >= 3;
    result.closure.reason = std::string(closed ? "closed" : "open") +
                            " as configured; the evidence alone: " + result.closure.reason;
    result.closure.closed = closed;
    result.closure.weak = false;
  }
  order.closed = result.closure.closed && k >= 3;
}

// Orientation and start: counter-clockwise about config.axis from the smallest angle, or else from the
// smaller caller index (a closed curve: from the smallest, towards the smaller of its two neighbours).
void orient(const Points3& at, const std::vector<Id>& vertex, const CurveOrderingConfig& config,
            CurveOrderingResult& result) {
  CurveOrder& order = result.order;
  auto& o = order.order;
  const std::size_t k = o.size();
  if (config.axis) {
    std::vector<double> angle(k);
    parallelFor(k, threadsForItems(k),
                [&](std::size_t j) { angle[j] = angleAbout(*config.axis, at[vertex[j]]); });
    double turn = 0.0;  // net angle travelled about the axis
    for (std::size_t j = 0; j + 1 < k; ++j) {
      double d = angle[j + 1] - angle[j];
      if (d > M_PI) d -= 2 * M_PI;
      if (d < -M_PI) d += 2 * M_PI;
      turn += d;
    }
    if (turn < 0.0) {
      reverseOrder(result);
      std::reverse(angle.begin(), angle.end());
    }
    if (order.closed)
      std::rotate(o.begin(), o.begin() + (std::min_element(angle.begin(), angle.end()) - angle.begin()),
                  o.end());
  } else if (order.closed) {
    std::rotate(o.begin(), std::min_element(o.begin(), o.end()), o.end());
    if (k > 2 && o.back() < o[1]) std::reverse(o.begin() + 1, o.end());
  } else if (o.back() < o.front()) {
    reverseOrder(result);
  }
  if (order.closed) result.parameter.clear();  // after a rotation the backbone parameter no longer applies
}

}  // namespace

CurveOrderingResult orderAlongCurve(const Points3& points, const CurveOrderingConfig& config) {
  checkConfig(config);
  const std::size_t n = points.size();
  if (n < 2) throw DataError("ordering needs at least 2 points, got " + std::to_string(n));
  if (n >= kNone) throw DataError("ordering takes fewer than 2^32 - 1 points, got " + std::to_string(n));
  const Renumbered r = renumbered(points);  // by vertex id
  const std::vector<Edge> forest = spanningForest(r, config.neighbours);
  checkSpread(points, forest);

  // Separate curves: components of the forest without the edges that separate curves.
  CurveOrderingResult result;
  const std::vector<char> cut = separatingEdges(r, forest, config, result.breaks);
  BasicDisjointSets<Id> sets(n);
  const Adjacency adj = keptAdjacency(n, forest, cut, sets);
  const Pieces pieces = piecesOf(r.perm, sets);
  countCurves(pieces, config, result);

  // The curve's points along its backbone, neighbours untangled, closed or open, oriented.
  const std::vector<Id> path = backbone(adj, r.perm, pieces.start);
  std::vector<Id> vertex = travelOrder(r, adj, path, pieces.size_of[pieces.root], result);
  untangleNeighbours(r.points, vertex, result.order.order);
  const std::optional<double> helix_turns = unrollHelix(points, r, config, vertex, result);
  decideClosure(points, r.points, vertex, config, result);
  if (helix_turns) {  // open whatever the ends say (a configured closed curve skips the helix order)
    result.closure.closed = result.order.closed = false;
    result.closure.weak = false;
    result.closure.reason =
        fmt::format("{}a helix of {:.3g} turns about the axis",
                    config.closure == Closure::kOpen ? "open as configured: " : "open: ", *helix_turns);
  }
  orient(r.points, vertex, config, result);
  result.largest_gaps = largestGaps(points, result.order, 5);
  return result;
}

}  // namespace spacecurve::curves
