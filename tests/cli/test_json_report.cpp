// The smooth report's JSON (app/cli/json_report.h): the options block has one typed member per
// option-table row holding exactly the option's value, and the report carries the run as the
// Smoother reported it.
#include <gtest/gtest.h>

#include <string>

#include "app/cli/json_report.h"
#include "core/smoother/option_table.h"
#include "core/smoother/smoother.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth {
namespace {

// Each member, written back as text through its row, gives the option's value again: the block
// says exactly what the options were.
void expect_options_block(const nlohmann::json& j, const SmoothOptions& o) {
  ASSERT_EQ(j.size(), option_table().size());
  for (const OptionInfo& row : option_table()) {
    ASSERT_TRUE(j.contains(row.key)) << row.key;
    const nlohmann::json& v = j[row.key];
    std::string text;
    switch (row.type) {
      case OptionType::Flag:
        ASSERT_TRUE(v.is_boolean()) << row.key;
        text = v.get<bool>() ? "on" : "off";
        break;
      case OptionType::Int:
        ASSERT_TRUE(v.is_number_integer()) << row.key;
        text = std::to_string(v.get<long long>());
        break;
      case OptionType::Real:
        ASSERT_TRUE(v.is_number_float()) << row.key;
        text = v.dump();
        break;
      case OptionType::Choice:
        ASSERT_TRUE(v.is_string()) << row.key;
        text = v.get<std::string>();
        break;
      case OptionType::NodeList:
      case OptionType::RealList:
        ASSERT_TRUE(v.is_array()) << row.key;
        for (const nlohmann::json& item : v) text += (text.empty() ? "" : ",") + item.dump();
        break;
    }
    SmoothOptions back;
    ASSERT_EQ(set_option(back, row.key, text), "") << row.key << " " << text;
    EXPECT_EQ(option_value(back, row.key), option_value(o, row.key)) << row.key;
  }
}

TEST(JsonReport, OptionsBlockHasEveryRowTyped) {
  const SmoothOptions defaults;
  expect_options_block(cli::options_to_json(defaults), defaults);
  const nlohmann::json j = cli::options_to_json(defaults);
  EXPECT_EQ(j["cycles"], 50);
  EXPECT_EQ(j["guard"], true);
  EXPECT_EQ(j["feature-angle"], 45.0);
  EXPECT_EQ(j["relax-rho"], nlohmann::json::array({0.03, 0.01}));
  EXPECT_EQ(j["pins"], nlohmann::json::array());
  EXPECT_EQ(j["method"], "sso");

  SmoothOptions o;
  o.boundary.pins = {3, 7};
  o.passes.finish_pass.relax_rhos.clear();
  o.sso.stretch = 1.3;
  o.surface.project = false;
  expect_options_block(cli::options_to_json(o), o);
  EXPECT_EQ(cli::options_to_json(o)["pins"], nlohmann::json::array({3, 7}));
  EXPECT_EQ(cli::options_to_json(o)["relax-rho"], nlohmann::json::array());
}

TEST(JsonReport, SmoothReportCarriesTheRun) {
  const Mesh mesh = testing::grid_mesh(
      {8, 7, testing::GridCells::MixedRandom, 0.3, 2, testing::GridLayout::UnitSquare, 1.0});
  SmoothOptions o;
  o.stop.cycles = 4;
  o.keep_history = false;
  Smoother s(mesh, o);
  const RunReport run = s.run();

  cli::SmoothReport r;
  r.input = "in.obj";
  r.output = "out.obj";
  r.effective = effective_options(o);
  r.before_both = cli::both_metrics_json(mesh);
  r.after_both = cli::both_metrics_json(s.mesh());
  r.run = &run;
  r.device_kind = "cpu";
  r.worst = s.explain_worst(3);
  const nlohmann::json j = cli::smooth_report_json(r);

  EXPECT_EQ(j["input"], "in.obj");
  EXPECT_EQ(j["options"], cli::options_to_json(r.effective));
  EXPECT_EQ(j["options"]["stretch"], 2.0);  // as it acted: 0 = auto is 2 for the default variant
  ASSERT_EQ(j["cycles"].size(), run.cycles.size());
  for (size_t c = 0; c < run.cycles.size(); ++c) {
    EXPECT_EQ(j["cycles"][c]["cycle"], run.cycles[c].cycle);
    EXPECT_EQ(j["cycles"][c]["mean"], run.cycles[c].mean_quality);
    EXPECT_EQ(j["cycles"][c]["invalid"], run.cycles[c].invalid);
  }
  EXPECT_EQ(j["run"]["cycles_run"], run.cycles.size());
  EXPECT_EQ(j["run"]["stop_reason"], run.stop_reason);
  EXPECT_EQ(j["finish"]["ran"], run.finished);
  EXPECT_EQ(j["finish"]["min_after"], run.finish.min_after);
  EXPECT_EQ(j["polish"]["ran"], run.polished);
  EXPECT_EQ(j["polish"]["mean_after"], run.polish.mean_after);
  EXPECT_EQ(j["device"], nlohmann::json({{"kind", "cpu"}}));  // no status without a device
  EXPECT_EQ(j["after_both_metrics"]["radius-ratio"]["min"], r.after_both["radius-ratio"]["min"]);
  ASSERT_EQ(j["worst"].size(), r.worst.size());
  for (size_t k = 0; k < r.worst.size(); ++k) {
    EXPECT_EQ(j["worst"][k]["element"], r.worst[k].element);
    EXPECT_EQ(j["worst"][k]["verdict"], verdict_name(r.worst[k].verdict));
    EXPECT_EQ(j["worst"][k]["ceiling"].is_null(), r.worst[k].ceiling <= -2);
  }

  DeviceStatus d;
  d.backend = "test backend";
  d.cycles_on_device = 3;
  r.device_kind = "auto";
  r.device = &d;
  const nlohmann::json with_device = cli::smooth_report_json(r)["device"];
  EXPECT_EQ(with_device["kind"], "auto");
  EXPECT_EQ(with_device["name"], "test backend");
  EXPECT_EQ(with_device["cycles_on_device"], 3);
}

}  // namespace
}  // namespace meshsmooth
