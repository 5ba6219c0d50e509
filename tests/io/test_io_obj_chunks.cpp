// The OBJ reader in chunks (core/io/obj.cpp): a file read in any number of chunks of whole lines
// gives the same Mesh, bit for bit, and the same error message as the file read in one pass
// (chunks = 1, the reference), whatever the file holds: negative (relative) indices, comments,
// blank lines, CRLF and lone CR line ends, polygons, 'o'/'g'/'s'/'usemtl' lines, texture and
// normal indices, 'l'/'p' elements, a byte-order mark, a missing final line end.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "core/io/detail/formats.h"
#include "core/mesh/error.h"

namespace meshsmooth {
namespace {

const size_t kChunkCounts[] = {2, 3, 5, 8, 17, 64, 100000};

Mesh parse_in_chunks(const std::string& text, size_t chunks, ReadReport& report) {
  ObjParseOptions options;
  options.chunks = chunks;
  return parse_obj(text, "t.obj", report, options);
}

std::string error_in_chunks(const std::string& text, size_t chunks) {
  try {
    ReadReport report;
    parse_in_chunks(text, chunks, report);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_same_mesh(const Mesh& a, const Mesh& b, size_t chunks) {
  ASSERT_EQ(a.num_nodes(), b.num_nodes()) << chunks << " chunks";
  for (size_t i = 0; i < a.num_nodes(); ++i) {
    ASSERT_TRUE(same_bits(a.points[i].x, b.points[i].x) &&
                same_bits(a.points[i].y, b.points[i].y) && same_bits(a.points[i].z, b.points[i].z))
        << "node " << i << ", " << chunks << " chunks";
  }
  EXPECT_EQ(a.elem_offsets, b.elem_offsets) << chunks << " chunks";
  EXPECT_EQ(a.elem_nodes, b.elem_nodes) << chunks << " chunks";
}

// A random OBJ file that parses: nodes and faces interleaved (each face uses nodes defined
// before it, by positive or negative index, as v, v/t, v//n or v/t/n), with every kind of line
// the reader skips. `line_end` separates lines.
std::string random_obj(uint32_t seed, const std::string& line_end) {
  std::mt19937 rng(seed);
  auto pick = [&](uint32_t n) { return uint32_t(rng() % n); };
  std::string s;
  if (seed % 3 == 0) s += "\xEF\xBB\xBF";  // UTF-8 byte-order mark
  size_t nodes = 0;
  const int lines = 300 + int(pick(300));
  for (int l = 0; l < lines; ++l) {
    const uint32_t kind = pick(20);
    if (nodes < 3 || kind < 8) {
      // Coordinates with many digits, signs, exponents; z sometimes left out.
      s += pick(4) ? "v " : "v\t ";
      s += std::to_string(int(pick(2000)) - 1000) + "." + std::to_string(rng()) + " ";
      s += pick(2) ? std::to_string(double(rng()) / 3.0) : std::string("-1.5e-3");
      if (pick(3)) s += " " + std::to_string(int(pick(7)) - 3);
      if (pick(5) == 0) s += "   ";  // trailing blanks
      ++nodes;
    } else if (kind < 14) {
      const uint32_t n = 3 + (pick(4) ? pick(2) : pick(20));  // mostly triangles and quads
      std::vector<size_t> used;
      s += "f";
      while (used.size() < std::min<size_t>(n, nodes)) {
        const size_t v = pick(uint32_t(nodes));
        bool repeated = false;
        for (size_t u : used) repeated = repeated || u == v;
        if (repeated) continue;
        used.push_back(v);
        // Negative indices count back from the last node: -1 is node nodes - 1.
        const std::string index =
            pick(3) == 0 ? std::to_string(int64_t(v) - int64_t(nodes)) : std::to_string(v + 1);
        const char* forms[] = {"", "/1", "//2", "/3/4"};
        s += (pick(4) ? " " : "\t") + index + forms[pick(4)];
      }
    } else if (kind == 14) {
      s += "# a comment, f 1 2 3 and v 1 2 3 in it";
    } else if (kind == 15) {
      s += pick(2) ? "" : "  \t ";  // blank line
    } else if (kind == 16) {
      s += pick(2) ? "o part" + std::to_string(l) : "g group" + std::to_string(l) + " other";
    } else if (kind == 17) {
      s += pick(2) ? "s 1" : "usemtl steel";
    } else if (kind == 18) {
      s += pick(2) ? "vt 0.5 0.25" : "vn 0 0 1";
    } else {
      s += pick(2) ? "l 1 2" : "p 1";
    }
    s += line_end;
  }
  if (seed % 4 == 1) s += "f -1 -2 -3";  // the last line without a line end
  return s;
}

TEST(IoObjChunks, RandomFilesGiveTheSameMeshInAnyNumberOfChunks) {
  for (const char* line_end : {"\n", "\r\n", "\r"}) {
    for (uint32_t seed = 1; seed <= 12; ++seed) {
      const std::string text = random_obj(seed, line_end);
      ReadReport one_report;
      const Mesh one = parse_in_chunks(text, 1, one_report);
      ASSERT_GT(one.num_elements(), 10u);
      for (size_t chunks : kChunkCounts) {
        ReadReport report;
        const Mesh many = parse_in_chunks(text, chunks, report);
        expect_same_mesh(one, many, chunks);
        EXPECT_EQ(report.skipped_elements, one_report.skipped_elements);
        EXPECT_EQ(report.messages, one_report.messages);
      }
    }
  }
}

TEST(IoObjChunks, NegativeIndicesInALaterChunkCountFromTheWholeFile) {
  // 40 nodes on the x axis, node k at x = k; after them, faces by relative index only. In 40
  // chunks the faces' chunks hold no nodes at all, so their indices resolve only through the
  // node counts of the chunks before.
  std::string text;
  for (int k = 0; k < 40; ++k) text += "v " + std::to_string(k) + " 0 0\n";
  text += "f -1 -2 -3\n";  // nodes 39 38 37 (0-based)
  text += "g later\n";
  text += "f -40 -39 -38 1\n";  // not a face 1-based: -40 is node 0, so '1' repeats it
  const std::string bad = text;
  text.resize(text.size() - std::string("f -40 -39 -38 1\n").size());
  text += "f -40 -39 -38 4\n";  // nodes 0 1 2 3
  text += "v 40 0 0\n";
  text += "f -1 1 2\n";  // node 40, then 0 and 1
  for (size_t chunks : {size_t(1), size_t(2), size_t(7), size_t(40), size_t(1000)}) {
    ReadReport report;
    const Mesh m = parse_in_chunks(text, chunks, report);
    ASSERT_EQ(m.num_nodes(), 41u);
    EXPECT_EQ(m.points[40].x, 40.0);
    EXPECT_EQ(m.elem_offsets, (std::vector<uint32_t>{0, 3, 7, 10}));
    EXPECT_EQ(m.elem_nodes, (std::vector<uint32_t>{39, 38, 37, 0, 1, 2, 3, 40, 0, 1}));
    EXPECT_EQ(error_in_chunks(bad, chunks), "t.obj:43: element 1: node 0 repeated");
  }
}

TEST(IoObjChunks, ErrorsAreThoseOfOnePassWithTheFileLine) {
  // A long valid file with one bad line inserted at line 500 (after 499 node lines, so 499
  // nodes are defined when it is read); each error names line 500, in any number of chunks.
  std::string head;
  for (int k = 0; k < 499; ++k)
    head += "v " + std::to_string(k % 23) + " " + std::to_string(k / 23) + "\n";
  std::string tail;
  for (int k = 0; k < 300; ++k) tail += "f 1 2 24\nv 0.5 0.5 0\n";
  struct Case {
    std::string line;
    std::string expected;
  };
  const Case cases[] = {
      {"f 1 2 \\", "t.obj:500: expected a node index, found '\\'"},  // line continuation
      {"v 1 x 0", "t.obj:500: expected a node coordinate, found 'x'"},
      {"v 1 nan 0", "t.obj:500: non-finite node coordinate 'nan'"},
      {"v 1", "t.obj:500: node needs at least x and y coordinates"},
      {"f 1 2 500", "t.obj:500: element 0: node index 500 out of range (499 nodes defined so far)"},
      {"f -500 1 2",
       "t.obj:500: element 0: node index -500 out of range (499 nodes defined so far)"},
      {"f 1 -499 2", "t.obj:500: element 0: node 0 repeated"},  // -499 is node 0 too
      {"f 1 2 0", "t.obj:500: element 0: node index 0 out of range (499 nodes defined so far)"},
      {"f 1 2", "t.obj:500: element 0: has 2 nodes (a face needs 3 to 64)"},
      {"f 1 2 3 # face", "t.obj:500: comment after a face is not supported"},
      {"f 1/x 2 3", "t.obj:500: bad index '1/x'"},
      {"v 1 2\x01 3", "t.obj:500: control character 0x01 in a text file (binary data?)"},
  };
  for (const Case& c : cases) {
    for (const char* line_end : {"\n", "\r\n"}) {
      std::string text = head + c.line + line_end + tail;
      if (std::string(line_end) == "\r\n") {
        std::string crlf;
        for (char ch : text) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
        text = crlf;
      }
      EXPECT_EQ(error_in_chunks(text, 1), c.expected) << c.line;
      for (size_t chunks : kChunkCounts)
        EXPECT_EQ(error_in_chunks(text, chunks), c.expected)
            << c.line << ", " << chunks << " chunks";
    }
  }
}

TEST(IoObjChunks, LaterElementErrorsCountTheFacesOfEarlierChunks) {
  // Faces 0..299 are fine; face 300 (line 604) repeats a node: the message numbers the face in
  // the whole file, not within its chunk.
  std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
  for (int k = 0; k < 300; ++k) text += "f 1 2 3\n";
  text += "f 1 2 2\n";
  for (size_t chunks : kChunkCounts)
    EXPECT_EQ(error_in_chunks(text, chunks), "t.obj:305: element 300: node 1 repeated")
        << chunks << " chunks";
}

TEST(IoObjChunks, AChunkStartingWithAByteOrderMarkReadsAsOnePass) {
  // A byte-order mark is skipped only at the start of the file. In the middle it makes the line
  // an unknown keyword to both passes, also when a chunk starts there (the chunk's strict pass
  // would skip it and count a node tinyobjloader does not read: the file is then read again as
  // one piece).
  std::string text;
  for (int k = 0; k < 200; ++k) text += "v " + std::to_string(k) + " 1 0\n";
  text += "f 1 2 3\n\xEF\xBB\xBFv 9 9 0\nf 1 2 -1\n";
  for (size_t chunks : kChunkCounts) {
    ReadReport report;
    const Mesh m = parse_in_chunks(text, chunks, report);
    EXPECT_EQ(m.num_nodes(), 200u) << chunks << " chunks";
    EXPECT_EQ(m.elem_nodes, (std::vector<uint32_t>{0, 1, 2, 0, 1, 199})) << chunks << " chunks";
  }
}

TEST(IoObjChunks, CoordinatesAreCheckedAsNumbersWhateverTheirForm) {
  // The strict pass checks plain decimals without converting them and hands every other form
  // to std::from_chars: both must accept and reject exactly as before.
  const std::string ones300 = "1" + std::string(299, '0');      // 1e299: plain, finite
  const std::string ones301 = "1" + std::string(300, '0');      // 1e300: converted, finite
  const std::string ones400 = "1" + std::string(399, '0');      // 1e399: out of range
  const std::string tiny = "0." + std::string(298, '0') + "1";  // 1e-299
  const char* accepted[] = {"+1.5", "-0", "0.5", "12", "-3.25", "1e5", "-1.5E-3", "+7"};
  const std::pair<std::string, std::string> rejected[] = {
      {"1e400", "node coordinate '1e400' is out of range (beyond the largest or smallest double)"},
      {ones400,
       "node coordinate '100000000000000000000000...' is out of range (beyond the largest or "
       "smallest double)"},
      {"inf", "non-finite node coordinate 'inf'"},
      {"+-1", "expected a node coordinate, found '+-1'"},
      {"1.5.2", "expected a node coordinate, found '1.5.2'"},
      {"-", "expected a node coordinate, found '-'"},
      {"0x10", "expected a node coordinate, found '0x10'"},
  };
  const std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv ";
  const std::string tail = " 1 0\nf 1 2 3\n";
  std::vector<std::string> good(std::begin(accepted), std::end(accepted));
  for (const std::string& t : {ones300, ones301, tiny}) good.push_back(t);
  for (const std::string& tok : good)
    for (size_t chunks : {size_t(1), size_t(3)})
      EXPECT_EQ(error_in_chunks(head + tok + tail, chunks), "") << tok;
  for (const auto& [tok, what] : rejected)
    for (size_t chunks : {size_t(1), size_t(3)})
      EXPECT_EQ(error_in_chunks(head + tok + tail, chunks), "t.obj:4: " + what) << tok;
}

TEST(IoObjChunks, DefaultChunkingMatchesOnePassOnALargeFile) {
  // Over the 1 MiB default chunk size, so read_mesh()'s own choice (several chunks when OpenMP
  // has several threads) is exercised: a 300 x 300 quad grid, about 2.5 MB.
  const int n = 300;
  std::string text;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      text += "v " + std::to_string(i / 3.0) + " " + std::to_string(j / 7.0) + " 0\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i + 1;
      text += "f " + std::to_string(a) + " " + std::to_string(a + 1) + " " +
              std::to_string(a + n + 2) + " " + std::to_string(a + n + 1) + "\n";
    }
  ReadReport r1, r2;
  const Mesh one = parse_in_chunks(text, 1, r1);
  const Mesh chosen = parse_obj(text, "t.obj", r2);
  ASSERT_EQ(one.num_elements(), size_t(n) * n);
  EXPECT_EQ(one.elem_nodes[4 * (n * n - 1) + 2], uint32_t((n + 1) * (n + 1) - 1));
  expect_same_mesh(one, chosen, 0);
}

}  // namespace
}  // namespace meshsmooth
