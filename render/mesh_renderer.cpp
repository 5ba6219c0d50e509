#include "render/mesh_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "render/gl.h"
#include "render/triangulate.h"
#include "render/vertex_clustering.h"

namespace meshsmooth::render {

namespace {

// Positions are relative to the renderer's origin; modelview takes them to eye coordinates (the
// identity in 2D, where mvp is the orthographic pixel mapping).
const char* kFillVs = R"(#version 330 core
layout(location = 0) in vec3 pos;
uniform mat4 mvp;
uniform mat4 modelview;
out vec3 v_eye;
void main() {
  v_eye = (modelview * vec4(pos, 1.0)).xyz;
  gl_Position = mvp * vec4(pos, 1.0);
}
)";

// Flat colour per element: triangle -> element -> quality -> colour map (invalid: magenta).
const char* kFillFs = R"(#version 330 core
uniform usamplerBuffer tri_elem;
uniform samplerBuffer elem_quality;
uniform sampler2D colormap;
uniform vec2 range;
uniform int reversed;
uniform vec3 invalid_color;
uniform int highlight;
uniform vec2 highlight_range;
uniform int lit;
uniform int primitive_base;  // gl_PrimitiveID restarts at 0 in every draw call (one per run)
in vec3 v_eye;
out vec4 color;
void main() {
  uint e = texelFetch(tri_elem, primitive_base + gl_PrimitiveID).r;
  float q = texelFetch(elem_quality, int(e)).r;
  vec3 c;
  if (!(q > 0.0)) {
    c = invalid_color;
  } else {
    float span = range.y - range.x;
    float t = span > 0.0 ? clamp((q - range.x) / span, 0.0, 1.0) : 0.5;
    if (reversed != 0) t = 1.0 - t;
    c = texture(colormap, vec2((t * 255.0 + 0.5) / 256.0, 0.5)).rgb;
  }
  if (highlight != 0 && (q < highlight_range.x || q > highlight_range.y))
    c = mix(c, vec3(0.35), 0.8);
  if (lit != 0) {
    // Headlight: the light sits at the eye, so the Lambert term is the cosine between the flat
    // face normal (from the screen-space derivatives of the eye position) and the view ray;
    // abs() lights both sides. Ambient 0.3 keeps grazing faces readable.
    vec3 n = normalize(cross(dFdx(v_eye), dFdy(v_eye)));
    float lambert = abs(dot(n, normalize(-v_eye)));
    c *= 0.3 + 0.7 * lambert;
  }
  color = vec4(c, 1.0);
}
)";

const char* kLineFs = R"(#version 330 core
uniform vec4 line_color;
out vec4 color;
void main() { color = line_color; }
)";

// Nodes: selected cyan, pinned orange, boundary dark, interior light; mode 1 draws only pinned and
// selected nodes, mode 2 all of them.
const char* kPointVs = R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in uint flags;
uniform mat4 mvp;
uniform int mode;
flat out uint v_flags;
void main() {
  v_flags = flags;
  bool marked = (flags & 6u) != 0u;
  if (mode == 0 || (mode == 1 && !marked)) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume: not drawn
    gl_PointSize = 1.0;
    return;
  }
  gl_Position = mvp * vec4(pos, 1.0);
  gl_PointSize = (flags & 4u) != 0u ? 7.0 : ((flags & 2u) != 0u ? 5.0 : 4.0);
}
)";

const char* kPointFs = R"(#version 330 core
flat in uint v_flags;
out vec4 color;
void main() {
  if ((v_flags & 4u) != 0u) color = vec4(0.0, 0.9, 1.0, 1.0);
  else if ((v_flags & 2u) != 0u) color = vec4(1.0, 0.55, 0.0, 1.0);
  else if ((v_flags & 1u) != 0u) color = vec4(0.1, 0.1, 0.1, 1.0);
  else color = vec4(0.95, 0.95, 0.95, 1.0);
}
)";

// Marked lines wider than the one pixel a core context draws: each segment becomes a quad of
// `width` pixels across, in screen space, at the segment's own depth.
const char* kWideLineVs = R"(#version 330 core
layout(location = 0) in vec3 pos;
uniform mat4 mvp;
void main() { gl_Position = mvp * vec4(pos, 1.0); }
)";

const char* kWideLineGs = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 viewport;  // pixels
uniform float width;    // pixels
void main() {
  vec4 a = gl_in[0].gl_Position, b = gl_in[1].gl_Position;
  if (a.w <= 0.0 || b.w <= 0.0) return;  // behind the eye
  vec2 half_viewport = 0.5 * viewport;
  vec2 d = (b.xy / b.w - a.xy / a.w) * half_viewport;
  float len = length(d);
  vec2 across = len > 0.0 ? vec2(-d.y, d.x) / len : vec2(0.0, 1.0);
  vec2 offset = 0.5 * width * across / half_viewport;  // NDC units
  gl_Position = vec4(a.xy + offset * a.w, a.zw);
  EmitVertex();
  gl_Position = vec4(a.xy - offset * a.w, a.zw);
  EmitVertex();
  gl_Position = vec4(b.xy + offset * b.w, b.zw);
  EmitVertex();
  gl_Position = vec4(b.xy - offset * b.w, b.zw);
  EmitVertex();
  EndPrimitive();
}
)";

// Mesh edges (and the ghost's) fade with their length on screen: from nothing at
// kEdgeFadeStart pixels to full at kEdgeFadeEnd, so that a fine region or a large surface
// keeps its colours instead of turning into a black mat of edges, while coarse regions of the
// same mesh keep theirs.
const char* kFadingEdgeGs = R"(#version 330 core
layout(lines) in;
layout(line_strip, max_vertices = 2) out;
uniform vec2 viewport;  // pixels
uniform vec2 fade;      // pixels: no edge at fade.x, the full edge at fade.y
out float v_alpha;
void main() {
  vec4 a = gl_in[0].gl_Position, b = gl_in[1].gl_Position;
  if (a.w <= 0.0 || b.w <= 0.0) return;  // behind the eye
  float len = length((b.xy / b.w - a.xy / a.w) * 0.5 * viewport);
  float alpha = clamp((len - fade.x) / (fade.y - fade.x), 0.0, 1.0);
  if (alpha <= 0.0) return;
  v_alpha = alpha;
  gl_Position = a;
  EmitVertex();
  v_alpha = alpha;
  gl_Position = b;
  EmitVertex();
  EndPrimitive();
}
)";

const char* kFadingEdgeFs = R"(#version 330 core
uniform vec4 line_color;
in float v_alpha;
out vec4 color;
void main() { color = vec4(line_color.rgb, line_color.a * v_alpha); }
)";

unsigned compile(GLenum type, const char* src) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader compilation failed: ") + log);
  }
  return s;
}

// `gs` may be null (no geometry shader).
unsigned link(const char* vs, const char* fs, const char* gs = nullptr) {
  GLuint p = glCreateProgram();
  GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
  GLuint g = gs ? compile(GL_GEOMETRY_SHADER, gs) : 0;
  glAttachShader(p, v);
  glAttachShader(p, f);
  if (g) glAttachShader(p, g);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  if (g) glDeleteShader(g);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader link failed: ") + log);
  }
  return p;
}

using Mat4 = std::array<double, 16>;  // column-major

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 c{};
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[4 * k + row] * b[4 * col + k];
      c[4 * col + row] = s;
    }
  return c;
}

void set_matrix(unsigned program, const char* name, const Mat4& m) {
  float f[16];
  for (int i = 0; i < 16; ++i) f[i] = float(m[size_t(i)]);
  glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, f);
}

// The matrices are composed in double with the origin shift folded in, so that float positions
// near zero keep their precision.
Mat4 set_view_uniforms(unsigned program, const ViewTransform& v, double ox, double oy, double oz) {
  Mat4 mvp{}, modelview{};
  if (v.perspective) {
    const Mat4 shift{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, ox, oy, oz, 1};
    modelview = multiply(v.view_matrix, shift);
    mvp = multiply(v.projection_matrix, modelview);
  } else {
    // x_ndc = (x + ox - center_x) * 2 scale / width, likewise y; z = 0.
    const double sx = 2.0 * v.scale / v.width, sy = 2.0 * v.scale / v.height;
    mvp = {sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, 0, 0, sx * (ox - v.center_x), sy * (oy - v.center_y),
           0,  1};
    modelview = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  }
  set_matrix(program, "mvp", mvp);
  if (glGetUniformLocation(program, "modelview") >= 0) set_matrix(program, "modelview", modelview);
  return mvp;
}

// The same mvp without a program (for culling only).
Mat4 view_mvp(const ViewTransform& v, double ox, double oy, double oz) {
  if (v.perspective) {
    const Mat4 shift{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, ox, oy, oz, 1};
    return multiply(v.projection_matrix, multiply(v.view_matrix, shift));
  }
  const double sx = 2.0 * v.scale / v.width, sy = 2.0 * v.scale / v.height;
  return {sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, 0, 0, sx * (ox - v.center_x), sy * (oy - v.center_y),
          0,  1};
}

}  // namespace

MeshRenderer::MeshRenderer() {
  fill_program_ = link(kFillVs, kFillFs);
  line_program_ = link(kFillVs, kLineFs);
  point_program_ = link(kPointVs, kPointFs);
  wide_line_program_ = link(kWideLineVs, kLineFs, kWideLineGs);
  edge_program_ = link(kWideLineVs, kFadingEdgeFs, kFadingEdgeGs);
  GLuint vaos[4], bufs[7], texs[3];
  glGenVertexArrays(4, vaos);
  glGenBuffers(7, bufs);
  glGenTextures(3, texs);
  vao_fill_ = vaos[0];
  vao_edges_ = vaos[1];
  vao_ghost_ = vaos[2];
  vao_points_ = vaos[3];
  positions_ = bufs[0];
  ghost_positions_ = bufs[1];
  tri_indices_ = bufs[2];
  edge_indices_ = bufs[3];
  flags_ = bufs[4];
  tri_elem_buffer_ = bufs[5];
  quality_buffer_ = bufs[6];
  tri_elem_tex_ = texs[0];
  quality_tex_ = texs[1];
  colormap_tex_ = texs[2];

  auto position_attrib = [](GLuint vao, GLuint buffer) {
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  };
  position_attrib(vao_fill_, positions_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, tri_indices_);
  position_attrib(vao_edges_, positions_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edge_indices_);
  position_attrib(vao_ghost_, ghost_positions_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edge_indices_);
  position_attrib(vao_points_, positions_);
  glBindBuffer(GL_ARRAY_BUFFER, flags_);
  glEnableVertexAttribArray(1);
  glVertexAttribIPointer(1, 1, GL_UNSIGNED_BYTE, 0, nullptr);
  glGenVertexArrays(1, &vao_marked_);
  glGenBuffers(1, &marked_indices_);
  glBindVertexArray(vao_marked_);
  glBindBuffer(GL_ARRAY_BUFFER, positions_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, flags_);
  glEnableVertexAttribArray(1);
  glVertexAttribIPointer(1, 1, GL_UNSIGNED_BYTE, 0, nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, marked_indices_);
  GLuint coarse_bufs[2];
  glGenVertexArrays(1, &vao_coarse_);
  glGenBuffers(2, coarse_bufs);
  glGenTextures(1, &coarse_elem_tex_);
  coarse_indices_ = coarse_bufs[0];
  coarse_elem_buffer_ = coarse_bufs[1];
  position_attrib(vao_coarse_, positions_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, coarse_indices_);
  glGenVertexArrays(1, &vao_marked_lines_);
  glGenVertexArrays(1, &vao_marked_line_nodes_);
  glGenBuffers(1, &marked_line_indices_);
  glGenBuffers(1, &marked_line_node_indices_);
  position_attrib(vao_marked_lines_, positions_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, marked_line_indices_);
  position_attrib(vao_marked_line_nodes_, positions_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, marked_line_node_indices_);
  glBindVertexArray(0);

  glBindTexture(GL_TEXTURE_2D, colormap_tex_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

MeshRenderer::~MeshRenderer() {
  GLuint vaos[4] = {vao_fill_, vao_edges_, vao_ghost_, vao_points_};
  GLuint bufs[7] = {positions_, ghost_positions_, tri_indices_,   edge_indices_,
                    flags_,     tri_elem_buffer_, quality_buffer_};
  GLuint texs[3] = {tri_elem_tex_, quality_tex_, colormap_tex_};
  glDeleteVertexArrays(4, vaos);
  glDeleteBuffers(7, bufs);
  glDeleteTextures(3, texs);
  glDeleteVertexArrays(1, &vao_marked_);
  glDeleteBuffers(1, &marked_indices_);
  GLuint coarse_bufs[2] = {coarse_indices_, coarse_elem_buffer_};
  glDeleteVertexArrays(1, &vao_coarse_);
  glDeleteBuffers(2, coarse_bufs);
  glDeleteTextures(1, &coarse_elem_tex_);
  GLuint marked_vaos[2] = {vao_marked_lines_, vao_marked_line_nodes_};
  GLuint marked_bufs[2] = {marked_line_indices_, marked_line_node_indices_};
  glDeleteVertexArrays(2, marked_vaos);
  glDeleteBuffers(2, marked_bufs);
  glDeleteProgram(wide_line_program_);
  glDeleteProgram(edge_program_);
  glDeleteProgram(fill_program_);
  glDeleteProgram(line_program_);
  glDeleteProgram(point_program_);
}

std::vector<float> MeshRenderer::to_float_xyz(const std::vector<Vec3>& points) const {
  // Relative to an origin inside the mesh so that float keeps its precision far from zero.
  std::vector<float> xyz(3 * points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    xyz[3 * i] = float(points[i].x - origin_x_);
    xyz[3 * i + 1] = float(points[i].y - origin_y_);
    xyz[3 * i + 2] = float(points[i].z - origin_z_);
  }
  return xyz;
}

void MeshRenderer::set_mesh(const Mesh& mesh) {
  num_nodes_ = mesh.num_nodes();
  num_marked_ = 0;  // until update_node_flags()
  double lx = 1e300, ly = 1e300, lz = 1e300, hx = -1e300, hy = -1e300, hz = -1e300;
  for (const Vec3& p : mesh.points) {
    lx = std::min(lx, p.x);
    ly = std::min(ly, p.y);
    lz = std::min(lz, p.z);
    hx = std::max(hx, p.x);
    hy = std::max(hy, p.y);
    hz = std::max(hz, p.z);
  }
  origin_x_ = num_nodes_ ? 0.5 * (lx + hx) : 0;
  origin_y_ = num_nodes_ ? 0.5 * (ly + hy) : 0;
  origin_z_ = num_nodes_ ? 0.5 * (lz + hz) : 0;

  tris_ = triangulate_mesh(mesh);
  num_tri_indices_ = tris_.size();
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, tri_indices_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(tris_.size() * 4), tris_.data(),
               GL_DYNAMIC_DRAW);

  tri_elem_.assign(num_tri_indices_ / 3, 0);
  for (size_t e = 0, t = 0; e < mesh.num_elements(); ++e)
    for (int k = 0; k < mesh.element_size(e) - 2; ++k) tri_elem_[t++] = uint32_t(e);
  glBindBuffer(GL_TEXTURE_BUFFER, tri_elem_buffer_);
  glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(tri_elem_.size() * 4), tri_elem_.data(),
               GL_STATIC_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, tri_elem_tex_);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_R32UI, tri_elem_buffer_);

  edges_ = unique_edges(mesh);
  num_edge_indices_ = edges_.size();
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edge_indices_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(edges_.size() * 4), edges_.data(),
               GL_STATIC_DRAW);

  xyz_ = to_float_xyz(mesh.points);
  glBindBuffer(GL_ARRAY_BUFFER, positions_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(xyz_.size() * 4), xyz_.data(), GL_DYNAMIC_DRAW);
  update_chunks();
  glBindBuffer(GL_ARRAY_BUFFER, flags_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(num_nodes_), nullptr, GL_DYNAMIC_DRAW);
  glBindBuffer(GL_TEXTURE_BUFFER, quality_buffer_);
  glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(mesh.num_elements() * 4), nullptr, GL_DYNAMIC_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, quality_tex_);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_R32F, quality_buffer_);
  have_ghost_ = false;
}

void MeshRenderer::update_chunks() {
  tri_chunks_ = make_chunks(tris_.data(), tris_.size() / 3, 3, kChunkTriangles, xyz_);
  edge_chunks_ = make_chunks(edges_.data(), edges_.size() / 2, 2, kChunkTriangles, xyz_);
  node_chunks_ = make_chunks(nullptr, num_nodes_, 1, kChunkTriangles, xyz_);
  coarse_valid_ = false;
}

void MeshRenderer::update_points(const Mesh& mesh) {
  xyz_ = to_float_xyz(mesh.points);
  glBindBuffer(GL_ARRAY_BUFFER, positions_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(xyz_.size() * 4), xyz_.data());
  // Only elements whose display triangles no longer cover them are re-triangulated, each in its
  // own fixed slot of the index buffer.
  std::vector<uint32_t> changed = retriangulate_invalid(mesh, tris_);
  update_chunks();
  if (changed.empty()) return;
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, tri_indices_);
  for (uint32_t e : changed) {
    size_t first = 3 * (mesh.elem_offsets[e] - 2 * size_t(e));
    size_t count = 3 * size_t(mesh.element_size(e) - 2);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, GLintptr(first * 4), GLsizeiptr(count * 4),
                    tris_.data() + first);
  }
}

void MeshRenderer::update_quality(const std::vector<double>& quality) {
  std::vector<float> q(quality.begin(), quality.end());
  glBindBuffer(GL_TEXTURE_BUFFER, quality_buffer_);
  glBufferSubData(GL_TEXTURE_BUFFER, 0, GLsizeiptr(q.size() * 4), q.data());
}

void MeshRenderer::update_node_flags(const std::vector<uint8_t>& flags) {
  glBindBuffer(GL_ARRAY_BUFFER, flags_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(flags.size()), flags.data());
  std::vector<uint32_t> marked;
  for (size_t i = 0; i < flags.size(); ++i)
    if (flags[i] & 6u) marked.push_back(uint32_t(i));
  num_marked_ = marked.size();
  glBindVertexArray(vao_marked_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, marked_indices_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(marked.size() * 4), marked.data(),
               GL_DYNAMIC_DRAW);
  glBindVertexArray(0);
}

void MeshRenderer::set_ghost_points(const std::vector<Vec3>& points) {
  std::vector<float> xy = to_float_xyz(points);
  glBindBuffer(GL_ARRAY_BUFFER, ghost_positions_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(xy.size() * 4), xy.data(), GL_STATIC_DRAW);
  have_ghost_ = true;
}

void MeshRenderer::set_marked_lines(const std::vector<uint32_t>& edges,
                                    const std::vector<uint32_t>& corners,
                                    const std::vector<uint32_t>& line_nodes) {
  num_marked_line_edges_ = edges.size() / 2;
  num_marked_corners_ = corners.size();
  num_marked_line_nodes_ = line_nodes.size();
  std::vector<uint32_t> nodes = corners;
  nodes.insert(nodes.end(), line_nodes.begin(), line_nodes.end());
  glBindVertexArray(vao_marked_lines_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, marked_line_indices_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(edges.size() * 4), edges.data(), GL_STATIC_DRAW);
  glBindVertexArray(vao_marked_line_nodes_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, marked_line_node_indices_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(nodes.size() * 4), nodes.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
}

void MeshRenderer::upload_colormap(ColorMapId id) {
  if (colormap_loaded_ == int(id)) return;
  // 256 samples of the piecewise-linear map; linear filtering between them reproduces it.
  unsigned char texels[256 * 3];
  for (int i = 0; i < 256; ++i) {
    Rgb c = colormap_at(id, i / 255.0);
    texels[3 * i] = (unsigned char)std::lround(c.r * 255);
    texels[3 * i + 1] = (unsigned char)std::lround(c.g * 255);
    texels[3 * i + 2] = (unsigned char)std::lround(c.b * 255);
  }
  glBindTexture(GL_TEXTURE_2D, colormap_tex_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 256, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
  colormap_loaded_ = int(id);
}

namespace {
// Viewport, scissor and depth state for one view; `clear_depth`: its first drawing (3D).
void begin_view(const ViewTransform& view, bool clear_depth = true) {
  glViewport(view.x, view.y, view.width, view.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(view.x, view.y, view.width, view.height);
  glDisable(GL_CULL_FACE);
  if (view.perspective) {
    // 3D: depth-tested; the fill is pushed back a little so that edges and nodes on the surface
    // win the depth test against their own faces (polygon offset) but not against nearer faces.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    if (clear_depth) glClear(GL_DEPTH_BUFFER_BIT);  // within the scissor rectangle: this view only
  } else {
    glDisable(GL_DEPTH_TEST);
  }
}

void end_view() {
  glBindVertexArray(0);
  glUseProgram(0);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
}

// One glDrawElements per run of visible chunks; the fill shader adds primitive_base to
// gl_PrimitiveID to find each triangle's element.
void draw_runs(GLenum mode, int corners, const std::vector<std::array<uint32_t, 2>>& runs,
               int primitive_base_location) {
  for (const auto& r : runs) {
    if (primitive_base_location >= 0) glUniform1i(primitive_base_location, GLint(r[0]));
    glDrawElements(mode, GLsizei(r[1] * uint32_t(corners)), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(size_t(r[0]) * size_t(corners) * 4));
  }
}
}  // namespace

ViewTransform scaled(const ViewTransform& view, double factor) {
  ViewTransform v = view;
  v.x = int(std::lround(view.x * factor));
  v.y = int(std::lround(view.y * factor));
  v.width = std::max(1, int(std::lround(view.width * factor)));
  v.height = std::max(1, int(std::lround(view.height * factor)));
  v.scale = view.scale * double(v.width) / double(view.width);
  return v;
}

size_t MeshRenderer::visible_triangles(const ViewTransform& view) const {
  return visible_count(visible_runs(tri_chunks_, view_mvp(view, origin_x_, origin_y_, origin_z_)));
}

void MeshRenderer::bind_fill(const ViewTransform& view, const DrawStyle& style,
                             unsigned tri_elem_tex) {
  upload_colormap(style.colormap);
  glUseProgram(fill_program_);
  set_view_uniforms(fill_program_, view, origin_x_, origin_y_, origin_z_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_BUFFER, tri_elem_tex);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_BUFFER, quality_tex_);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, colormap_tex_);
  glUniform1i(glGetUniformLocation(fill_program_, "tri_elem"), 0);
  glUniform1i(glGetUniformLocation(fill_program_, "elem_quality"), 1);
  glUniform1i(glGetUniformLocation(fill_program_, "colormap"), 2);
  glUniform2f(glGetUniformLocation(fill_program_, "range"), float(style.range[0]),
              float(style.range[1]));
  glUniform1i(glGetUniformLocation(fill_program_, "reversed"), style.reversed);
  glUniform3f(glGetUniformLocation(fill_program_, "invalid_color"), kInvalidColor.r,
              kInvalidColor.g, kInvalidColor.b);
  glUniform1i(glGetUniformLocation(fill_program_, "highlight"), style.highlight);
  glUniform1i(glGetUniformLocation(fill_program_, "lit"), view.perspective ? 1 : 0);
  glUniform2f(glGetUniformLocation(fill_program_, "highlight_range"),
              float(style.highlight_range[0]), float(style.highlight_range[1]));
  if (view.perspective) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
  }
}

std::vector<LayerRuns> MeshRenderer::plan(const ViewTransform& view, const DrawStyle& style) const {
  std::vector<LayerRuns> layers;
  if (num_nodes_ == 0) return layers;
  const Mat4 mvp = view_mvp(view, origin_x_, origin_y_, origin_z_);
  if (style.fill) layers.push_back({Layer::Fill, visible_runs(tri_chunks_, mvp)});
  // Not culled: the chunks bound the current positions, not the ghost's.
  if (style.ghost && have_ghost_)
    layers.push_back({Layer::Ghost, {{0, uint32_t(num_edge_indices_ / 2)}}});
  if (style.edges) layers.push_back({Layer::Edges, visible_runs(edge_chunks_, mvp)});
  // Not culled: a surface's feature lines are a small part of its edges.
  if (style.lines && num_marked_line_edges_)
    layers.push_back({Layer::Lines, {{0, uint32_t(num_marked_line_edges_)}}});
  if (style.lines && num_marked_corners_ + num_marked_line_nodes_)
    layers.push_back(
        {Layer::LineNodes, {{0, uint32_t(num_marked_corners_ + num_marked_line_nodes_)}}});
  if (style.nodes == 1) layers.push_back({Layer::Nodes, {{0, uint32_t(num_marked_)}}});
  if (style.nodes == 2) layers.push_back({Layer::Nodes, visible_runs(node_chunks_, mvp)});
  return layers;
}

void MeshRenderer::draw(const ViewTransform& view, const DrawStyle& style) {
  bool first = true;
  for (const LayerRuns& l : plan(view, style)) {
    draw_part(view, style, l.layer, l.runs, first);
    first = false;
  }
}

void MeshRenderer::draw_part(const ViewTransform& view, const DrawStyle& style, Layer layer,
                             const PrimitiveRuns& runs, bool view_start) {
  if (num_nodes_ == 0) return;
  begin_view(view, view_start);
  switch (layer) {
    case Layer::Fill:
      bind_fill(view, style, tri_elem_tex_);
      glBindVertexArray(vao_fill_);
      draw_runs(GL_TRIANGLES, 3, runs, glGetUniformLocation(fill_program_, "primitive_base"));
      glDisable(GL_POLYGON_OFFSET_FILL);
      glActiveTexture(GL_TEXTURE0);
      break;
    case Layer::Ghost:
    case Layer::Edges: {
      const bool ghost = layer == Layer::Ghost;
      glUseProgram(edge_program_);
      set_view_uniforms(edge_program_, view, origin_x_, origin_y_, origin_z_);
      glUniform2f(glGetUniformLocation(edge_program_, "viewport"), float(view.width),
                  float(view.height));
      glUniform2f(glGetUniformLocation(edge_program_, "fade"), kEdgeFadeStart, kEdgeFadeEnd);
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      if (ghost)
        glUniform4f(glGetUniformLocation(edge_program_, "line_color"), 1.0f, 1.0f, 1.0f, 0.45f);
      else
        glUniform4f(glGetUniformLocation(edge_program_, "line_color"), style.edge_color[0],
                    style.edge_color[1], style.edge_color[2], style.edge_color[3]);
      glBindVertexArray(ghost ? vao_ghost_ : vao_edges_);
      draw_runs(GL_LINES, 2, runs, -1);
      glDisable(GL_BLEND);
      break;
    }
    case Layer::Lines:
      glUseProgram(wide_line_program_);
      set_view_uniforms(wide_line_program_, view, origin_x_, origin_y_, origin_z_);
      glUniform2f(glGetUniformLocation(wide_line_program_, "viewport"), float(view.width),
                  float(view.height));
      glUniform1f(glGetUniformLocation(wide_line_program_, "width"), kMarkedLineWidth);
      glUniform4f(glGetUniformLocation(wide_line_program_, "line_color"), kMarkedLineColor.r,
                  kMarkedLineColor.g, kMarkedLineColor.b, 1.0f);
      glBindVertexArray(vao_marked_lines_);
      draw_runs(GL_LINES, 2, runs, -1);
      break;
    case Layer::LineNodes:
      // Flat squares of a fixed size (glPointSize): corners, then the nodes along the lines.
      glDisable(GL_PROGRAM_POINT_SIZE);
      glUseProgram(line_program_);
      set_view_uniforms(line_program_, view, origin_x_, origin_y_, origin_z_);
      glBindVertexArray(vao_marked_line_nodes_);
      for (const auto& r : runs) {
        const uint32_t end = r[0] + r[1], split = uint32_t(num_marked_corners_);
        const auto draw_range = [](uint32_t first, uint32_t last) {
          if (last > first)
            glDrawElements(GL_POINTS, GLsizei(last - first), GL_UNSIGNED_INT,
                           reinterpret_cast<const void*>(size_t(first) * 4));
        };
        glPointSize(kMarkedCornerSize);
        glUniform4f(glGetUniformLocation(line_program_, "line_color"), kMarkedCornerColor.r,
                    kMarkedCornerColor.g, kMarkedCornerColor.b, 1.0f);
        draw_range(r[0], std::min(end, split));
        glPointSize(kMarkedNodeSize);
        glUniform4f(glGetUniformLocation(line_program_, "line_color"), kMarkedLineColor.r,
                    kMarkedLineColor.g, kMarkedLineColor.b, 1.0f);
        draw_range(std::max(r[0], split), end);
      }
      glPointSize(1.0f);
      break;
    case Layer::Nodes:
      glEnable(GL_PROGRAM_POINT_SIZE);
      glUseProgram(point_program_);
      set_view_uniforms(point_program_, view, origin_x_, origin_y_, origin_z_);
      glUniform1i(glGetUniformLocation(point_program_, "mode"), style.nodes);
      if (style.nodes == 1) {
        glBindVertexArray(vao_marked_);
        draw_runs(GL_POINTS, 1, runs, -1);
      } else {
        glBindVertexArray(vao_points_);
        for (const auto& r : runs) glDrawArrays(GL_POINTS, GLint(r[0]), GLsizei(r[1]));
      }
      break;
  }
  end_view();
}

void MeshRenderer::build_coarse() {
  const double cell = cell_for_target(xyz_, tris_, kCoarseCells);
  ClusteredTriangles coarse = cluster_triangles(xyz_, tris_, cell);
  // Each coarse triangle keeps the element (so the quality colour) of the triangle it came from.
  std::vector<uint32_t> elem(coarse.source.size());
  for (size_t t = 0; t < elem.size(); ++t) elem[t] = tri_elem_[coarse.source[t]];
  num_coarse_indices_ = coarse.corners.size();
  glBindVertexArray(vao_coarse_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, coarse_indices_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(coarse.corners.size() * 4),
               coarse.corners.data(), GL_DYNAMIC_DRAW);
  glBindVertexArray(0);
  glBindBuffer(GL_TEXTURE_BUFFER, coarse_elem_buffer_);
  glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(elem.size() * 4), elem.data(), GL_DYNAMIC_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, coarse_elem_tex_);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_R32UI, coarse_elem_buffer_);
  coarse_chunks_ =
      make_chunks(coarse.corners.data(), coarse.corners.size() / 3, 3, kChunkTriangles, xyz_);
  coarse_valid_ = true;
}

void MeshRenderer::draw_coarse(const ViewTransform& view, const DrawStyle& style) {
  if (num_nodes_ == 0) return;
  if (!coarse_valid_) build_coarse();
  begin_view(view);
  bind_fill(view, style, coarse_elem_tex_);
  glBindVertexArray(vao_coarse_);
  draw_runs(GL_TRIANGLES, 3,
            visible_runs(coarse_chunks_, view_mvp(view, origin_x_, origin_y_, origin_z_)),
            glGetUniformLocation(fill_program_, "primitive_base"));
  glDisable(GL_POLYGON_OFFSET_FILL);
  glActiveTexture(GL_TEXTURE0);
  end_view();
}

}  // namespace meshsmooth::render
