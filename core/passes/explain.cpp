#include "core/passes/explain.h"

#include <algorithm>
#include <cstdio>

#include "core/passes/node_search.h"

namespace ms {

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

std::vector<WorstElement> explain_worst_elements(const Mesh& mesh,
                                                 const std::vector<uint8_t>& movable, Metric metric,
                                                 size_t k) {
  const size_t ne = mesh.num_elements();
  std::vector<double> q(ne);
  for (size_t e = 0; e < ne; ++e) q[e] = element_quality(mesh, e, metric);
  std::vector<uint32_t> order(ne);
  for (size_t e = 0; e < ne; ++e) order[e] = uint32_t(e);
  k = std::min(k, ne);
  std::partial_sort(order.begin(), order.begin() + long(k), order.end(),
                    [&](uint32_t a, uint32_t b) { return q[a] != q[b] ? q[a] < q[b] : a < b; });

  std::vector<WorstElement> out;
  char buf[320];
  for (size_t r = 0; r < k; ++r) {
    WorstElement w;
    w.element = order[r];
    w.quality = q[w.element];
    const uint32_t* v = mesh.element(w.element);
    const int n = mesh.element_size(w.element);
    w.nodes.assign(v, v + n);
    uint32_t free_node = 0;
    for (int i = 0; i < n; ++i)
      if (movable[v[i]]) {
        w.free_nodes++;
        free_node = v[i];
      }
    if (w.free_nodes == 0) {
      w.verdict = WorstVerdict::AllNodesFixed;
      std::snprintf(buf, sizeof buf,
                    "element %u (quality %.4f): all its nodes are fixed or pinned; only a topology "
                    "change or moving the boundary can improve it",
                    w.element, w.quality);
    } else if (w.free_nodes == 1) {
      NodeSearchResult best = best_position_for_node(mesh, free_node, metric);
      w.ceiling = std::max(best.min_quality, w.quality);
      w.ceiling_exact = true;
      for (uint32_t j = mesh.node_elem_offsets[free_node];
           j < mesh.node_elem_offsets[free_node + 1] && w.ceiling_exact; ++j) {
        const uint32_t e = mesh.node_elems[j];
        for (int i = 0; i < mesh.element_size(e); ++i) {
          const uint32_t other = mesh.element(e)[i];
          if (other != free_node && movable[other]) w.ceiling_exact = false;
        }
      }
      const bool at = w.quality >= w.ceiling - 1e-3;
      w.verdict = at && w.ceiling_exact ? WorstVerdict::AtCeiling : WorstVerdict::SingleFreeNode;
      const char* tail = "";
      if (at && w.ceiling_exact)
        tail =
            " (exact: the other corners of its elements are all fixed); at its ceiling: needs "
            "a topology change, not more smoothing";
      else if (at)
        tail =
            " with its neighbours held, and is there; only moving neighbouring nodes too can "
            "lift it";
      else if (w.ceiling_exact)
        tail = " (exact: the other corners of its elements are all fixed)";
      std::snprintf(buf, sizeof buf,
                    "element %u (quality %.4f): one free node (%u); moving it alone reaches at "
                    "most %.4f%s",
                    w.element, w.quality, free_node, w.ceiling, tail);
    } else {
      w.verdict = WorstVerdict::Improvable;
      std::snprintf(buf, sizeof buf,
                    "element %u (quality %.4f): %d free nodes; smoothing can move it", w.element,
                    w.quality, w.free_nodes);
    }
    w.message = buf;
    out.push_back(std::move(w));
  }
  return out;
}

}  // namespace ms
