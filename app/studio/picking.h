// What is under the cursor: the nearest node within a radius, the element containing a point.
// GL-free; brute force over the mesh (O(nodes) / O(corners) per query, a few ms for a million
// elements), which is enough for a hover query per frame.
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

#include "app/studio/camera3d.h"
#include "core/mesh/mesh.h"

namespace meshsmooth::studio {

/// The node closest to `p` (xy) within `radius`, if any.
std::optional<size_t> nearest_node(const Mesh& mesh, Vec2 p, double radius);

/// An element whose polygon contains `p` (even-odd rule, so inverted elements are found too).
std::optional<size_t> element_at(const Mesh& mesh, Vec2 p);

/// Where a ray first meets a surface mesh: the element and the ray parameter (distance along the
/// unit direction).
struct RayHit {
  size_t element = 0;
  double t = 0;
};

/// The nearest element the ray hits (each polygon fanned from its first corner, as drawn; both
/// sides count). Brute force: O(corners) per query, about a millisecond per 100k triangles.
std::optional<RayHit> ray_cast(const Mesh& mesh, const Ray& ray);

/// The visible node nearest to the pixel `screen` within `radius_px` pixels in the 3D view: a node
/// counts when it is not farther along the view than the surface the pixel's ray first meets
/// (`surface_depth` from ray_cast, or +inf where the ray misses), so nodes behind the surface are
/// not picked. `tolerance` is the depth slack, in world units.
std::optional<size_t> nearest_node_3d(const Mesh& mesh, const Camera3D& camera, Viewport vp,
                                      Vec2 screen, double radius_px, double surface_depth,
                                      double tolerance);

/// Box select on a surface: the nodes (used by some element) whose projections lie in the screen
/// box with corners `a` and `b` (pixels) and that are visible there. Visibility comes from a
/// depth buffer of the box rasterised on the CPU from the fanned polygons (nearest surface at
/// each pixel centre, 1/depth interpolated, exact under perspective): a node counts when its
/// depth is at most the surface's at its pixel plus `tolerance` (world units), or when no surface
/// covers the pixel. Cost O(corners + box pixels); the box is clipped to the viewport.
std::vector<size_t> visible_nodes_in_box(const Mesh& mesh, const Camera3D& camera, Viewport vp,
                                         Vec2 a, Vec2 b, double tolerance);

/// Even-odd point-in-polygon test.
bool polygon_contains(const Vec2* poly, int n, Vec2 p);

}  // namespace meshsmooth::studio
