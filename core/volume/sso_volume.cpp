#include "core/volume/sso_volume.h"

#include <algorithm>

namespace meshsmooth {

namespace {

// Loops over fewer items than this run on one thread (waking the team costs more).
constexpr long kParallelMinItems = 4096;

int team_size(int threads) {
  return threads > 0 ? threads : 0;
}

Vec3 unit_or_zero(Vec3 v) {
  const double len = norm(v);
  return len > 0 ? (1.0 / len) * v : Vec3{};
}

Vec3 cell_centroid(const Vec3* p, int n) {
  Vec3 c{};
  for (int i = 0; i < n; ++i) c += p[i] - p[0];  // relative: exact far from the origin
  return p[0] + (1.0 / n) * c;
}

// Quality of cell c at `x`, or -2 (below every quality) when it is not valid.
double valid_quality_at(const VolumeMesh& mesh, size_t c, VolumeMetric metric,
                        const std::vector<Vec3>& x) {
  Vec3 p[8];
  const uint32_t* v = mesh.cell(c);
  for (int i = 0; i < mesh.cell_size(c); ++i) p[i] = x[v[i]];
  const CellType t = mesh.cell_types[c];
  return cell_is_valid(t, p) ? cell_quality(metric, t, p) : -2.0;
}

void size_buffers(const VolumeMesh& mesh, VolumeSsoBuffers& b) {
  if (b.slots.size() == mesh.node_cells.size() && b.corners.size() == mesh.cell_nodes.size())
    return;
  b.slots.resize(mesh.node_cells.size());
  for (size_t i = 0; i < mesh.num_nodes(); ++i)
    for (uint32_t j = mesh.node_cell_offsets[i]; j < mesh.node_cell_offsets[i + 1]; ++j) {
      const uint32_t c = mesh.node_cells[j];
      const uint32_t* v = mesh.cell(c);
      int local = 0;
      while (v[local] != i) ++local;
      b.slots[j] = mesh.cell_offsets[c] + uint32_t(local);
    }
  b.corners.resize(mesh.cell_nodes.size());
  b.weight.resize(mesh.num_cells());
}

}  // namespace

Vec3 cell_stretch_direction(CellType t, const Vec3* p, int i) {
  if (t == CellType::Tetrahedron) {
    // Away from the centroid of the face opposite corner i (the 3-D form of Figure 1).
    Vec3 face{};
    for (int k = 0; k < 4; ++k)
      if (k != i) face += p[k] - p[i];
    return unit_or_zero(-(1.0 / 3.0) * face);
  }
  if (t == CellType::Pyramid && i == 4) {
    // The apex has four neighbours: along the Newell normal of the base, which points to the
    // apex in a valid pyramid.
    Vec3 n{};
    for (int k = 0; k < 4; ++k) n += cross(p[k] - p[4], p[(k + 1) % 4] - p[4]);
    return unit_or_zero(n);
  }
  // The three edge neighbours (a, b, c) form a right-handed frame at corner i in a valid cell,
  // so (c - a) x (b - a) is the normal of their plane on the side of corner i (Figure 4 in 3-D).
  const CornerTable& corners = cell_corner_table(t);
  for (int k = 0; k < corners.count; ++k)
    if (corners.corner[k][0] == i) {
      const Vec3 a = p[corners.corner[k][1]], b = p[corners.corner[k][2]],
                 c = p[corners.corner[k][3]];
      return unit_or_zero(cross(c - a, b - a));
    }
  return {};
}

VolumeSsoFactors sso_deform_cell(CellType t, const Vec3* p, VolumeMetric metric, double sigma,
                                 Vec3* shrunk, Vec3* stretched) {
  const int n = cell_type_nodes(t);
  VolumeSsoFactors f;
  f.q_before = cell_quality(metric, t, p);
  const double l_mean = cell_mean_edge_length(t, p);
  Vec3 local[8];
  Vec3* sp = stretched ? stretched : local;
  if (!(l_mean > 0)) {
    for (int i = 0; i < n; ++i) shrunk[i] = sp[i] = p[i];
    f.q_after = f.q_before;
    return f;
  }
  // Eq. 4: no stretch for the regular cell (q = 1), so it is a fixed point.
  f.lambda = sigma * (1.0 - f.q_before) * l_mean;
  for (int i = 0; i < n; ++i) sp[i] = p[i] + f.lambda * cell_stretch_direction(t, p, i);
  // Eq. 5: shrink about the original centroid c so the mean edge length is the input's.
  const Vec3 c = cell_centroid(p, n);
  const Vec3 c_stretched = cell_centroid(sp, n);
  const double l_stretched = cell_mean_edge_length(t, sp);
  f.k = l_stretched > 0 ? l_mean / l_stretched : 1.0;
  for (int i = 0; i < n; ++i) shrunk[i] = c + f.k * (sp[i] - c_stretched);
  f.q_after = cell_quality(metric, t, shrunk);
  return f;
}

VolumeGuardReport guard_volume_cycle(const VolumeMesh& mesh, const std::vector<uint8_t>& movable,
                                     const std::vector<Vec3>& current, VolumeMetric metric,
                                     int partial_rounds, int threads, VolumeSsoBuffers& buffers,
                                     std::vector<Vec3>& next) {
  const long nc = long(mesh.num_cells()), nn = long(mesh.num_nodes());
  std::vector<uint8_t>& before = buffers.valid_before;
  std::vector<uint8_t>& offending = buffers.offending;
  std::vector<uint8_t>& pulled = buffers.pulled;
  before.resize(size_t(nc));
  offending.resize(size_t(nc));
  pulled.resize(size_t(nn));
  // The floor: the lowest quality of a valid cell before the cycle. A valid cell offends when
  // the proposal inverts it or puts it below the floor, so the minimum never falls.
  double floor = 1;
#pragma omp parallel for schedule(static)                                     \
    num_threads(team_size(threads)) if (nc > kParallelMinItems) reduction(min \
                                                                          : floor)
  for (long c = 0; c < nc; ++c) {
    const double q = valid_quality_at(mesh, size_t(c), metric, current);
    before[size_t(c)] = q > -2.0;
    if (before[size_t(c)]) floor = std::min(floor, q);
  }
  // Marks the cells valid before the cycle and below the floor at `next`; returns how many.
  const auto mark_offending = [&]() {
    size_t count = 0;
#pragma omp parallel for schedule(static) num_threads(team_size(threads)) \
    if (nc > kParallelMinItems) reduction(+ : count)
    for (long c = 0; c < nc; ++c) {
      offending[size_t(c)] =
          before[size_t(c)] && valid_quality_at(mesh, size_t(c), metric, next) < floor;
      count += offending[size_t(c)];
    }
    return count;
  };
  size_t count = mark_offending();
  VolumeGuardReport report;
  while (count > 0) {
    std::fill(pulled.begin(), pulled.end(), 0);
    for (size_t c = 0; c < size_t(nc); ++c)
      if (offending[c]) {
        const uint32_t* v = mesh.cell(c);
        for (int i = 0; i < mesh.cell_size(c); ++i)
          if (movable[v[i]] &&
              !(next[v[i]].x == current[v[i]].x && next[v[i]].y == current[v[i]].y &&
                next[v[i]].z == current[v[i]].z))
            pulled[v[i]] = 1;
      }
    const bool halfway = report.rounds < partial_rounds;
    size_t moved = 0;
#pragma omp parallel for schedule(static) num_threads(team_size(threads)) \
    if (nn > kParallelMinItems) reduction(+ : moved)
    for (long i = 0; i < nn; ++i)
      if (pulled[size_t(i)]) {
        const Vec3 back = current[size_t(i)];
        next[size_t(i)] = halfway ? back + 0.5 * (next[size_t(i)] - back) : back;
        ++moved;
      }
    report.nodes_reset += moved;
    ++report.rounds;
    // Offending cells whose movable nodes are all back where they were pass again; a cell can
    // newly offend only around a pulled node.
    count = mark_offending();
    if (moved == 0) break;  // only cells with no movable node left: nothing more to pull
  }
  return report;
}

VolumeGuardReport sso_volume_cycle(const VolumeMesh& mesh, const VolumeSsoParams& params,
                                   const std::vector<uint8_t>& movable,
                                   const std::vector<Vec3>& current, VolumeSsoBuffers& buffers,
                                   std::vector<Vec3>& next) {
  size_buffers(mesh, buffers);
  const long nc = long(mesh.num_cells()), nn = long(mesh.num_nodes());
#pragma omp parallel for schedule(static) \
    num_threads(team_size(params.threads)) if (nc > kParallelMinItems)
  for (long c = 0; c < nc; ++c) {
    Vec3 p[8];
    const uint32_t* v = mesh.cell(size_t(c));
    const CellType t = mesh.cell_types[size_t(c)];
    for (int i = 0; i < cell_type_nodes(t); ++i) p[i] = current[v[i]];
    const VolumeSsoFactors f = sso_deform_cell(t, p, params.metric, params.stretch,
                                               buffers.corners.data() + mesh.cell_offsets[c]);
    // Eq. 7's weight: the quality gain of the cell's deformation.
    buffers.weight[size_t(c)] = std::max(f.q_after - f.q_before, params.gain_floor);
  }
  next.resize(size_t(nn));
#pragma omp parallel for schedule(static) \
    num_threads(team_size(params.threads)) if (nn > kParallelMinItems)
  for (long i = 0; i < nn; ++i) {
    const Vec3 x = current[size_t(i)];
    if (!movable[size_t(i)]) {
      next[size_t(i)] = x;
      continue;
    }
    Vec3 sum{};
    double weight = 0;
    for (uint32_t j = mesh.node_cell_offsets[size_t(i)]; j < mesh.node_cell_offsets[size_t(i) + 1];
         ++j) {
      const double w = buffers.weight[mesh.node_cells[j]];
      sum += w * (buffers.corners[buffers.slots[j]] - x);
      weight += w;
    }
    next[size_t(i)] = weight > 0 ? x + (1.0 / weight) * sum : x;
  }
  return guard_volume_cycle(mesh, movable, current, params.metric, params.guard_partial_rounds,
                            params.threads, buffers, next);
}

}  // namespace meshsmooth
