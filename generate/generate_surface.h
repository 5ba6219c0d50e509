// Seeded surface meshes in space for the surface smoother (SSO-QEM, core/surface/sso_surface.h): a
// noisy sphere and a CAD-like part with sharp edges. Deterministic for a given seed
// (generate/random.h), validated (topology built, reference normals outward), and with every node
// exactly on the true surface: the jitter moves nodes within the surface (and feature nodes along
// their feature line), so the quality is poor but the shape is exact, as on a scanned or
// CAD-exported mesh.
#pragma once
#include <cstdint>

#include "generate/generate.h"

namespace meshsmooth {

struct NoisySphereOptions {
  uint64_t seed = 1;
  int subdivisions = 4;  ///< icosahedron split this many times: 20 * 4^s triangles (4: 5,120)
  double radius = 1.0;
  /// Tangential jitter of every node, fraction of its mean edge length (a move that would make
  /// one of its triangles worse than quality_floor or flip it is retried smaller). 0.45 takes
  /// the mean radius ratio from 0.95 to 0.78 (seed 1, 5,120 triangles), minimum 0.05.
  double jitter = 0.45;
  /// Radial noise, fraction of the node's mean edge length, uniform in +-: 0 keeps every node on
  /// the sphere (then the mesh is within its chord error of the sphere).
  double radial_noise = 0.0;
  /// A jitter move is kept only when every element of the node keeps at least this radius ratio
  /// (0.05; 1e-4 plants slivers, whose normals are noise).
  double quality_floor = 0.05;
};
/// A subdivided icosahedron projected onto the sphere, nodes jittered along the sphere.
GeneratedMesh generate_noisy_sphere(const NoisySphereOptions& options);

struct HoledBlockOptions {
  uint64_t seed = 1;
  int around = 64;   ///< segments around the hole and the outline (a multiple of 8)
  int radial = 8;    ///< layers from the hole's rim to the outline on the top and bottom faces
  int vertical = 8;  ///< layers from bottom to top on the outer and the hole's walls
  double width = 2.0, height = 1.0, hole_radius = 0.5;
  /// Jitter as NoisySphereOptions::jitter; face nodes move in their face, wall nodes on their
  /// wall, feature-edge nodes along their edge, the 8 box corners stay. 0.45: mean radius ratio
  /// 0.65, minimum 0.05 (seed 1, default size).
  double jitter = 0.45;
  /// A jitter move is kept only when every element of the node keeps at least this radius ratio
  /// (0.05; 1e-4 plants slivers, whose normals are noise).
  double quality_floor = 0.05;
  bool quads = false;  ///< keep the quads (a quad CAD surface; the cylinder's are not planar)
};
/// A square block [-w/2, w/2]^2 x [0, h] with a cylindrical hole of the given radius along z: 4
/// planar outer walls, planar top and bottom faces, the cylinder wall; 90-degree feature edges at
/// the outline, the vertical box edges and both rims of the hole. A closed surface of genus 1,
/// triangles (quads split along their shorter diagonal) or quads, normals outward.
/// 2 * around * (2 * radial + 2 * vertical) triangles (default 4,096), half as many quads.
GeneratedMesh generate_holed_block(const HoledBlockOptions& options);

struct SurfaceJitterOptions {
  uint64_t seed = 1;
  /// As NoisySphereOptions::jitter. 0.45 takes the bunny of assets/ from mean radius ratio 0.87
  /// to about the paper's starting quality for its bunny (0.63).
  double jitter = 0.45;
  /// Nodes on edges sharper than this (core/surface/features.h) and boundary nodes stay, so the
  /// input's sharp features are kept exactly.
  double feature_angle_deg = 30.0;
  /// A jitter move is kept only when every element of the node keeps at least this radius ratio
  /// (0.05; 1e-4 plants slivers, whose normals are noise).
  double quality_floor = 0.05;
};
/// The input surface with its nodes jittered along it: each free node moved in its tangent plane
/// and put back onto the input's triangles (closest point), a move kept when none of its elements
/// falls below quality_floor or flips. Same connectivity; every node on the input surface.
GeneratedMesh generate_jittered_surface(const Mesh& surface, const SurfaceJitterOptions& options);

}  // namespace meshsmooth
