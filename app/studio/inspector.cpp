#include "app/studio/inspector.h"

#include <nlohmann/json.hpp>
#include <vector>

#include "core/smoother/options.h"

namespace meshsmooth::studio {

namespace {

// The corners as element_quality sees them: xy for a planar mesh; for a surface, the element's
// own plane (project_to_own_plane) seen from its loaded normal, mirrored when it has turned
// against it. Projecting a surface element onto xy instead scores a tilted element by its
// shadow (a bunny's element of quality 0.85 read -0.27).
std::vector<Vec2> element_corners(const Mesh& mesh, size_t e) {
  const uint32_t* v = mesh.element(e);
  const int n = mesh.element_size(e);
  std::vector<Vec2> corners(static_cast<size_t>(n));
  if (mesh.dim == 2) {
    for (int k = 0; k < n; ++k) corners[size_t(k)] = xy(mesh.points[v[k]]);
    return corners;
  }
  std::vector<Vec3> p(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) p[size_t(k)] = mesh.points[v[k]];
  const Vec3 ref = e < mesh.ref_normals.size() ? mesh.ref_normals[e] : Vec3{0, 0, 1};
  double sign = 1.0;
  if (!project_to_own_plane(p.data(), n, ref, corners.data(), &sign))
    return std::vector<Vec2>(size_t(n), Vec2{0, 0});  // no plane: a point, quality 0
  if (sign < 0)
    for (Vec2& c : corners) c.y = -c.y;
  return corners;
}

}  // namespace

InspectedElement inspect_element(const Document& doc, size_t e) {
  const SmoothOptions& o = doc.smooth_options();
  const Metric lambda_metric =
      o.sso.lambda_metric == Metric::Auto ? doc.metric() : o.sso.lambda_metric;
  InspectedElement out;
  out.element = e;
  out.sigma = effective_options(o).sso.stretch;
  out.deformation =
      deform_element(element_corners(doc.mesh(), e), doc.metric(), out.sigma, lambda_metric);
  return out;
}

std::string inspected_json(const Document& doc, const InspectedElement& inspected) {
  const SsoFactors& f = inspected.deformation.factors;
  nlohmann::json j = {
      {"element", inspected.element}, {"nodes", inspected.deformation.corners.size()},
      {"q_before", f.q_before},       {"q_after", f.q_after},
      {"lambda", f.lambda},           {"k", f.k},
      {"sigma", inspected.sigma},     {"metric", metric_name(doc.metric())}};
  return j.dump();
}

}  // namespace meshsmooth::studio
