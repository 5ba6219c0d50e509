#include "core/passes/guard.h"

#include <algorithm>

#include "core/mesh/geometry.h"
#include "core/planar/sso.h"

namespace meshsmooth {

namespace {

bool differs(Vec2 a, Vec2 b) {
  return a.x != b.x || a.y != b.y;
}
bool differs(Vec3 a, Vec3 b) {
  return a.x != b.x || a.y != b.y || a.z != b.z;
}

// offending[i] = 1 for every movable node of a rejected element (or an extra offender); true
// when there is one.
bool mark_offending(const Mesh& mesh, const std::vector<uint8_t>& movable,
                    const std::vector<uint8_t>& accepted, const GuardExtraOffenders& extra,
                    std::vector<uint8_t>& offending) {
  const long nn = long(mesh.num_nodes());
  bool any = false;
#pragma omp parallel for schedule(static) reduction(|| : any) if (nn >= kParallelMinItems)
  for (long i = 0; i < nn; ++i) {
    uint8_t off = 0;
    if (movable[size_t(i)]) {
      off = extra.nodes ? extra.nodes[i] : 0;
      for (uint32_t j = mesh.node_elem_offsets[size_t(i)];
           j < mesh.node_elem_offsets[size_t(i) + 1]; ++j) {
        const uint32_t e = mesh.node_elems[j];
        off |= uint8_t(accepted[e] ^ 1);
        if (extra.elements) off |= extra.elements[e];
      }
    }
    offending[size_t(i)] = off;
    any = any || off;
  }
  return any;
}

// Tests again, each once, the elements around the nodes with nodes[i] set (the others keep their
// verdict); returns the new count of rejected elements.
template <class Point>
size_t recheck_around(const Mesh& mesh, const std::vector<uint8_t>& nodes,
                      std::vector<uint8_t>& accepted, size_t rejected,
                      const GuardedCycle<Point>& cycle, GuardBuffers& b) {
  b.recheck_mark.resize(mesh.num_elements(), 0);
  if (++b.stamp == 0) {  // wrapped: old marks would read as this round's
    std::fill(b.recheck_mark.begin(), b.recheck_mark.end(), 0u);
    b.stamp = 1;
  }
  b.recheck.clear();
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (!nodes[i]) continue;
    for (uint32_t j = mesh.node_elem_offsets[i]; j < mesh.node_elem_offsets[i + 1]; ++j) {
      const uint32_t e = mesh.node_elems[j];
      if (b.recheck_mark[e] == b.stamp) continue;
      b.recheck_mark[e] = b.stamp;
      b.recheck.push_back(e);
    }
  }
  const long count = long(b.recheck.size());
  size_t now_rejected = 0, now_accepted = 0;  // integer sums: the same for any thread count
#pragma omp parallel for schedule(static) reduction(+ : now_rejected, now_accepted) \
    if (count >= kParallelMinItems)
  for (long k = 0; k < count; ++k) {
    const uint32_t e = b.recheck[size_t(k)];
    const uint8_t v = cycle.accepts(e) ? 1 : 0;
    now_rejected += accepted[e] && !v ? 1 : 0;
    now_accepted += !accepted[e] && v ? 1 : 0;
    accepted[e] = v;
  }
  return rejected + now_rejected - now_accepted;
}

}  // namespace

template <class Point>
GuardReport pull_back_rejected(const Mesh& mesh, const std::vector<uint8_t>& movable,
                               const std::vector<Point>& previous,
                               const std::vector<Point>& current, std::vector<uint8_t>& accepted,
                               size_t rejected, int partial_rounds, GuardedCycle<Point>& cycle,
                               GuardBuffers& b) {
  const long nn = long(mesh.num_nodes());
  GuardReport report;
  b.pulled.assign(size_t(nn), 0);
  b.offending.resize(size_t(nn));
  for (int round = 0;; ++round) {
    const GuardExtraOffenders extra = cycle.extra_offenders();
    if (rejected == 0 && extra.count == 0) break;
    // Offenders whose every node is fixed cannot be pulled back: they stay.
    if (!mark_offending(mesh, movable, accepted, extra, b.offending)) break;
    report.rounds = round + 1;
    // Halfway back first: the move was mostly right, and a full reset would stall the node at
    // the same place cycle after cycle.
    const bool partial = round < partial_rounds;
    bool changed = false;
#pragma omp parallel for schedule(static) reduction(|| : changed) if (nn >= kParallelMinItems)
    for (long i = 0; i < nn; ++i) {
      if (!b.offending[size_t(i)]) continue;
      b.pulled[size_t(i)] = 1;
      const Point back = previous[size_t(i)];
      const Point cur = current[size_t(i)];
      const Point x = partial ? cycle.constrain(size_t(i), 0.5 * (cur + back), back) : back;
      changed = changed || differs(x, cur);
      cycle.place(size_t(i), x);
    }
    if (!partial && !changed) {
      // Every offender is back already and something still offends (an extra offender whose
      // nearest element changed): the whole previous state comes back.
      for (long i = 0; i < nn; ++i) {
        const bool moved = movable[size_t(i)] && differs(current[size_t(i)], previous[size_t(i)]);
        b.offending[size_t(i)] = moved ? 1 : 0;
        if (!moved) continue;
        b.pulled[size_t(i)] = 1;
        cycle.place(size_t(i), previous[size_t(i)]);
      }
      cycle.restored_all();
      rejected = recheck_around(mesh, b.offending, accepted, rejected, cycle, b);
      break;
    }
    rejected = recheck_around(mesh, b.offending, accepted, rejected, cycle, b);
  }
  for (uint8_t p : b.pulled) report.nodes_reset += p;
  report.rejected = rejected;
  return report;
}

template GuardReport pull_back_rejected<Vec2>(const Mesh&, const std::vector<uint8_t>&,
                                              const std::vector<Vec2>&, const std::vector<Vec2>&,
                                              std::vector<uint8_t>&, size_t, int,
                                              GuardedCycle<Vec2>&, GuardBuffers&);
template GuardReport pull_back_rejected<Vec3>(const Mesh&, const std::vector<uint8_t>&,
                                              const std::vector<Vec3>&, const std::vector<Vec3>&,
                                              std::vector<uint8_t>&, size_t, int,
                                              GuardedCycle<Vec3>&, GuardBuffers&);

}  // namespace meshsmooth
