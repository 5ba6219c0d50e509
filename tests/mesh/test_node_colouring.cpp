// The node colouring of core/mesh/node_colouring.h: a property test on several meshes.
#include <gtest/gtest.h>

#include <vector>

#include "core/mesh/node_colouring.h"
#include "generate/generate.h"

using namespace meshsmooth;

namespace {

// Every active node in exactly one class, ascending within it; no two nodes of one class share an
// element; inactive nodes in none.
void expect_proper(const Mesh& m, const std::vector<uint8_t>& active) {
  const NodeColouring c = colour_nodes(m, active);
  std::vector<int> cls(m.num_nodes(), -1);
  for (size_t k = 0; k < c.num_classes(); ++k) {
    ASSERT_LT(c.offsets[k], c.offsets[k + 1]) << "empty class " << k;
    for (uint32_t j = c.offsets[k]; j < c.offsets[k + 1]; ++j) {
      const uint32_t node = c.nodes[j];
      ASSERT_EQ(cls[node], -1) << "node " << node << " twice";
      cls[node] = int(k);
      if (j > c.offsets[k]) {
        EXPECT_LT(c.nodes[j - 1], node);
      }
    }
  }
  for (uint32_t i = 0; i < m.num_nodes(); ++i) EXPECT_EQ(cls[i] >= 0, bool(active[i])) << i;
  for (size_t e = 0; e < m.num_elements(); ++e) {
    const uint32_t* v = m.element(e);
    for (int a = 0; a < m.element_size(e); ++a)
      for (int b = a + 1; b < m.element_size(e); ++b)
        if (cls[v[a]] >= 0) {
          EXPECT_NE(cls[v[a]], cls[v[b]]) << "element " << e;
        }
  }
}

}  // namespace

TEST(NodeColouring, ClassesShareNoElementOnTrianglesQuadsAndPolygons) {
  MixedOptions mo;
  mo.target_elements = 800;
  CurvedQuadOptions co;
  StructuredPlateOptions po;
  for (const Mesh& m : {generate_mixed(mo).mesh, generate_curved_quad(co).mesh,
                        generate_plate_structured(po).mesh}) {
    std::vector<uint8_t> all(m.num_nodes(), 1), interior(m.num_nodes());
    for (size_t i = 0; i < m.num_nodes(); ++i) interior[i] = !m.boundary[i];
    expect_proper(m, all);
    expect_proper(m, interior);
  }
}
