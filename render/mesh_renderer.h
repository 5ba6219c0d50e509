// Draws a planar mesh (2D view) or a surface mesh (3D view: perspective, depth-tested, headlight
// Lambert shading times the quality colour) with OpenGL 3.3 core: elements filled with a flat
// colour from their quality through a colour map, true element edges, nodes as points, an optional
// ghost of other edges, and marked lines over the mesh with their nodes (a surface's feature
// lines: drawn from arrays, whatever made them).
//
// Layout on the GPU: node positions (float xyz relative to an origin, re-uploaded after each
// cycle), display triangles indexing the nodes (static; element e owns a fixed slot so a rare
// re-triangulation updates only that slot), a buffer texture mapping each triangle to its element
// (static) and one of element qualities (re-uploaded after each cycle). The fragment shader reads
// gl_PrimitiveID -> element -> quality -> colour, so the colour map, range and highlight are
// uniforms and cost no upload.
//
// Big meshes: every layer is drawn in runs of chunks that are not wholly outside the view
// (render/view_culling.h), and draw_coarse() draws a vertex-clustered stand-in of the fill
// (render/vertex_clustering.h) for the frames in which the camera moves; plan() and draw_part()
// let render/progressive_redraw.h draw the full picture over several frames.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "render/colormap.h"
#include "render/progressive_schedule.h"
#include "render/view_culling.h"

namespace meshsmooth::render {

/// Where the mesh goes: the viewport rectangle in framebuffer pixels (origin bottom-left, as GL)
/// and the view: 2D (world point at its centre, pixels per world unit), or, when `perspective`,
/// the 3D camera's matrices (column-major, world -> eye -> clip).
struct ViewTransform {
  int x = 0, y = 0, width = 1, height = 1;
  double center_x = 0, center_y = 0, scale = 1;
  bool perspective = false;
  std::array<double, 16> view_matrix{}, projection_matrix{};
};

/// The same view in a framebuffer `factor` times the size (the coarse frames' reduced
/// resolution): the rectangle and the 2D scale shrink, the 3D matrices stay.
ViewTransform scaled(const ViewTransform& view, double factor);

struct DrawStyle {
  ColorMapId colormap = ColorMapId::Viridis;
  bool reversed = false;
  std::array<double, 2> range{0.0, 1.0};
  bool fill = true;
  bool edges = true;
  std::array<float, 4> edge_color{0.08f, 0.08f, 0.08f, 1.0f};
  int nodes = 1;           ///< 0 none, 1 boundary/pinned/selected only, 2 all
  bool highlight = false;  ///< dim elements whose quality is outside highlight_range
  std::array<double, 2> highlight_range{0.0, 1.0};
  bool ghost = false;  ///< draw the ghost positions' edges (set_ghost_points)
  bool lines = false;  ///< draw the marked lines and their nodes (set_marked_lines)
};

/// The marked lines' colour, and their nodes' (small squares); corners are larger white squares.
/// Red: none of the colour maps has a red this bright with so little green and blue beside it
/// in viridis (the default), and it stays clear of the magenta of invalid elements.
constexpr Rgb kMarkedLineColor{1.0f, 0.12f, 0.12f};
constexpr Rgb kMarkedCornerColor{1.0f, 1.0f, 1.0f};
constexpr float kMarkedLineWidth = 2.5f;                           ///< pixels
constexpr float kMarkedNodeSize = 4.0f, kMarkedCornerSize = 7.0f;  ///< pixels

/// Mesh edges shorter on screen than kEdgeFadeStart pixels are not drawn; from there they fade
/// in, drawn whole from kEdgeFadeEnd pixels (dense regions keep their colours).
constexpr float kEdgeFadeStart = 2.0f, kEdgeFadeEnd = 6.0f;

/// The layers of a full drawing, in the order draw() draws them.
enum class Layer { Fill, Ghost, Edges, Lines, LineNodes, Nodes };

/// What one layer of a full drawing sends: its primitive runs (triangles, edges or nodes).
struct LayerRuns {
  Layer layer = Layer::Fill;
  PrimitiveRuns runs;
};

class MeshRenderer {
 public:
  MeshRenderer();
  ~MeshRenderer();
  MeshRenderer(const MeshRenderer&) = delete;
  MeshRenderer& operator=(const MeshRenderer&) = delete;

  /// Uploads everything for a new mesh (topology, positions). Cost O(corners).
  void set_mesh(const Mesh& mesh);
  /// Re-uploads positions (and the triangulation slots of elements that no longer cover
  /// themselves). Cost O(nodes) upload + O(corners) CPU check.
  void update_points(const Mesh& mesh);
  /// Re-uploads element quality (one float per element).
  void update_quality(const std::vector<double>& quality);
  /// Re-uploads node flags (bit 1 boundary, 2 pinned, 4 selected), and the list of marked
  /// (pinned or selected) nodes that nodes mode 1 draws, so that it never runs the vertex
  /// shader over every node (a quarter of a million-element frame under llvmpipe).
  void update_node_flags(const std::vector<uint8_t>& flags);
  /// Positions whose edges are drawn as a ghost (the original mesh), same topology.
  void set_ghost_points(const std::vector<Vec3>& points);
  /// Marked lines drawn over the mesh at the nodes' current positions: `edges` as pairs of node
  /// ids, with the nodes `corners` (larger squares) and `line_nodes` (smaller) on them. Cost
  /// O(edges + nodes) upload.
  void set_marked_lines(const std::vector<uint32_t>& edges, const std::vector<uint32_t>& corners,
                        const std::vector<uint32_t>& line_nodes);

  /// Draws every layer of `style`, skipping chunks outside the view: draw_part() of every run of
  /// plan(), in order.
  void draw(const ViewTransform& view, const DrawStyle& style);
  /// The layers draw() draws for this view and style and the runs each sends (culled as draw()
  /// culls them), so that a caller can draw them piece by piece over several frames.
  std::vector<LayerRuns> plan(const ViewTransform& view, const DrawStyle& style) const;
  /// Draws `runs` (pieces of plan()'s runs for the same view and style) of one layer.
  /// `view_start`: this is the first piece of the view (in 3D its depth is cleared, as draw()
  /// does). Drawing every piece of plan() in order leaves the framebuffer exactly as draw() does.
  void draw_part(const ViewTransform& view, const DrawStyle& style, Layer layer,
                 const PrimitiveRuns& runs, bool view_start);
  /// Draws only the fill, from the coarse triangles (built on the first call after the positions
  /// changed: O(triangles), about 0.3 s for 3 million), skipping chunks outside the view. For the
  /// frames in which the camera moves over a big mesh; edges, nodes and the ghost are left out.
  void draw_coarse(const ViewTransform& view, const DrawStyle& style);
  /// Display triangles that draw() would send for this view (those of the visible chunks).
  size_t visible_triangles(const ViewTransform& view) const;

  size_t num_triangles() const { return num_tri_indices_ / 3; }
  /// Coarse triangles (0 until draw_coarse() built them).
  size_t num_coarse_triangles() const { return num_coarse_indices_ / 3; }
  /// The coarse triangles are built for the current positions (draw_coarse() costs only the
  /// drawing).
  bool coarse_ready() const { return coarse_valid_; }

  /// Triangles per culling chunk, and about how many grid cells the coarse triangles tile the
  /// mesh with (so about twice as many coarse triangles, which draw in ~50 ms under llvmpipe).
  static constexpr size_t kChunkTriangles = 4096;
  static constexpr size_t kCoarseCells = 40000;

 private:
  void upload_colormap(ColorMapId id);
  std::vector<float> to_float_xyz(const std::vector<Vec3>& points) const;
  void update_chunks();
  void build_coarse();
  void bind_fill(const ViewTransform& view, const DrawStyle& style, unsigned tri_elem_tex);

  unsigned fill_program_ = 0, line_program_ = 0, point_program_ = 0, wide_line_program_ = 0,
           edge_program_ = 0;
  unsigned vao_fill_ = 0, vao_edges_ = 0, vao_ghost_ = 0, vao_points_ = 0;
  unsigned positions_ = 0, ghost_positions_ = 0, tri_indices_ = 0, edge_indices_ = 0, flags_ = 0;
  unsigned tri_elem_buffer_ = 0, tri_elem_tex_ = 0, quality_buffer_ = 0, quality_tex_ = 0;
  unsigned colormap_tex_ = 0;
  int colormap_loaded_ = -1;
  size_t num_tri_indices_ = 0, num_edge_indices_ = 0, num_nodes_ = 0;
  bool have_ghost_ = false;
  double origin_x_ = 0, origin_y_ = 0, origin_z_ = 0;
  std::vector<uint32_t> tris_;  ///< CPU copy of the display triangles (for re-triangulation)
  std::vector<uint32_t> tri_elem_, edges_;
  std::vector<float> xyz_;  ///< the uploaded positions (relative to the origin)
  std::vector<Chunk> tri_chunks_, edge_chunks_, node_chunks_, coarse_chunks_;
  unsigned vao_marked_ = 0, marked_indices_ = 0;
  size_t num_marked_ = 0;
  unsigned vao_coarse_ = 0, coarse_indices_ = 0, coarse_elem_buffer_ = 0, coarse_elem_tex_ = 0;
  size_t num_coarse_indices_ = 0;
  bool coarse_valid_ = false;
  // The marked lines: their edges, then their nodes (corners first).
  unsigned vao_marked_lines_ = 0, marked_line_indices_ = 0;
  unsigned vao_marked_line_nodes_ = 0, marked_line_node_indices_ = 0;
  size_t num_marked_line_edges_ = 0, num_marked_corners_ = 0, num_marked_line_nodes_ = 0;
};

/// Reads the framebuffer rectangle (0, 0, width, height) and writes it as an RGB PNG, top row
/// first. Returns false (with errno-style reason in `error`) when writing fails.
bool save_framebuffer_png(int width, int height, const std::string& path, std::string* error);

}  // namespace meshsmooth::render
