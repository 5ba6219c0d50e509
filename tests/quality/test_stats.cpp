// Quality statistics on hand-built meshes whose numbers are obvious, and on given quality vectors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/mesh/mesh.h"
#include "core/quality/stats.h"

using namespace meshsmooth;

namespace {

// A strip of unit squares (quality 1 under every metric) with a triangle fan attached, so the
// mesh mixes sizes 3 and 4:
//   nodes 0..5: (0,0) (1,0) (2,0) (0,1) (1,1) (2,1); quads [0 1 4 3], [1 2 5 4];
//   triangle [2 6 5] with node 6 = (3, 0): right isosceles, radius ratio 2(sqrt2 - 1) = 0.8284.
Mesh squares_and_triangle() {
  Mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {3, 0, 0}};
  m.add_element({0, 1, 4, 3});
  m.add_element({1, 2, 5, 4});
  m.add_element({2, 6, 5});
  validate_mesh(m, "t");
  return m;
}

// A mesh with n elements (disjoint triangles) to hang given quality vectors on.
Mesh n_triangles(size_t n, int size = 3) {
  Mesh m;
  for (size_t e = 0; e < n; ++e) {
    std::vector<uint32_t> ids;
    for (int k = 0; k < size; ++k) {
      double t = 2 * kPi * k / size;
      ids.push_back(uint32_t(m.points.size()));
      m.points.push_back({3.0 * double(e) + std::cos(t), std::sin(t), 0});
    }
    m.add_element(ids.data(), size);
  }
  return m;
}

}  // namespace

TEST(Stats, MixedMeshByHand) {
  Mesh m = squares_and_triangle();
  const double rr = 2 * (std::sqrt(2.0) - 1);  // the triangle's radius ratio
  StatsOptions options;
  options.bins = 10;
  QualityStats s = compute_quality_stats(m, Metric::Auto, options);
  ASSERT_EQ(s.edges.size(), 11u);
  EXPECT_EQ(s.edges.front(), 0.0);
  EXPECT_EQ(s.edges.back(), 1.0);
  EXPECT_DOUBLE_EQ(s.edges[3], 0.3);

  EXPECT_EQ(s.total.count, 3u);
  EXPECT_NEAR(s.total.mean, (1 + 1 + rr) / 3, 1e-14);
  EXPECT_NEAR(s.total.min, rr, 1e-14);
  EXPECT_NEAR(s.total.max, 1.0, 1e-14);
  EXPECT_EQ(s.total.invalid, 0u);
  // 0.8284 is in bin 8 = [0.8, 0.9); the two squares (q = 1) in the last bin.
  std::vector<size_t> expected_hist(10, 0);
  expected_hist[8] = 1;
  expected_hist[9] = 2;
  EXPECT_EQ(s.total.histogram, expected_hist);
  // Worst first: the triangle (element 2), then the squares tied at 1, by id.
  EXPECT_EQ(s.total.worst, (std::vector<uint32_t>{2, 0, 1}));

  ASSERT_EQ(s.by_size.size(), 2u);
  const QualitySummary& tri = s.by_size.at(3);
  EXPECT_EQ(tri.count, 1u);
  EXPECT_NEAR(tri.mean, rr, 1e-14);
  EXPECT_EQ(tri.worst, (std::vector<uint32_t>{2}));
  const QualitySummary& quad = s.by_size.at(4);
  EXPECT_EQ(quad.count, 2u);
  EXPECT_NEAR(quad.mean, 1.0, 1e-14);
  EXPECT_NEAR(quad.min, 1.0, 1e-14);
  EXPECT_EQ(quad.histogram[9], 2u);
  EXPECT_EQ(quad.worst, (std::vector<uint32_t>{0, 1}));

  // Mean ratio instead: the triangle scores sqrt3/2 = 0.866, the squares still 1.
  QualityStats mr = compute_quality_stats(m, Metric::MeanRatio, options);
  EXPECT_NEAR(mr.by_size.at(3).mean, std::sqrt(3.0) / 2, 1e-14);
}

TEST(Stats, PerElementQualityVectorMatchesElementQuality) {
  Mesh m = squares_and_triangle();
  std::vector<double> q = element_qualities(m, Metric::MinAngle);
  ASSERT_EQ(q.size(), 3u);
  EXPECT_NEAR(q[0], 1.0, 1e-14);
  EXPECT_NEAR(q[1], 1.0, 1e-14);
  EXPECT_NEAR(q[2], 0.75, 1e-14);  // 45 / 60 degrees
}

TEST(Stats, GivenVectorInvalidHistogramAndTies) {
  // Qualities chosen by hand: two invalid (0 and -0.5), a tie at 0.25, and the bin edges.
  Mesh m = n_triangles(7);
  std::vector<double> q = {0.25, -0.5, 1.0, 0.0, 0.25, 0.5, 0.75};
  StatsOptions options;
  options.bins = 4;  // edges 0, 0.25, 0.5, 0.75, 1
  options.worst = 4;
  QualityStats s = quality_stats(m, q, options);
  EXPECT_EQ(s.edges, (std::vector<double>{0, 0.25, 0.5, 0.75, 1.0}));
  EXPECT_EQ(s.total.count, 7u);
  EXPECT_EQ(s.total.invalid, 2u);  // q <= 0: elements 1 and 3
  EXPECT_DOUBLE_EQ(s.total.mean, (0.25 - 0.5 + 1.0 + 0.0 + 0.25 + 0.5 + 0.75) / 7);
  EXPECT_EQ(s.total.min, -0.5);
  EXPECT_EQ(s.total.max, 1.0);
  // A value on an edge goes into the bin it opens: 0.25, 0.25 -> bin 1; 0.5 -> bin 2;
  // 0.75 -> bin 3; 1.0 -> the last bin (3) too. Invalid elements are in no bin.
  EXPECT_EQ(s.total.histogram, (std::vector<size_t>{0, 2, 1, 2}));
  // Lowest first: -0.5 (1), 0 (3), then the tie at 0.25 by id: 0, 4.
  EXPECT_EQ(s.total.worst, (std::vector<uint32_t>{1, 3, 0, 4}));
  // Histogram counts plus invalid account for every element.
  size_t sum = s.total.invalid;
  for (size_t c : s.total.histogram) sum += c;
  EXPECT_EQ(sum, s.total.count);
}

TEST(Stats, BinEdgesAreConsistentForEveryBinCount) {
  // Property: for any bin count, each value lands in the bin whose reported edges contain it.
  Mesh m = n_triangles(1000);
  std::vector<double> q(1000);
  for (size_t i = 0; i < q.size(); ++i) q[i] = double(i + 1) / 1000.0;  // 0.001 .. 1
  for (int bins = 1; bins <= 64; ++bins) {
    StatsOptions options;
    options.bins = bins;
    options.worst = 0;
    QualityStats s = quality_stats(m, q, options);
    std::vector<size_t> expected(size_t(bins), 0);
    for (double v : q) {
      size_t b = 0;
      while (b + 1 < size_t(bins) && v >= s.edges[b + 1]) ++b;
      expected[b]++;
    }
    EXPECT_EQ(s.total.histogram, expected) << bins << " bins";
    EXPECT_TRUE(s.total.worst.empty());
  }
}

TEST(Stats, WorstIsCappedBySetSize) {
  Mesh m = n_triangles(3);
  StatsOptions options;
  options.worst = 10;
  QualityStats s = quality_stats(m, {0.9, 0.1, 0.5}, options);
  EXPECT_EQ(s.total.worst, (std::vector<uint32_t>{1, 2, 0}));
}

TEST(Stats, BySizeSeparatesSizes) {
  // Elements 0, 1 triangles; 2 a pentagon; 3 a triangle. Per-size sets see only their own.
  Mesh m = n_triangles(2);
  Mesh pent = n_triangles(1, 5), tri = n_triangles(1);
  for (Mesh* extra : {&pent, &tri}) {
    uint32_t base = uint32_t(m.points.size());
    m.points.insert(m.points.end(), extra->points.begin(), extra->points.end());
    std::vector<uint32_t> ids;
    for (uint32_t v : extra->elem_nodes) ids.push_back(base + v);
    m.add_element(ids.data(), int(ids.size()));
  }
  QualityStats s = quality_stats(m, {0.2, 0.4, -0.1, 0.6}, {});
  ASSERT_EQ(s.by_size.size(), 2u);
  EXPECT_EQ(s.by_size.at(3).count, 3u);
  EXPECT_DOUBLE_EQ(s.by_size.at(3).mean, (0.2 + 0.4 + 0.6) / 3);
  EXPECT_EQ(s.by_size.at(3).invalid, 0u);
  EXPECT_EQ(s.by_size.at(3).worst, (std::vector<uint32_t>{0, 1, 3}));
  EXPECT_EQ(s.by_size.at(5).count, 1u);
  EXPECT_EQ(s.by_size.at(5).invalid, 1u);
  EXPECT_EQ(s.by_size.at(5).min, -0.1);
  EXPECT_EQ(s.by_size.at(5).worst, (std::vector<uint32_t>{2}));
  EXPECT_EQ(s.total.invalid, 1u);
  EXPECT_EQ(s.total.worst.front(), 2u);
}

TEST(Stats, InvertedElementCountsAsInvalid) {
  // Two disjoint unit squares, the second listed clockwise (an inverted element, as smoothing
  // might leave it): mean ratio 1 and -1 (every corner det is -1, |D|_F^2 = 2).
  Mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
              {2, 0, 0}, {3, 0, 0}, {3, 1, 0}, {2, 1, 0}};
  m.add_element({0, 1, 2, 3});
  m.add_element({4, 7, 6, 5});
  QualityStats s = compute_quality_stats(m, Metric::MeanRatio, {});
  EXPECT_EQ(s.by_size.at(4).invalid, 1u);
  EXPECT_EQ(s.total.worst, (std::vector<uint32_t>{1, 0}));
  EXPECT_NEAR(s.total.min, -1.0, 1e-14);
  EXPECT_NEAR(s.total.mean, 0.0, 1e-14);
  EXPECT_EQ(s.total.histogram.back(), 1u);
}

TEST(Stats, BadArgumentsThrow) {
  Mesh m = n_triangles(2);
  EXPECT_THROW(quality_stats(m, {0.5}, {}), std::invalid_argument);
  StatsOptions zero_bins;
  zero_bins.bins = 0;
  EXPECT_THROW(quality_stats(m, {0.5, 0.5}, zero_bins), std::invalid_argument);
  EXPECT_THROW(quality_stats(m, {0.5, std::nan("")}, {}), std::invalid_argument);
}

TEST(Stats, EmptyMeshHasNaNSummary) {
  Mesh m;
  QualityStats s = quality_stats(m, {}, {});
  EXPECT_EQ(s.total.count, 0u);
  EXPECT_TRUE(std::isnan(s.total.mean));
  EXPECT_TRUE(s.by_size.empty());
  EXPECT_EQ(s.total.histogram.size(), 20u);  // default 20 bins
  EXPECT_EQ(s.edges.size(), 21u);
}

TEST(Stats, RandomVectorsAgreeWithBruteForce) {
  // Property over many seeds: the statistics agree with a direct recount (full sort for the
  // worst list, a linear scan of the edges for the bins), and the counts account for every
  // element. Values are drawn on a coarse grid so that ties and exact edge hits are common.
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    std::mt19937_64 rng(seed);
    const size_t n = 1 + rng() % 300;
    Mesh m = n_triangles(n);
    std::vector<double> q(n);
    for (double& v : q) v = double(int(rng() % 41) - 10) / 30.0;  // -1/3 .. 1 in steps of 1/30
    StatsOptions options;
    options.bins = 1 + int(rng() % 30);
    options.worst = rng() % 20;
    QualityStats s = quality_stats(m, q, options);

    std::vector<uint32_t> order(n);
    for (size_t i = 0; i < n; ++i) order[i] = uint32_t(i);
    std::sort(order.begin(), order.end(),
              [&](uint32_t a, uint32_t b) { return q[a] < q[b] || (q[a] == q[b] && a < b); });
    order.resize(std::min(n, options.worst));
    EXPECT_EQ(s.total.worst, order) << "seed " << seed;

    std::vector<size_t> hist(size_t(options.bins), 0);
    size_t invalid = 0;
    double sum = 0;
    for (double v : q) {
      sum += v;
      if (v <= 0) {
        ++invalid;
        continue;
      }
      size_t b = 0;
      while (b + 1 < hist.size() && v >= s.edges[b + 1]) ++b;
      hist[b]++;
    }
    EXPECT_EQ(s.total.histogram, hist) << "seed " << seed;
    EXPECT_EQ(s.total.invalid, invalid);
    EXPECT_NEAR(s.total.mean, sum / double(n), 1e-12);
    EXPECT_EQ(s.total.min, *std::min_element(q.begin(), q.end()));
    EXPECT_EQ(s.total.max, *std::max_element(q.begin(), q.end()));
  }
}
