// The option table (core/smoother/option_table.h): every row reads and writes its field through
// its text form, refuses what its bounds exclude (naming the key and the bounds), validate()
// catches a bad value in any numeric field, and Smoother::set_options() rebuilds the constraints
// exactly when a row that needs it changed.
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <set>

#include "core/mesh/error.h"
#include "core/smoother/option_table.h"
#include "core/smoother/smoother.h"
#include "core/surface/features.h"
#include "generate/generate_surface.h"
#include "tests/support/cpu_cycle_backend.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth {
namespace {

bool numeric(const OptionInfo& row) {
  return row.type == OptionType::Int || row.type == OptionType::Real ||
         row.type == OptionType::RealList;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// The bounds as the messages write them, e.g. "[0, 180]" or "(0, 1]".
std::string bounds(const OptionInfo& row) {
  auto shortest = [&row](double v) {
    if (row.type == OptionType::Int) return std::to_string(int(v));
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
  };
  return std::string(row.min_exclusive ? "(" : "[") + shortest(row.min) + ", " + shortest(row.max) +
         "]";
}

/// Every row's text form in `o`.
std::vector<std::string> all_values(const SmoothOptions& o) {
  std::vector<std::string> v;
  for (const OptionInfo& row : option_table()) v.push_back(option_value(o, row.key));
  return v;
}

TEST(OptionTable, KeysAreUniqueAndEveryRowIsDescribed) {
  std::set<std::string> keys;
  for (const OptionInfo& row : option_table()) {
    EXPECT_TRUE(keys.insert(row.key).second) << "duplicate key " << row.key;
    EXPECT_EQ(find_option(row.key), &row);
    EXPECT_FALSE(row.help.empty()) << row.key;
    EXPECT_EQ(row.key.find_first_not_of("abcdefghijklmnopqrstuvwxyz-"), std::string::npos)
        << row.key;
    if (numeric(row)) {
      EXPECT_LT(row.min, row.max) << row.key;
      // An editor slider spans values the engine accepts, and the default lies on it.
      EXPECT_LE(row.min, row.slider_min) << row.key;
      EXPECT_LT(row.slider_min, row.slider_max) << row.key;
      EXPECT_LE(row.slider_max, row.max) << row.key;
      if (row.type != OptionType::RealList) {
        const double d = std::stod(row.default_value);
        EXPECT_TRUE(d >= row.slider_min && d <= row.slider_max) << row.key;
      }
    }
    if (row.type == OptionType::Choice) {
      EXPECT_GE(row.choices.size(), 2u) << row.key;
    }
  }
  EXPECT_EQ(find_option("no-such-option"), nullptr);
  SmoothOptions o;
  EXPECT_EQ(set_option(o, "no-such-option", "1"), "unknown option 'no-such-option'");
}

// The flags the CLI, the scripts and the docs have always used are table keys.
TEST(OptionTable, TodaysFlagSpellingsAreKeys) {
  for (const char* key : {"method",        "variant",
                          "cycles",        "tol",
                          "metric",        "stretch",
                          "boundary",      "corner-angle",
                          "guard",         "finish",
                          "weights",       "eta",
                          "lambda-metric", "guard-partial-rounds",
                          "polish",        "relax-rho",
                          "relax",         "node-search",
                          "project",       "feature-angle",
                          "max-deviation", "device"})
    EXPECT_NE(find_option(key), nullptr) << key;
}

TEST(OptionTable, EveryRowRoundTripsItsDefault) {
  const SmoothOptions defaults;
  EXPECT_EQ(validate(defaults), "");
  const std::vector<std::string> before = all_values(defaults);
  for (const OptionInfo& row : option_table()) {
    EXPECT_EQ(row.default_value, option_value(defaults, row.key)) << row.key;
    SmoothOptions o;
    EXPECT_EQ(set_option(o, row.key, row.default_value), "") << row.key;
    EXPECT_EQ(all_values(o), before) << row.key;  // that row unchanged, and no other touched
  }
}

// The default variant's figures that the docs quote are the table's defaults.
TEST(OptionTable, DefaultsAreReadFromTheStruct) {
  EXPECT_EQ(find_option("cycles")->default_value, "50");
  EXPECT_EQ(find_option("tol")->default_value, "1e-05");
  EXPECT_EQ(find_option("max-deviation")->default_value, "0.05");
  EXPECT_EQ(find_option("guard")->default_value, "on");
  EXPECT_EQ(find_option("weights")->default_value, "equal");
  EXPECT_EQ(find_option("relax-rho")->default_value, "0.03,0.01");
  EXPECT_EQ(find_option("pins")->default_value, "");
}

TEST(OptionTable, ValuesRoundTripThroughTheirText) {
  SmoothOptions o;
  ASSERT_EQ(set_option(o, "stretch", "1.3"), "");
  EXPECT_EQ(o.sso.stretch, 1.3);
  EXPECT_EQ(option_value(o, "stretch"), "1.3");
  ASSERT_EQ(set_option(o, "tol", "0.1"), "");
  EXPECT_EQ(o.stop.tol, 0.1);  // the shortest text reads back to the same double
  ASSERT_EQ(set_option(o, "cycles", "7"), "");
  EXPECT_EQ(o.stop.cycles, 7);
  ASSERT_EQ(set_option(o, "guard", "off"), "");
  EXPECT_FALSE(o.guard.enabled);
  ASSERT_EQ(set_option(o, "guard", "1"), "");
  EXPECT_TRUE(o.guard.enabled);
  ASSERT_EQ(set_option(o, "boundary", "slide"), "");
  EXPECT_EQ(o.boundary.mode, BoundaryMode::Slide);
  ASSERT_EQ(set_option(o, "pins", "4, 9,17"), "");
  EXPECT_EQ(o.boundary.pins, (std::vector<uint32_t>{4, 9, 17}));
  EXPECT_EQ(option_value(o, "pins"), "4,9,17");
  ASSERT_EQ(set_option(o, "relax-rho", "0.02"), "");
  EXPECT_EQ(o.passes.finish_pass.relax_rhos, std::vector<double>{0.02});
  ASSERT_EQ(set_option(o, "relax-rho", ""), "");
  EXPECT_TRUE(o.passes.finish_pass.relax_rhos.empty());
  ASSERT_EQ(set_option(o, "lambda-metric", "mean-ratio"), "");
  EXPECT_EQ(o.sso.lambda_metric, Metric::MeanRatio);
  ASSERT_EQ(set_option(o, "device", "auto"), "");
  EXPECT_EQ(o.device, CycleDevice::Auto);
  EXPECT_EQ(validate(o), "");
}

TEST(OptionTable, NumericRowsRefuseNonFiniteAndOutOfRangeNamingKeyAndBounds) {
  for (const OptionInfo& row : option_table()) {
    if (!numeric(row)) continue;
    const std::string range = bounds(row);
    std::vector<std::string> refused{
        "nan", "inf", "-inf", "abc", number_text(row.max + 1), number_text(row.min - 1)};
    if (row.min_exclusive) refused.push_back(number_text(row.min));
    if (row.type == OptionType::Int) refused.push_back(number_text(row.min + 0.5));
    for (const std::string& value : refused) {
      SmoothOptions o;
      const std::vector<std::string> before = all_values(o);
      const std::string error = set_option(o, row.key, value);
      EXPECT_EQ(error.rfind(row.key + ": ", 0), 0u) << row.key << " " << value << ": " << error;
      EXPECT_NE(error.find(range), std::string::npos) << row.key << " " << value << ": " << error;
      EXPECT_EQ(error.find('\n'), std::string::npos) << error;
      EXPECT_EQ(all_values(o), before) << row.key << ": a refused value changed the options";
    }
    // The bounds themselves are accepted (the lower one unless exclusive).
    SmoothOptions o;
    EXPECT_EQ(set_option(o, row.key, number_text(row.max)), "") << row.key;
    if (!row.min_exclusive) {
      EXPECT_EQ(set_option(o, row.key, number_text(row.min)), "") << row.key;
    }
  }
}

TEST(OptionTable, FlagsChoicesAndListsRefuseWhatTheyDoNotName) {
  SmoothOptions o;
  EXPECT_EQ(set_option(o, "guard", "maybe"), "guard: 'maybe' is not on or off");
  EXPECT_EQ(set_option(o, "method", "simplex"),
            "method: unknown 'simplex' (sso, getme, smart-laplace, laplace)");
  EXPECT_EQ(set_option(o, "pins", "3,x"), "pins: 'x' is not a node id (0-based, comma-separated)");
  EXPECT_EQ(set_option(o, "pins", "-1"), "pins: '-1' is not a node id (0-based, comma-separated)");
  EXPECT_EQ(set_option(o, "relax-rho", "0.03,2"), "relax-rho: 2 is outside (0, 1]");
  EXPECT_EQ(set_option(o, "cycles", "-3"), "cycles: -3 is outside [0, 100000]");
  EXPECT_EQ(set_option(o, "feature-angle", "200"), "feature-angle: 200 is outside [0, 180]");
  EXPECT_EQ(validate(o), "");
}

// Each numeric field, set past its bounds or to NaN behind the table's back (as code writing the
// struct can), is caught by validate() with the row's message.
TEST(OptionTable, ValidateCatchesEveryNumericField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::pair<std::string, std::function<void(SmoothOptions&)>>> bad{
      {"cycles", [](SmoothOptions& o) { o.stop.cycles = -3; }},
      {"tol", [&](SmoothOptions& o) { o.stop.tol = nan; }},
      {"tol", [](SmoothOptions& o) { o.stop.tol = -1e-5; }},
      {"stretch", [&](SmoothOptions& o) { o.sso.stretch = inf; }},
      {"stretch", [](SmoothOptions& o) { o.sso.stretch = -1; }},
      {"eta", [&](SmoothOptions& o) { o.sso.eta = -inf; }},
      {"gain-floor", [](SmoothOptions& o) { o.sso.gain_floor = 0; }},
      {"guard-partial-rounds", [](SmoothOptions& o) { o.guard.partial_rounds = -1; }},
      {"corner-angle", [](SmoothOptions& o) { o.boundary.corner_angle_deg = 181; }},
      {"feature-angle", [&](SmoothOptions& o) { o.surface.feature_angle_deg = nan; }},
      {"feature-min-quality", [](SmoothOptions& o) { o.surface.feature_min_quality = 1.5; }},
      {"feature-min-chain", [](SmoothOptions& o) { o.surface.feature_min_chain = 0; }},
      {"max-deviation", [](SmoothOptions& o) { o.surface.max_deviation = 11; }},
      {"finish-rounds", [](SmoothOptions& o) { o.passes.rounds = 0; }},
      {"relax-rho",
       [&](SmoothOptions& o) {
         o.passes.finish_pass.relax_rhos = {0.03, nan};
       }},
      {"method", [](SmoothOptions& o) { o.method = SmoothMethod(99); }},
  };
  std::set<std::string> covered;
  for (const auto& [key, spoil] : bad) {
    SmoothOptions o;
    spoil(o);
    const std::string error = validate(o);
    EXPECT_EQ(error.rfind(key + ": ", 0), 0u) << key << ": " << error;
    covered.insert(key);
  }
  for (const OptionInfo& row : option_table())
    if (numeric(row)) {
      EXPECT_EQ(covered.count(row.key), 1u) << row.key << " has no case here";
    }
}

TEST(SmootherOptions, ConstructorAndSetOptionsRefuseInvalidOptions) {
  const Mesh mesh = testing::grid_mesh(
      {6, 5, testing::GridCells::MixedRandom, 0.3, 1, testing::GridLayout::UnitSquare, 1.0});
  SmoothOptions bad;
  bad.stop.cycles = -3;
  try {
    Smoother s(mesh, bad);
    ADD_FAILURE() << "cycles -3 accepted";
  } catch (const MeshError& e) {
    EXPECT_EQ(std::string(e.what()), "cycles: -3 is outside [0, 100000]");
  }
  Smoother s(mesh);
  EXPECT_THROW(s.set_options(bad), MeshError);
  EXPECT_EQ(s.options().stop.cycles, 50);  // refused: the options stay as they were
  SmoothOptions good;
  good.stop.cycles = 3;
  s.set_options(good);
  EXPECT_EQ(s.options().stop.cycles, 3);
}

/// A value of `row` other than its value in `o`, within its bounds.
std::string other_value(const OptionInfo& row, const SmoothOptions& o) {
  const std::string now = option_value(o, row.key);
  switch (row.type) {
    case OptionType::Flag:
      return now == "on" ? "off" : "on";
    case OptionType::Choice:
      for (const std::string& c : row.choices)
        if (c != now) return c;
      break;
    case OptionType::NodeList:
      return "5";
    case OptionType::Int:
    case OptionType::Real:
    case OptionType::RealList:
      return number_text(row.max);
  }
  return now;
}

// set_options() rebuilds the constraints (the device is sent the movable flags again) after a
// change of a row marked rebuilds_constraints, and only then; afterwards the constraints are
// those of a Smoother made with the new options.
TEST(SmootherOptions, SetOptionsRebuildsConstraintsExactlyWhenNeeded) {
  const Mesh mesh = testing::grid_mesh(
      {8, 7, testing::GridCells::Quads, 0.3, 1, testing::GridLayout::UnitSquare, 1.0});
  SmoothOptions base;
  base.device = CycleDevice::Auto;  // cuda would look for a real device in the constructor
  base.keep_history = false;
  int rebuilding_rows = 0;
  for (const OptionInfo& row : option_table()) {
    testing::BackendCalls calls;
    Smoother s(mesh, base);
    s.use_backend(std::make_unique<testing::CpuCycleBackend>(&calls));
    s.step();
    ASSERT_TRUE(s.device_status().last_on_device);
    const std::vector<uint8_t> movable_before = s.movable();
    const int uploads_before = calls.movable_uploads;

    SmoothOptions changed = base;
    ASSERT_EQ(set_option(changed, row.key, other_value(row, base)), "") << row.key;
    s.set_options(changed);
    SmoothOptions fresh_options = changed;
    fresh_options.device = CycleDevice::Cpu;
    EXPECT_EQ(s.movable(), Smoother(mesh, fresh_options).movable()) << row.key;
    s.step();
    if (s.device_status().last_on_device) {
      EXPECT_EQ(calls.movable_uploads > uploads_before, row.rebuilds_constraints) << row.key;
    } else {
      // The change moved the cycles to the CPU (boundary slide, guard off, a baseline method):
      // a rebuild shows in the flags themselves.
      if (row.rebuilds_constraints) {
        EXPECT_NE(s.movable(), movable_before) << row.key;
      }
    }
    rebuilding_rows += row.rebuilds_constraints;
  }
  EXPECT_GE(rebuilding_rows, 5);  // variant, boundary, corner-angle, pins, feature-angle
}

// Feature detection on a jittered sphere with slivers (a sphere has no feature line): judging every
// edge with every element's own normal, the slivers' noisy normals make spurious feature edges at
// 30 degrees; the defaults (normals trusted from radius ratio 0.1, chains of 3 edges) find none,
// and the nodes those edges fixed move again.
TEST(FeatureMinQuality, RemovesTheSpuriousFeatureEdgesOfSlivers) {
  NoisySphereOptions so;
  so.subdivisions = 3;
  so.jitter = 0.6;
  so.quality_floor = 1e-4;
  Mesh sphere = generate_noisy_sphere(so).mesh;
  build_topology(sphere);
  double mean = 0, min = 0;
  mean_min_quality(sphere, Metric::RadiusRatio, &mean, &min);
  ASSERT_LT(min, 0.01);  // slivers

  FeatureOptions every_edge;
  every_edge.min_quality = 0;
  every_edge.min_chain_edges = 1;
  EXPECT_GE(FeatureLines(sphere, every_edge).edges().size() / 2, 10u);
  EXPECT_EQ(FeatureLines(sphere, FeatureOptions{}).edges().size(), 0u);

  // Through the option table and the Smoother: every node of the closed sphere moves.
  SmoothOptions o;
  ASSERT_EQ(set_option(o, "feature-min-quality", "0"), "");
  ASSERT_EQ(set_option(o, "feature-min-chain", "1"), "");
  Smoother s(sphere, o);
  const auto moving = [](const Smoother& t) {
    return size_t(std::count(t.movable().begin(), t.movable().end(), 1));
  };
  EXPECT_LT(moving(s), sphere.num_nodes());
  ASSERT_EQ(set_option(o, "feature-min-quality", "0.1"), "");
  ASSERT_EQ(set_option(o, "feature-min-chain", "3"), "");
  s.set_options(o);
  EXPECT_EQ(moving(s), sphere.num_nodes());
}

}  // namespace
}  // namespace meshsmooth
