// Malformed input for every parser: each must end in one MeshError whose message names the file
// and the line or element, quickly, without a crash and without allocating by a lying header.
// The files are generated here from one description per format, so every defect is tried on every
// format; tests/data/bad/ holds a few more, committed as found (also the fuzzers' seeds).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <regex>

#include "core/io/detail/formats.h"
#include "tests/support/test_io_util.h"

using namespace meshsmooth;
using namespace meshsmooth::test;

namespace {

// A mesh description with room for defects: coordinates as text, faces as 0-based indices.
struct Sketch {
  std::vector<std::string> points{"0 0 0", "1 0 0", "1 1 0", "0 1 0"};
  std::vector<std::vector<int64_t>> faces{{0, 1, 2}, {0, 2, 3}};
  std::string face_count;         // header count override ("" = the real one)
  size_t keep_points = SIZE_MAX;  // emit only this many point lines (header unchanged)
  size_t keep_faces = SIZE_MAX;
};

std::string render(const std::string& ext, const Sketch& s) {
  const std::string nf = s.face_count.empty() ? std::to_string(s.faces.size()) : s.face_count;
  const std::string np = std::to_string(s.points.size());
  size_t corners = 0;
  for (const auto& f : s.faces) corners += f.size();
  std::string t;
  auto points = [&](const std::string& prefix, bool tags) {
    for (size_t i = 0; i < s.points.size() && i < s.keep_points; ++i)
      t += prefix + (tags ? std::to_string(i + 1) + " " : "") + s.points[i] + "\n";
  };
  auto faces = [&](const std::string& prefix, bool count, int64_t base) {
    for (size_t e = 0; e < s.faces.size() && e < s.keep_faces; ++e) {
      t += prefix;
      if (count) t += std::to_string(s.faces[e].size());
      for (int64_t v : s.faces[e]) t += " " + std::to_string(v >= 0 ? v + base : v);
      t += "\n";
    }
  };
  if (ext == "obj") {
    points("v ", false);
    faces("f", false, 1);
  } else if (ext == "off") {
    t = "OFF\n" + np + " " + nf + " 0\n";
    points("", false);
    faces("", true, 0);
  } else if (ext == "ply") {
    t = "ply\nformat ascii 1.0\nelement vertex " + np +
        "\nproperty float x\nproperty float y\nproperty float z\nelement face " + nf +
        "\nproperty list uchar int vertex_indices\nend_header\n";
    points("", false);
    faces("", true, 0);
  } else if (ext == "msh") {
    t = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" + np + "\n";
    points("", true);
    t += "$EndNodes\n$Elements\n" + nf + "\n";
    for (size_t e = 0; e < s.faces.size() && e < s.keep_faces; ++e) {
      t += std::to_string(e + 1) + (s.faces[e].size() == 4 ? " 3" : " 2") + " 2 0 1";
      for (int64_t v : s.faces[e]) t += " " + std::to_string(v >= 0 ? v + 1 : v);
      t += "\n";
    }
    t += "$EndElements\n";
  } else if (ext == "vtk") {
    t = "# vtk DataFile Version 3.0\nbad\nASCII\nDATASET POLYDATA\nPOINTS " + np + " double\n";
    points("", false);
    t += "POLYGONS " + nf + " " + std::to_string(corners + s.faces.size()) + "\n";
    faces("", true, 0);
  } else if (ext == "vtu") {
    // The face count goes into NumberOfCells; offsets and types follow the faces written.
    t = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\">\n"
        "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" +
        np + "\" NumberOfCells=\"" + nf +
        "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    points("", false);
    t += "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\">\n";
    faces("", false, 0);
    std::string offsets, types;
    size_t end = 0;
    for (size_t e = 0; e < s.faces.size() && e < s.keep_faces; ++e) {
      end += s.faces[e].size();
      offsets += std::to_string(end) + "\n";
      types += s.faces[e].size() == 3 ? "5\n" : s.faces[e].size() == 4 ? "9\n" : "7\n";
    }
    t += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\">\n" + offsets +
         "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\">\n" + types +
         "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  }
  return t;
}

const std::vector<std::string> kFormats = {"obj", "off", "ply", "msh", "vtk", "vtu"};

struct BadCase {
  std::string name;
  Sketch sketch;
  bool needs_location = true;  // the message must give a line or an element
};

std::vector<BadCase> bad_cases() {
  std::vector<BadCase> cases;
  auto add = [&](const std::string& name, const std::function<void(Sketch&)>& edit) {
    BadCase c;
    c.name = name;
    edit(c.sketch);
    cases.push_back(c);
  };
  add("truncated-nodes", [](Sketch& s) { s.keep_points = 2, s.keep_faces = 0; });
  add("truncated-elements", [](Sketch& s) { s.keep_faces = 1; });
  add("huge-count", [](Sketch& s) {
    s.face_count = "1000000000000";
    s.faces.push_back({0, 1, 1000000000000});  // OBJ has no count: a huge index instead
  });
  add("negative-index", [](Sketch& s) { s.faces[1][1] = -7; });
  add("out-of-range-index", [](Sketch& s) { s.faces[1][2] = 4; });
  add("nan", [](Sketch& s) { s.points[1] = "nan 0 0"; });
  add("inf", [](Sketch& s) { s.points[2] = "1 inf 0"; });
  add("overflow", [](Sketch& s) { s.points[2] = "1 1e999 0"; });
  add("junk-number", [](Sketch& s) { s.points[2] = "1 1x 0"; });
  add("one-node-face", [](Sketch& s) { s.faces[1] = {2}; });
  add("repeated-node", [](Sketch& s) { s.faces[1] = {0, 2, 2}; });
  add("non-manifold", [](Sketch& s) {
    s.points.push_back("0.5 -1 0");
    s.points.push_back("0.5 2 0");
    s.faces = {{0, 1, 2}, {1, 0, 4}, {0, 1, 5}};
  });
  return cases;
}

bool names_line(const std::string& msg, const std::string& file) {
  return std::regex_search(
      msg, std::regex(std::regex_replace(file, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                      ":[0-9]+: "));
}

// Reads `path`, expecting a MeshError naming it (and its line or element when `location`).
void expect_clean_error(const std::string& path, bool location, const std::string& what) {
  SCOPED_TRACE(what);
  const auto start = std::chrono::steady_clock::now();
  std::string msg;
  try {
    read_mesh(path);
    ADD_FAILURE() << "read without error";
    return;
  } catch (const MeshError& e) {
    msg = e.what();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 1.0) << msg;
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "not one line: " << msg;
  if (location) {
    EXPECT_TRUE(names_line(msg, path) || msg.find("element") != std::string::npos) << msg;
  }
}

}  // namespace

TEST(IoBadInput, TheSketchItselfIsValidInEveryFormat) {
  TempDir dir;
  for (const std::string& ext : kFormats) {
    write_text(dir.file("good." + ext), render(ext, Sketch{}));
    EXPECT_EQ(read_mesh(dir.file("good." + ext)).num_elements(), 2u) << ext;
  }
}

TEST(IoBadInput, EveryDefectInEveryFormatGivesALocatedError) {
  TempDir dir;
  for (const std::string& ext : kFormats)
    for (const BadCase& c : bad_cases()) {
      // OBJ has no counts: a file cut after a whole line is a smaller valid mesh (cut inside a
      // face line, it is an error: IoBadInput.ObjCutInsideAFace).
      if (ext == "obj" && c.name == "truncated-elements") continue;
      const std::string path = dir.file(c.name + "." + ext);
      write_text(path, render(ext, c.sketch));
      expect_clean_error(path, c.needs_location, c.name + "." + ext);
    }
}

TEST(IoBadInput, ParseErrorsGiveTheLine) {
  TempDir dir;
  // The NaN is on the third line of the OBJ and OFF node lists: check the number itself.
  Sketch s;
  s.points[1] = "nan 0 0";
  write_text(dir.file("nan.obj"), render("obj", s));
  EXPECT_NE(read_error(dir.file("nan.obj")).find("nan.obj:2: "), std::string::npos)
      << read_error(dir.file("nan.obj"));
  write_text(dir.file("nan.off"), render("off", s));
  EXPECT_NE(read_error(dir.file("nan.off")).find("nan.off:4: "), std::string::npos)
      << read_error(dir.file("nan.off"));
  s = Sketch{};
  s.faces[1] = {2};
  write_text(dir.file("one.obj"), render("obj", s));
  EXPECT_NE(read_error(dir.file("one.obj")).find("one.obj:6: element 1: has 1 nodes"),
            std::string::npos)
      << read_error(dir.file("one.obj"));
}

TEST(IoBadInput, HugeCountsFailOnTheSizeCheckBeforeAllocating) {
  // The message proves the count was compared with the bytes present, before any reserve.
  TempDir dir;
  Sketch s;
  s.face_count = "1000000000000";
  for (const std::string ext : {"off", "ply", "msh", "vtk", "vtu"}) {
    write_text(dir.file("huge." + ext), render(ext, s));
    const std::string msg = read_error(dir.file("huge." + ext));
    EXPECT_NE(msg.find("1000000000000"), std::string::npos) << msg;
    EXPECT_NE(msg.find("bytes"), std::string::npos) << msg;
  }
}

TEST(IoBadInput, BinaryVariantsOfTextFormatsSaySo) {
  TempDir dir;
  write_text(dir.file("b.vtk"), std::string("# vtk DataFile Version 3.0\nx\nBINARY\n\0\x01", 38));
  EXPECT_NE(read_error(dir.file("b.vtk")).find("b.vtk:3: binary legacy VTK is not supported"),
            std::string::npos)
      << read_error(dir.file("b.vtk"));
}

TEST(IoBadInput, ObjCutInsideAFace) {
  TempDir dir;
  write_text(dir.file("cut.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2");
  EXPECT_NE(read_error(dir.file("cut.obj")).find("cut.obj:4: element 0: has 2 nodes"),
            std::string::npos)
      << read_error(dir.file("cut.obj"));
}

TEST(IoBadInput, EmptyJunkAndMissingFiles) {
  TempDir dir;
  std::string junk;
  for (int i = 0; i < 4096; ++i) junk += char((i * 7919 + 13) % 256);
  for (const std::string& ext : kFormats) {
    write_text(dir.file("empty." + ext), "");
    expect_clean_error(dir.file("empty." + ext), false, "empty." + ext);
    write_text(dir.file("blank." + ext), "\n\n  \r\n");
    expect_clean_error(dir.file("blank." + ext), false, "blank." + ext);
    write_text(dir.file("junk." + ext), junk);
    expect_clean_error(dir.file("junk." + ext), true, "junk." + ext);
    expect_clean_error(dir.file("missing." + ext), false, "missing." + ext);
  }
  write_text(dir.file("mesh.xyz"), "solid x\n");
  expect_clean_error(dir.file("mesh.xyz"), false, "unknown extension");
  EXPECT_NE(read_error(dir.file("mesh.xyz")).find("unknown mesh format"), std::string::npos);
  EXPECT_NE(read_error(dir.file("noext")).find("no file extension"), std::string::npos);
  std::filesystem::create_directory(dir.file("folder.obj"));
  expect_clean_error(dir.file("folder.obj"), false, "a directory");
}

TEST(IoBadInput, StlEmptyJunkAndMissingFiles) {
  // Binary STL has no lines: its errors name the facet, or the sizes that disagree.
  TempDir dir;
  std::string junk;
  for (int i = 0; i < 4096; ++i) junk += char((i * 7919 + 13) % 256);
  write_text(dir.file("empty.stl"), "");
  expect_clean_error(dir.file("empty.stl"), false, "empty.stl");
  write_text(dir.file("blank.stl"), "\n\n  \r\n");
  expect_clean_error(dir.file("blank.stl"), false, "blank.stl");
  write_text(dir.file("junk.stl"), junk);
  expect_clean_error(dir.file("junk.stl"), false, "junk.stl");
  EXPECT_NE(read_error(dir.file("junk.stl")).find("but the file has 4096 bytes"),
            std::string::npos);
  write_text(dir.file("solid-junk.stl"), "solid " + junk);
  expect_clean_error(dir.file("solid-junk.stl"), false, "solid-junk.stl");
  expect_clean_error(dir.file("missing.stl"), false, "missing.stl");
  // A header whose count claims 2^32 - 1 facets of a short file: refused by the size check.
  write_text(dir.file("huge.stl"),
             std::string(80, ' ') + "\xff\xff\xff\xff" + std::string(50, '\0'));
  expect_clean_error(dir.file("huge.stl"), false, "huge.stl");
}

TEST(IoBadInput, MixedLineEndingsAndByteOrderMarkLoad) {
  TempDir dir;
  for (const std::string& ext : kFormats) {
    std::string text = render(ext, Sketch{}), mixed;
    int k = 0;
    for (char c : text) {
      if (c == '\n' && (k++ % 2 == 0)) mixed += '\r';
      mixed += c;
    }
    write_text(dir.file("mixed." + ext), mixed);
    EXPECT_EQ(read_mesh(dir.file("mixed." + ext)).num_elements(), 2u) << ext;
    write_text(dir.file("crlf." + ext), std::regex_replace(text, std::regex("\n"), "\r\n"));
    EXPECT_EQ(read_mesh(dir.file("crlf." + ext)).num_elements(), 2u) << ext;
    write_text(dir.file("bom." + ext), "\xEF\xBB\xBF" + text);
    Mesh m = read_mesh(dir.file("bom." + ext));
    EXPECT_EQ(m.num_elements(), 2u) << ext;
    EXPECT_EQ(m.num_nodes(), 4u) << ext;
  }
}

TEST(IoBadInput, BinaryPlyDefectsInBothByteOrders) {
  TempDir dir;
  for (const std::string order : {"little", "big"}) {
    SCOPED_TRACE(order);
    const std::string header = "ply\nformat binary_" + order +
                               "_endian 1.0\nelement vertex 3\nproperty double x\n"
                               "property double y\nelement face FACES\n"
                               "property list uchar int vertex_indices\nend_header\n";
    std::string body(48, '\0');  // three nodes at the origin
    auto with_faces = [&](const std::string& n) {
      return std::regex_replace(header, std::regex("FACES"), n) + body;
    };
    write_text(dir.file("huge.ply"), with_faces("1000000000000"));
    expect_clean_error(dir.file("huge.ply"), true, "huge binary");
    write_text(dir.file("truncated.ply"), with_faces("1") + std::string("\x03\x00\x00", 3));
    expect_clean_error(dir.file("truncated.ply"), true, "truncated binary");
    write_text(dir.file("bigface.ply"),
               with_faces("1") + std::string(1, '\xff') + std::string(4 * 255, '\0'));
    expect_clean_error(dir.file("bigface.ply"), true, "255-node face");
    // An index past the nodes: 7 in the file's byte order.
    const std::string seven =
        order == "big" ? std::string("\0\0\0\x07", 4) : std::string("\x07\0\0\0", 4);
    write_text(dir.file("index.ply"), with_faces("1") + "\x03" + std::string(8, '\0') + seven);
    EXPECT_NE(read_error(dir.file("index.ply")).find("node index 7 out of range"),
              std::string::npos)
        << read_error(dir.file("index.ply"));
    // NaN stored in binary, in the file's byte order.
    std::string nan_body = body;
    const double nan = std::nan("");
    std::memcpy(nan_body.data() + 8, &nan, 8);
    if (order == "big") std::reverse(nan_body.begin() + 8, nan_body.begin() + 16);
    write_text(dir.file("nan.ply"),
               std::regex_replace(header, std::regex("FACES"), "0") + nan_body);
    expect_clean_error(dir.file("nan.ply"), true, "binary NaN");
  }
}

TEST(IoBadInput, CommittedCorpusFailsCleanlyAndGoodSeedsLoad) {
  const std::string root = std::string(MESHSMOOTH_SOURCE_DIR) + "/tests/data/";
  size_t bad = 0, good = 0;
  for (auto& entry : std::filesystem::directory_iterator(root + "bad")) {
    expect_clean_error(entry.path().string(), false, entry.path().filename().string());
    ++bad;
  }
  for (auto& entry : std::filesystem::directory_iterator(root + "good")) {
    // Compressed VTU reads only in a build with zlib (it says so otherwise: IoVtu).
    const std::string file = entry.path().filename().string();
    if (!vtu_reads_compressed() && file.find("-zlib.vtu") != std::string::npos) continue;
    EXPECT_NO_THROW(read_mesh(entry.path().string())) << entry.path();
    ++good;
  }
  EXPECT_GE(bad, 5u);
  EXPECT_GE(good, 5u);
}
