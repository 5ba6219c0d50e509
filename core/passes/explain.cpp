#include "core/passes/explain.h"

#include <algorithm>
#include <cstdio>

#include "core/passes/node_search.h"
#include "core/passes/surface_node_search.h"

namespace meshsmooth {

const char* verdict_name(WorstVerdict v) {
  switch (v) {
    case WorstVerdict::AllNodesFixed:
      return "all-nodes-fixed";
    case WorstVerdict::AtCeiling:
      return "at-ceiling";
    case WorstVerdict::SingleFreeNode:
      return "single-free-node";
    case WorstVerdict::Improvable:
      return "improvable";
  }
  return "?";
}

namespace {

constexpr int kFreedoms = int(NodeFreedom::FeatureCorner) + 1;

// What a node of this freedom is, for a count ("2 feature corners") or alone ("on the surface").
const char* freedom_words(NodeFreedom f, bool surface, bool plural) {
  switch (f) {
    case NodeFreedom::Free:
      return surface ? "on the surface" : "free in the plane";
    case NodeFreedom::Sliding:
      return surface ? "on a feature line" : "sliding on the boundary";
    case NodeFreedom::Pinned:
      return "pinned";
    case NodeFreedom::FixedBoundary:
      return plural ? "fixed boundary nodes" : "fixed boundary node";
    case NodeFreedom::FeatureCorner:
      return plural ? "feature corners" : "feature corner";
  }
  return "?";
}

// "2 feature corners, 1 pinned" over the element's nodes whose freedom `pick` accepts.
std::string freedom_counts(const WorstElement& w, bool surface, bool (*pick)(NodeFreedom)) {
  int count[kFreedoms] = {};
  for (NodeFreedom f : w.freedom)
    if (pick(f)) count[int(f)]++;
  std::string out;
  for (int f = 0; f < kFreedoms; ++f) {
    if (!count[f]) continue;
    if (!out.empty()) out += ", ";
    out += std::to_string(count[f]) + " " + freedom_words(NodeFreedom(f), surface, count[f] > 1);
  }
  return out;
}

bool fixed(NodeFreedom f) {
  return !can_move(f);
}

// What could change an element whose nodes are all fixed, besides a topology change.
std::string remedies(const WorstElement& w) {
  bool pinned = false, boundary = false, corner = false;
  for (NodeFreedom f : w.freedom) {
    pinned |= f == NodeFreedom::Pinned;
    boundary |= f == NodeFreedom::FixedBoundary;
    corner |= f == NodeFreedom::FeatureCorner;
  }
  std::string out = "a topology change";
  if (pinned) out += ", unpinning";
  if (boundary) out += ", a sliding boundary";
  if (corner) out += ", a larger feature angle";
  return out;
}

// Where the single free node's search went, for "the best position ... allows". A planar
// mesh's sliding node is searched in the plane too (node_search.h), a bound on what sliding
// reaches.
const char* domain(NodeFreedom f, bool surface) {
  if (!surface) return "the plane";
  return f == NodeFreedom::Sliding ? "its feature line" : "the surface";
}

void explain_single_free_node(const Mesh& mesh, const std::vector<NodeFreedom>& freedom,
                              Metric metric, const NodePlacement& place, uint32_t free_node,
                              NodeFreedom free_kind, WorstElement& w) {
  const bool surface = mesh.dim == 3;
  const double best =
      surface ? best_surface_position_for_node(mesh, free_node, metric, place).min_quality
              : best_position_for_node(mesh, free_node, metric).min_quality;
  w.ceiling = std::max(best, w.quality);
  w.ceiling_exact = true;
  for (uint32_t j = mesh.node_elem_offsets[free_node];
       j < mesh.node_elem_offsets[free_node + 1] && w.ceiling_exact; ++j) {
    const uint32_t e = mesh.node_elems[j];
    for (int i = 0; i < mesh.element_size(e); ++i) {
      const uint32_t other = mesh.element(e)[i];
      if (other != free_node && can_move(freedom[other])) w.ceiling_exact = false;
    }
  }
  const bool at = w.quality >= w.ceiling - 1e-3;
  w.verdict = at && w.ceiling_exact ? WorstVerdict::AtCeiling : WorstVerdict::SingleFreeNode;
  char buf[400];
  const char* kind = freedom_words(free_kind, surface, false);
  if (at) {
    std::snprintf(buf, sizeof buf,
                  "element %u (quality %.4f): its only free node (%u, %s) is at the best position "
                  "%s allows (q %.4f)%s",
                  w.element, w.quality, free_node, kind, domain(free_kind, surface), w.ceiling,
                  w.ceiling_exact ? ", and the other corners of its elements are all fixed: it "
                                    "needs a topology change, not more smoothing"
                                  : " with its neighbours held; only moving neighbouring nodes "
                                    "too can lift it");
  } else {
    std::snprintf(
        buf, sizeof buf,
        "element %u (quality %.4f): one free node (%u, %s); moving it alone on %s "
        "reaches at most %.4f%s",
        w.element, w.quality, free_node, kind, domain(free_kind, surface), w.ceiling,
        w.ceiling_exact ? " (exact: the other corners of its elements are all fixed)" : "");
  }
  w.message = buf;
}

}  // namespace

WorstElement explain_element(const Mesh& mesh, const std::vector<NodeFreedom>& freedom,
                             Metric metric, uint32_t element, const NodePlacement& place) {
  const bool surface = mesh.dim == 3;
  char buf[400];
  WorstElement w;
  w.element = element;
  w.quality = element_quality(mesh, element, metric);
  const uint32_t* v = mesh.element(element);
  const int n = mesh.element_size(element);
  w.nodes.assign(v, v + n);
  uint32_t free_node = 0;
  for (int i = 0; i < n; ++i) {
    w.freedom.push_back(freedom[v[i]]);
    if (can_move(freedom[v[i]])) {
      w.free_nodes++;
      free_node = v[i];
    }
  }
  if (w.free_nodes == 0) {
    w.verdict = WorstVerdict::AllNodesFixed;
    std::snprintf(buf, sizeof buf,
                  "element %u (quality %.4f): all %d nodes are fixed (%s): no smoothing can "
                  "change it, only %s",
                  w.element, w.quality, n, freedom_counts(w, surface, fixed).c_str(),
                  remedies(w).c_str());
    w.message = buf;
  } else if (w.free_nodes == 1) {
    explain_single_free_node(mesh, freedom, metric, place, free_node, freedom[free_node], w);
  } else {
    w.verdict = WorstVerdict::Improvable;
    std::snprintf(buf, sizeof buf,
                  "element %u (quality %.4f): %d free nodes (%s); smoothing can move it", w.element,
                  w.quality, w.free_nodes, freedom_counts(w, surface, can_move).c_str());
    w.message = buf;
  }
  return w;
}

std::vector<WorstElement> explain_worst_elements(const Mesh& mesh,
                                                 const std::vector<NodeFreedom>& freedom,
                                                 Metric metric, size_t k,
                                                 const NodePlacement& place) {
  const size_t ne = mesh.num_elements();
  std::vector<double> q(ne);
  for (size_t e = 0; e < ne; ++e) q[e] = element_quality(mesh, e, metric);
  std::vector<uint32_t> order(ne);
  for (size_t e = 0; e < ne; ++e) order[e] = uint32_t(e);
  k = std::min(k, ne);
  std::partial_sort(order.begin(), order.begin() + long(k), order.end(),
                    [&](uint32_t a, uint32_t b) { return q[a] != q[b] ? q[a] < q[b] : a < b; });

  std::vector<WorstElement> out;
  for (size_t r = 0; r < k; ++r)
    out.push_back(explain_element(mesh, freedom, metric, order[r], place));
  return out;
}

std::vector<WorstElement> explain_worst_elements(const Mesh& mesh,
                                                 const std::vector<uint8_t>& movable, Metric metric,
                                                 size_t k) {
  std::vector<NodeFreedom> freedom(mesh.num_nodes());
  for (size_t i = 0; i < freedom.size(); ++i)
    freedom[i] = movable[i]                                 ? NodeFreedom::Free
                 : i < mesh.pinned.size() && mesh.pinned[i] ? NodeFreedom::Pinned
                                                            : NodeFreedom::FixedBoundary;
  return explain_worst_elements(mesh, freedom, metric, k);
}

}  // namespace meshsmooth
