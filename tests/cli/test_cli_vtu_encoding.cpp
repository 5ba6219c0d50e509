// A VTU comes back from `meshsmooth smooth` and `convert` in the data format and compression it
// came in (as an MSH keeps its version), unless --ascii or --binary say otherwise.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>

#include "core/io/detail/formats.h"
#include "tests/support/test_io_util.h"

using namespace meshsmooth;
using namespace meshsmooth::test;

namespace {

int run_cli(const std::string& args) {
  const std::string cmd = std::string(MESHSMOOTH_CLI) + " " + args + " >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

TEST(CliVtuEncoding, SmoothAndConvertKeepTheInputsDataFormatAndCompression) {
  TempDir dir;
  const Mesh plate = triangle_grid(6, 5);
  for (VtuData data :
       {VtuData::Ascii, VtuData::Binary, VtuData::AppendedRaw, VtuData::AppendedBase64})
    for (bool zlib : {false, true}) {
      if (zlib && (data == VtuData::Ascii || !vtu_reads_compressed())) continue;
      WriteOptions o;
      o.vtu_data = data;
      o.vtu_zlib = zlib;
      const std::string in = dir.file("in.vtu");
      write_mesh(plate, in, o);
      for (const std::string command : {"smooth", "convert"}) {
        const std::string to = command == "smooth" ? " -o " : " ";
        const std::string what =
            command + " of data format " + std::to_string(int(data)) + (zlib ? " zlib" : "");
        const std::string out = dir.file("out.vtu");
        ASSERT_EQ(run_cli(command + " " + in + to + out), 0) << what;
        ReadReport report;
        const Mesh back = read_mesh(out, &report);
        EXPECT_EQ(back.num_elements(), plate.num_elements()) << what;
        EXPECT_EQ(report.vtu_data, data) << what;
        EXPECT_EQ(report.vtu_zlib, zlib) << what;
        // --ascii writes text (no compression); --binary inline base64, compressed as it came.
        if (data != VtuData::AppendedRaw) continue;
        ASSERT_EQ(run_cli(command + " " + in + to + out + " --ascii"), 0) << what;
        read_mesh(out, &report);
        EXPECT_EQ(report.vtu_data, VtuData::Ascii) << what;
        EXPECT_FALSE(report.vtu_zlib) << what;
        ASSERT_EQ(run_cli(command + " " + in + to + out + " --binary"), 0) << what;
        read_mesh(out, &report);
        EXPECT_EQ(report.vtu_data, VtuData::Binary) << what;
        EXPECT_EQ(report.vtu_zlib, zlib) << what;
      }
    }
}
