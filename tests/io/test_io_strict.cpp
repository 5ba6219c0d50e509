// Issue 15's lenient accepts and misleading messages, each tried: a PLY property declared twice,
// a binary PLY header ending in a lone CR, MSH element lines with an extra node, zero, negative or
// repeated MSH element tags, files with only elements that are not smoothed, an OFF header without
// its edge count, numbers beyond a double, and OBJ corners with four indices. Each must give one
// MeshError naming the file (and the line where there is one) and saying what is wrong.
#include <gtest/gtest.h>

#include "tests/support/test_io_util.h"

using namespace meshsmooth;
using namespace meshsmooth::test;

namespace {

struct Case {
  std::string file, text, message;
  long long line;  // 0: no line to name
};

const std::string kMsh22Head =
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n"
    "$EndNodes\n$Elements\n";  // the element count is on line 12

const std::string kPlyHead =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

void expect_error(const TempDir& dir, const Case& c) {
  SCOPED_TRACE(c.file);
  const std::string path = dir.file(c.file);
  write_text(path, c.text);
  const std::string msg = read_error(path);
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  const std::string where = path + (c.line > 0 ? ":" + std::to_string(c.line) : "") + ": ";
  EXPECT_EQ(msg.rfind(where, 0), 0u) << msg;
  EXPECT_NE(msg.find(c.message), std::string::npos) << msg;
}

}  // namespace

TEST(IoStrict, LenientAcceptsAreRefused) {
  TempDir dir;
  std::string cr_ply =
      "ply\r\nformat binary_little_endian 1.0\r\nelement vertex 3\r\nproperty float x\r\n"
      "property float y\r\nend_header\r";
  cr_ply += std::string(24, '\0');
  const std::vector<Case> cases = {
      {"twice.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float x\nend_header\n0 0 0\n1 0 1\n0 1 0\n",
       "property 'x' appears twice in element 'vertex'", 6},
      {"cr.ply", cr_ply, "must end in LF or CRLF, not a lone CR", 6},
      {"extra.msh", kMsh22Head + "1\n1 2 2 0 1 1 2 3 4\n$EndElements\n",
       "element tag 1: more node tags than the 3 of type 2, such as '4'", 13},
      {"negative.msh", kMsh22Head + "2\n1 2 2 0 1 1 2 3\n-5 2 2 0 1 1 3 4\n$EndElements\n",
       "element tag -5 is not positive", 14},
      {"zero.msh", kMsh22Head + "1\n0 15 2 0 1 1\n$EndElements\n", "element tag 0 is not positive",
       13},
      {"twice.msh",
       kMsh22Head + "3\n1 2 2 0 1 1 2 3\n2 15 2 0 1 1\n1 2 2 0 1 1 3 4\n$EndElements\n",
       "element tag 1 appears twice in $Elements", 0},
  };
  for (const Case& c : cases) expect_error(dir, c);
  // The same file with a CRLF header reads its 3 nodes (and has no face to smooth): the ambiguity
  // is only in a lone CR.
  std::string crlf = cr_ply;
  crlf.insert(crlf.find("end_header\r") + 11, "\n");
  write_text(dir.file("crlf.ply"), crlf);
  EXPECT_EQ(read_error(dir.file("crlf.ply")), dir.file("crlf.ply") + ": mesh has no elements");
}

TEST(IoStrict, MisleadingMessagesSayWhatIsWrong) {
  TempDir dir;
  const std::vector<Case> cases = {
      // Only elements that are not smoothed: named, not "mesh has no elements".
      {"lines.msh", kMsh22Head + "2\n1 1 2 0 1 1 2\n2 15 2 0 1 1\n$EndElements\n",
       "no triangles, quads or polygons to smooth, only 2 elements of other kinds (2 elements are "
       "not smoothed (1 of type 1, 1 of type 15)",
       0},
      {"strip.vtk",
       "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 double\n0 0 0 1 0 0 0 1 "
       "0\nTRIANGLE_STRIPS 1 4\n3 0 1 2\n",
       "only 1 elements of other kinds (skipped 1 cells that are not triangles", 0},
      {"lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\np 1\n", "only 2 elements of other kinds", 0},
      {"noedge.off", "OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "has the node and face counts but no edge count", 2},
      {"corner.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n",
       "face corner '1/1/1/1' has more than three indices", 4},
      {"big.obj", "v 0 0 0\nv 1e309 0 0\nv 0 1 0\nf 1 2 3\n", "'1e309' is out of range", 2},
      {"big.off", "OFF\n3 1 0\n0 0 0\n1 -1e309 0\n0 1 0\n3 0 1 2\n", "'-1e309' is out of range", 4},
      {"big.ply", kPlyHead + "0 0\n1 0\n1e400 1\n3 0 1 2\n", "'1e400' is out of range", 11},
      {"big.msh",
       kMsh22Head.substr(0, kMsh22Head.find("3 1 1 0")) + "3 1e309 1 0\n" +
           kMsh22Head.substr(kMsh22Head.find("4 0 1 0")) +
           "1\n1 2 2 0 1 1 2 3\n"
           "$EndElements\n",
       "'1e309' is out of range", 8},
      {"big.vtk",
       "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 double\n0 0 0\n1e999 0 "
       "0\n0 1 0\nPOLYGONS 1 4\n3 0 1 2\n",
       "'1e999' is out of range", 7},
  };
  for (const Case& c : cases) expect_error(dir, c);
}
