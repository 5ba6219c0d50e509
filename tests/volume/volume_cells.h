// Single cells for the volume tests: the regular cell of each type (unit edges, Gmsh order) and
// seeded valid distortions of it.
#pragma once
#include <cmath>
#include <vector>

#include "core/volume/volume_quality.h"
#include "generate/random.h"

namespace meshsmooth {

inline constexpr CellType kCellTypes[] = {CellType::Tetrahedron, CellType::Hexahedron,
                                          CellType::Prism, CellType::Pyramid};

inline std::vector<Vec3> regular_cell(CellType t) {
  const double s3 = std::sqrt(3.0);
  switch (t) {
    case CellType::Tetrahedron:
      return {{0, 0, 0}, {1, 0, 0}, {0.5, s3 / 2, 0}, {0.5, s3 / 6, std::sqrt(2.0 / 3.0)}};
    case CellType::Hexahedron:
      return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
              {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    case CellType::Prism:
      return {{0, 0, 0}, {1, 0, 0}, {0.5, s3 / 2, 0}, {0, 0, 1}, {1, 0, 1}, {0.5, s3 / 2, 1}};
    case CellType::Pyramid:
      return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, std::sqrt(0.5)}};
  }
  return {};
}

/// The regular cell with every corner moved by up to `amplitude` per axis, retried until valid.
inline std::vector<Vec3> distorted_cell(CellType t, uint64_t seed, double amplitude = 0.3) {
  SeededRandom rng(seed);
  const std::vector<Vec3> regular = regular_cell(t);
  for (;;) {
    std::vector<Vec3> p = regular;
    for (Vec3& v : p)
      v += Vec3{rng.uniform(-amplitude, amplitude), rng.uniform(-amplitude, amplitude),
                rng.uniform(-amplitude, amplitude)};
    if (cell_is_valid(t, p.data())) return p;
  }
}

}  // namespace meshsmooth
