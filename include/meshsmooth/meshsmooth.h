// meshsmooth's public API in one include: the mesh and its validation, reading and writing files,
// quality metrics and statistics, the Smoother with its options and option table, and the
// space-filling-curve renumbering. Each function's preconditions and errors are documented where
// it is declared and gathered in docs/api.md. Link the CMake target meshsmooth::core
// (find_package(meshsmooth)) or `pkg-config --cflags --libs meshsmooth`.
//
// Errors: bad input (a malformed file, a mesh that fails validation, an option out of its bounds)
// throws meshsmooth::MeshError, whose what() is one line naming the file and the line or element,
// as the command-line tool prints it; a misuse of the API (an array of the wrong size) throws
// std::invalid_argument.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/io.h"
#include "core/mesh/error.h"
#include "core/mesh/mesh.h"
#include "core/mesh/reorder.h"
#include "core/quality/quality.h"
#include "core/quality/stats.h"
#include "core/smoother/option_table.h"
#include "core/smoother/options.h"
#include "core/smoother/smoother.h"
#include "core/smoother/user_order.h"

namespace meshsmooth {

/// The library's version, "MAJOR.MINOR.PATCH" (the CMake package's version).
const char* version();

/// A mesh from plain arrays, validated as read_mesh() validates a file (validate_mesh()):
/// `points` holds num_points points of `point_dim` (2: x y, z = 0; or 3: x y z) doubles each;
/// element e has the nodes nodes[offsets[e] .. offsets[e + 1]) (0-based), so `offsets` holds
/// num_elements + 1 entries starting at 0. Planar elements may be given either way round: they are
/// oriented counter-clockwise (a part given clockwise is reversed, as the report says).
/// `nodes` holds offsets[num_elements] indices. Throws MeshError naming `source` for offsets that
/// do not start at 0 or that decrease, and for anything validate_mesh() refuses (a node index out
/// of range, fewer than 3 or more than 64 corners, a repeated node, a non-finite coordinate, a
/// non-manifold edge, neighbours of opposite orientation); std::invalid_argument for point_dim
/// other than 2 or
/// 3. Copies the arrays once. Cost O(points + corners log corners).
Mesh mesh_from_arrays(const double* points, size_t num_points, int point_dim,
                      const uint32_t* offsets, size_t num_elements, const uint32_t* nodes,
                      const std::string& source = "arrays", ValidationReport* report = nullptr);
/// The same with 64-bit signed indices (NumPy's default integer), read in place; an offset or a
/// node index that is negative or out of range throws MeshError naming the element.
Mesh mesh_from_arrays(const double* points, size_t num_points, int point_dim,
                      const int64_t* offsets, size_t num_elements, const int64_t* nodes,
                      const std::string& source = "arrays", ValidationReport* report = nullptr);

}  // namespace meshsmooth
