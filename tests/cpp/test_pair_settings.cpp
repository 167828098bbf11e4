// Tests of harmonav::nav pair settings: the sampling time and reference speed a pair was designed for.
#include <gtest/gtest.h>

#include <cmath>

#include "harmonav/error.hpp"
#include "harmonav/nav/defaults.hpp"
#include "harmonav/nav/navigator.hpp"
#include "harmonav/nav/pair_settings.hpp"

using namespace harmonav;
using namespace harmonav::nav;

namespace {
control::ControllerPair pair_with(const std::string& metadata) {
  control::ControllerPair p = default_controller_pair();
  p.metadata = metadata;
  return p;
}

std::string field_of(const std::string& metadata) {
  try {
    settings_from_metadata(metadata);
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "no error";
}
}  // namespace

TEST(PairSettings, ReadsBothFieldsAndLeavesTheRestAlone) {
  const PairSettings s = settings_from_metadata(R"({"sampling_time": 0.25, "reference_speed": 0.3, "seed": 4})");
  ASSERT_TRUE(s.sampling_time && s.reference_speed);
  EXPECT_DOUBLE_EQ(*s.sampling_time, 0.25);
  EXPECT_DOUBLE_EQ(*s.reference_speed, 0.3);
  EXPECT_FALSE(s.empty());
  EXPECT_TRUE(settings_from_metadata("{}").empty());
  EXPECT_TRUE(settings_from_metadata(R"({"sampling_time": null})").empty());
  const PairSettings only_dt = settings_from_metadata(R"({"sampling_time": 1})");
  EXPECT_TRUE(only_dt.sampling_time && !only_dt.reference_speed);
}

TEST(PairSettings, NamesTheBadField) {
  EXPECT_EQ(field_of(R"({"sampling_time": "fast"})"), "metadata.sampling_time");
  EXPECT_EQ(field_of(R"({"sampling_time": 0})"), "metadata.sampling_time");
  EXPECT_EQ(field_of(R"({"reference_speed": -0.4})"), "metadata.reference_speed");
  EXPECT_EQ(field_of("[1, 2]"), "metadata");
  EXPECT_EQ(field_of("{not json"), "metadata");
}

TEST(PairSettings, ApplySetsDtAndSpeedAndStopsGuessingTheSpeed) {
  NavConfig c;
  NavParams& p = c.loop;
  const double dt0 = p.dt;
  const PairSettings none = apply_pair_settings(pair_with("{}"), c);
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(p.dt, dt0);
  EXPECT_TRUE(p.auto_speed);

  apply_pair_settings(pair_with(R"({"sampling_time": 0.2})"), c);
  EXPECT_DOUBLE_EQ(p.dt, 0.2);
  EXPECT_TRUE(p.auto_speed);  // the speed is not stated: still taken from the input range

  apply_pair_settings(pair_with(R"({"sampling_time": 0.05, "reference_speed": 0.25, "first_step_rate": true})"), c);
  EXPECT_DOUBLE_EQ(p.dt, 0.05);
  EXPECT_DOUBLE_EQ(p.speed, 0.25);
  EXPECT_FALSE(p.auto_speed);
  EXPECT_TRUE(c.track.first_step_rate);  // the track stage's setting
}

TEST(PairSettings, FallsBackToTheXControllersMetadata) {
  control::ControllerPair p = pair_with(R"({"reference_speed": 0.3})");
  p.x.set_metadata(R"({"sampling_time": 0.5, "reference_speed": 0.9})");
  const PairSettings s = pair_settings(p);
  ASSERT_TRUE(s.sampling_time && s.reference_speed);
  EXPECT_DOUBLE_EQ(*s.sampling_time, 0.5);    // the pair says nothing: the x controller's
  EXPECT_DOUBLE_EQ(*s.reference_speed, 0.3);  // the pair's own wins
}

TEST(PairSettings, TheNavigatorRunsAtThePairsSettings) {
  World w;
  w.start = {0.0, 0.0, 1.5707963267948966};
  w.goal = {0.0, 2.5};
  const control::ControllerPair pair = pair_with(R"({"sampling_time": 0.2, "reference_speed": 0.3})");
  NavConfig cfg = default_config(0.3);
  apply_pair_settings(pair, cfg);
  const NavResult r = Navigator(w, pair, default_camera(), cfg).run();
  ASSERT_EQ(r.outcome, Outcome::reached_goal) << r.message;
  EXPECT_DOUBLE_EQ(r.reference_speed, 0.3);
  ASSERT_GE(r.steps.size(), 2u);
  for (std::size_t i = 1; i < r.steps.size(); ++i) EXPECT_NEAR(r.steps[i].t - r.steps[i - 1].t, 0.2, 1e-9);
}
