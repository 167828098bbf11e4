// The one JSON reading layer (harmonav/json.hpp) and the readers built on it.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "harmonav/control/adaptive_controller.hpp"
#include "harmonav/control/controller_io.hpp"
#include "harmonav/error.hpp"
#include "harmonav/fuzzy/membership.hpp"
#include "harmonav/json.hpp"
#include "harmonav/names.hpp"
#include "harmonav/nav/navigator.hpp"
#include "harmonav/nav/plan.hpp"
#include "harmonav/nav/robot_platform.hpp"
#include "harmonav/nav/track.hpp"
#include "harmonav/nav/world.hpp"
#include "harmonav/optim/test_functions.hpp"
#include "harmonav/vision/camera.hpp"
#include "harmonav/vision/pipeline.hpp"

using namespace harmonav;

namespace {

std::string golden() {
  std::ifstream in(std::string(HARMONAV_TEST_DATA) + "/golden_controller.json");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string deep(int levels, const std::string& open = "[", const std::string& close = "]") {
  std::string s;
  for (int i = 0; i < levels; ++i) s += open;
  for (int i = 0; i < levels; ++i) s += close;
  return s;
}

//! Runs fn and returns the ConfigError it throws (fails the test if none).
template <class Fn>
ConfigError error_of(Fn&& fn) {
  try {
    fn();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError";
  return ConfigError("", "");
}

std::string with_metadata(const std::string& file, const std::string& metadata) {
  json::Value j = json::parse(file);
  j["metadata"] = "@@META@@";
  std::string text = j.dump();
  const auto at = text.find("\"@@META@@\"");
  EXPECT_NE(at, std::string::npos);
  return text.replace(at, 10, metadata);
}

}  // namespace

TEST(Json, DepthIsLimitedBeforeAnythingRecursive) {
  EXPECT_NO_THROW(json::parse(deep(json::kMaxJsonDepth)));
  const auto e = error_of([] { json::parse(deep(json::kMaxJsonDepth + 1), "f.json"); });
  EXPECT_EQ(e.source(), "f.json");
  EXPECT_NE(std::string(e.what()).find("nested deeper than 64 levels"), std::string::npos) << e.what();
  // 100000 levels: refused at once, the message stays short
  const auto big = error_of([] { json::parse(deep(100000, "{\"a\":", "}")); });
  EXPECT_LT(std::string(big.what()).size(), 200u);
}

TEST(Json, DeepMetadataInAControllerIsRefusedNotCrashed) {
  const auto e =
      error_of([&] { control::controller_from_json(with_metadata(golden(), deep(100000, "{\"a\":", "}"))); });
  EXPECT_NE(std::string(e.what()).find("nested deeper"), std::string::npos) << e.what();
  EXPECT_LT(std::string(e.what()).size(), 300u);
}

TEST(Json, DuplicateKeysAreRefusedWithTheirPath) {
  const auto top = error_of([] { json::parse(R"({"a": 1, "a": 2})"); });
  EXPECT_NE(std::string(top.what()).find("duplicate key \"a\""), std::string::npos) << top.what();
  const auto nested = error_of([] { json::parse(R"({"obstacles": [{"x": 1}, {"y": 1, "y": 2}]})"); });
  EXPECT_NE(std::string(nested.what()).find("in obstacles[1]"), std::string::npos) << nested.what();
  // in a controller file: the last value does not silently win
  std::string text = golden();
  text.insert(text.find('{') + 1, "\"name\": \"first\",");
  EXPECT_THROW(control::controller_from_json(text), ConfigError);
}

TEST(Json, IntegersAreRangeCheckedNotWrapped) {
  const json::Value big = json::parse("4294967297");
  const auto e = error_of([&] { json::as_integer(big, 1, 10, "version"); });
  EXPECT_EQ(e.field(), "version");
  EXPECT_NE(std::string(e.what()).find("4294967297"), std::string::npos) << e.what();
  EXPECT_THROW(json::as_integer(json::parse("18446744073709551615"), 0, 100, "n"), ConfigError);
  EXPECT_THROW(json::as_integer(json::parse("1e300"), 0, 100, "n"), ConfigError);
  EXPECT_THROW(json::as_integer(json::parse("-9223372036854775808"), 0, 100, "n"), ConfigError);
  EXPECT_THROW(json::as_integer(json::parse("2.5"), 0, 100, "n"), ConfigError);
  EXPECT_EQ(json::as_integer(json::parse("3.0"), 0, 100, "n"), 3);  // integral floats, as JSON Schema
  EXPECT_EQ(json::as_integer(json::parse("-7"), -10, 100, "n"), -7);

  std::string text = golden();
  const auto at = text.find("\"version\": 1");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 12, "\"version\": 4294967297");
  const auto v = error_of([&] { control::controller_from_json(text, "c.json"); });
  EXPECT_EQ(v.field(), "version");
  EXPECT_EQ(v.source(), "c.json");
}

TEST(Json, MessagesNameFileFieldAndAShortValue) {
  const std::string huge(100000, 'x');
  const auto e = error_of([&] {
    vision::camera_from_json(R"({"format": "harmonav.camera", "version": 1, "model": ")" + huge + "\"}", "cam.json");
  });
  EXPECT_EQ(e.source(), "cam.json");
  EXPECT_EQ(e.field(), "model");
  EXPECT_LT(std::string(e.what()).size(), 200u);
  const auto arr = error_of([] { json::as_number(json::parse("[1, 2, 3]"), "gain"); });
  EXPECT_NE(std::string(arr.what()).find("an array of 3 values"), std::string::npos) << arr.what();
  // an unterminated huge string: the parser's message is cut
  const auto torn = error_of([&] { json::parse("{\"a\": \"" + huge, "t.json"); });
  EXPECT_LT(std::string(torn.what()).size(), 300u);
}

TEST(Json, UnknownKeysAreRefusedNamingTheKnownOnes) {
  const auto w = error_of([] {
    nav::world_from_json(R"({"format": "harmonav.world", "version": 1, "start": [0, 0], "goal": [1, 1], "gaol": 1})");
  });
  EXPECT_EQ(w.field(), "gaol");
  EXPECT_NE(std::string(w.what()).find("expected one of"), std::string::npos);
}

TEST(Json, EveryReaderRequiresItsHeader) {
  // without a header a file is a BARN scene, which has only its own keys
  EXPECT_NO_THROW(nav::world_from_json(R"({"start": [0, 0, 1.57], "goal": [1, 1], "obstacles": [[3, 3, 0.1]]})"));
  const auto w = error_of([] { nav::world_from_json(R"({"start": [0, 0], "goal": [1, 1], "walls": []})", "w.json"); });
  EXPECT_EQ(w.field(), "walls");
  EXPECT_NE(std::string(w.what()).find("\"format\": \"harmonav.world\""), std::string::npos) << w.what();
  const auto v =
      error_of([] { nav::world_from_json(R"({"format": "harmonav.world", "start": [0, 0], "goal": [1, 1]})"); });
  EXPECT_EQ(v.field(), "version");
  const auto c = error_of([] { vision::camera_from_json(R"({"model": "pinhole"})"); });
  EXPECT_EQ(c.field(), "format");
  const auto r = error_of([] { nav::robot_setup_from_json(R"({"format": "harmonav.robot"})"); });
  EXPECT_EQ(r.field(), "version");
}

TEST(Json, CameraWidthDoesNotWrap) {
  const auto e = error_of([] {
    vision::camera_from_json(R"({"format": "harmonav.camera", "version": 1, "model": "floor_angles", "height": 0.5,
      "blind_distance": 0.4, "view_depth": 2.6, "lateral_reach": 0.45, "width": 4294967616, "height_px": 240})");
  });
  EXPECT_EQ(e.field(), "width");
}

TEST(Json, WorldReferencePathLengthMustBePositive) {
  const auto e = error_of([] {
    nav::world_from_json(
        R"({"format": "harmonav.world", "version": 1, "start": [0, 0], "goal": [1, 1], "reference_path_length": -3})");
  });
  EXPECT_EQ(e.field(), "reference_path_length");
}

TEST(Json, MetadataIsCheckedWhenSet) {
  auto c = control::controller_from_json(golden());
  EXPECT_THROW(c.set_metadata("{bad"), ConfigError);
  EXPECT_THROW(c.set_metadata("[1, 2]"), ConfigError);
  EXPECT_THROW(c.set_metadata(R"({"a": 1, "a": 2})"), ConfigError);
  c.set_metadata(R"({"b": 1,  "a": [2]})");
  EXPECT_EQ(c.metadata(), R"({"a":[2],"b":1})");
}

TEST(Json, AdaptedThetaIsSavedLoadedAndCompared) {
  auto c = control::controller_from_json(golden());
  const auto fresh = c;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(c.order()), r = Eigen::VectorXd::Ones(c.order() + 1);
  for (int k = 0; k < 5; ++k) c.step(q, r, 0.1);
  ASSERT_NE(c.theta(), fresh.theta());
  EXPECT_FALSE(c == fresh);  // == sees the adapted theta
  const auto back = control::controller_from_json(control::controller_to_json(c));
  EXPECT_EQ(back.theta(), c.theta());
  EXPECT_EQ(back.fuzzy().singletons(), fresh.fuzzy().singletons());
  EXPECT_TRUE(back == c);
  // a controller that never adapted writes no "theta"
  EXPECT_EQ(control::controller_to_json(fresh).find("\"theta\""), std::string::npos);
}

// ------------------------------------------------------------------ enumeration names (names.hpp)

namespace {
enum class Colour { red, green, blue };
constexpr harmonav::NameTable<Colour, 3> colour_names{
    {{{Colour::red, "red"}, {Colour::green, "green"}, {Colour::blue, "blue"}}}};
}  // namespace

TEST(Names, NameAndParseAreInverse) {
  for (Colour c : {Colour::red, Colour::green, Colour::blue})
    EXPECT_EQ(colour_names.parse(colour_names.name(c), "colour", "colour"), c);
  EXPECT_EQ(colour_names.name(static_cast<Colour>(7)), "?");
}

TEST(Names, AnUnknownNameIsRefusedWithTheFieldAndEveryName) {
  try {
    colour_names.parse("mauve", "style.colour", "colour");
    FAIL() << "accepted";
  } catch (const harmonav::ConfigError& e) {
    EXPECT_EQ(e.field(), "style.colour");
    EXPECT_EQ(e.message(), "unknown colour 'mauve' (expected red, green or blue)");
  }
  // case matters, and a prefix is no name
  EXPECT_THROW(colour_names.parse("Red", "c", "colour"), harmonav::ConfigError);
  EXPECT_THROW(colour_names.parse("re", "c", "colour"), harmonav::ConfigError);
  EXPECT_THROW(colour_names.parse("", "c", "colour"), harmonav::ConfigError);
}

TEST(Names, ALongNameIsCutOnACharacterBoundary) {
  std::string name(39, 'a');
  name += "\xC3\xA9\xC3\xA9";  // two-byte characters across the 40-byte cut
  name += std::string(1000, 'b');
  try {
    colour_names.parse(name, "c", "colour");
    FAIL() << "accepted";
  } catch (const harmonav::ConfigError& e) {
    const std::string m = e.message();
    EXPECT_LT(m.size(), 120u) << m;
    EXPECT_NE(m.find(std::string(39, 'a') + "..."), std::string::npos) << m;  // the split character left out
  }
}

TEST(Names, EveryLibraryEnumerationRoundTrips) {
  using namespace harmonav;
  for (auto f : {optim::TestFunction::sphere, optim::TestFunction::ackley})
    EXPECT_EQ(optim::test_function_from_string(optim::to_string(f)), f);
  EXPECT_EQ(vision::threshold_method_from_string("adaptive_gaussian"), vision::ThresholdMethod::adaptive_gaussian);
  EXPECT_EQ(vision::to_string(vision::PipelineStatus::bad_channels), "bad_channels");
  EXPECT_EQ(control::adaptation_mode_from_string(control::to_string(control::AdaptationMode::continuous)),
            control::AdaptationMode::continuous);
  EXPECT_THROW(fuzzy::mf_type_from_string("trapezoid"), ConfigError);
}

TEST(Names, TheNavigationEnumerationsRoundTripAndNameTheirField) {
  using namespace harmonav;
  using namespace harmonav::nav;
  for (Feedback f : {Feedback::odometry, Feedback::true_pose}) EXPECT_EQ(feedback_from_string(to_string(f)), f);
  for (PlannerKind k : {PlannerKind::image, PlannerKind::floor_map})
    EXPECT_EQ(planner_kind_from_string(to_string(k)), k);
  for (TurnMode m : {TurnMode::settle, TurnMode::held}) EXPECT_EQ(turn_mode_from_string(to_string(m)), m);
  std::vector<std::string> outcomes;
  for (Outcome o : {Outcome::reached_goal, Outcome::collision, Outcome::no_path, Outcome::timeout, Outcome::error,
                    Outcome::stopped})
    outcomes.push_back(to_string(o));
  EXPECT_EQ(outcomes,
            (std::vector<std::string>{"reached_goal", "collision", "no_path", "timeout", "error", "stopped"}));
  EXPECT_EQ(to_string(static_cast<Outcome>(42)), "?");
  const auto refused = [](auto parse, const char* name) {
    try {
      parse(name);
    } catch (const ConfigError& e) {
      return e.field() + ": " + e.message();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused(feedback_from_string, "gps"), "feedback: unknown feedback 'gps' (expected odometry or true_pose)");
  EXPECT_EQ(refused(planner_kind_from_string, "rrt"), "planner: unknown planner 'rrt' (expected image or floor_map)");
  EXPECT_EQ(refused(turn_mode_from_string, "spin"), "turns: unknown turn mode 'spin' (expected settle or held)");
}

TEST(Names, TheWorldAndRobotEnumerationsRoundTripAndNameTheirField) {
  using namespace harmonav;
  using namespace harmonav::nav;
  for (Shape s : {Shape::cylinder, Shape::box}) EXPECT_EQ(shape_from_string(to_string(s)), s);
  for (MotionKind k : {MotionKind::none, MotionKind::line, MotionKind::circle})
    EXPECT_EQ(motion_kind_from_string(to_string(k)), k);
  for (BaseResetPolicy p : {BaseResetPolicy::stop, BaseResetPolicy::reinit})
    EXPECT_EQ(base_reset_policy_from_string(to_string(p)), p);
  EXPECT_EQ(to_string(Shape::box), "box");
  EXPECT_EQ(to_string(MotionKind::circle), "circle");
  EXPECT_EQ(to_string(BaseResetPolicy::reinit), "reinit");
  const auto refused = [](auto parse) {
    try {
      parse();
    } catch (const ConfigError& e) {
      return e.field() + ": " + e.message();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused([] { shape_from_string("cone"); }), "shape: unknown shape 'cone' (expected cylinder or box)");
  EXPECT_EQ(refused([] { motion_kind_from_string("zigzag"); }),
            "kind: unknown motion kind 'zigzag' (expected none, line or circle)");
  EXPECT_EQ(refused([] { base_reset_policy_from_string("ignore", "--on-base-reset"); }),
            "--on-base-reset: unknown base reset policy 'ignore' (expected stop or reinit)");
  // in a world file: the same message, the field's path and the file
  const std::string h = R"({"format": "harmonav.world", "version": 1, "start": [0, 0], "goal": [1, 1], )";
  const auto shape = error_of([&] {
    world_from_json(h + R"("obstacles": [{"position": [1, 2], "radius": 0.1}, {"shape": "cone", "position": [0, 2]}]})",
                    "w.json");
  });
  EXPECT_EQ(shape.field(), "obstacles[1].shape");
  EXPECT_EQ(shape.source(), "w.json");
  EXPECT_EQ(shape.message(), "unknown shape 'cone' (expected cylinder or box)");
  const auto kind = error_of([&] {
    world_from_json(h + R"("obstacles": [{"position": [1, 2], "radius": 0.1, "motion": {"kind": "zigzag"}}]})");
  });
  EXPECT_EQ(kind.field(), "obstacles[0].motion.kind");
  EXPECT_EQ(kind.message(), "unknown motion kind 'zigzag' (expected none, line or circle)");
  // and a world file names them as they are read
  World w;
  Obstacle box;
  box.shape = Shape::box;
  box.motion.kind = MotionKind::circle;
  box.motion.centre = {1.0, 1.0};
  box.motion.speed = 0.2;
  w.obstacles = {box, Obstacle{}};
  const World back = world_from_json(world_to_json(w));
  ASSERT_EQ(back.obstacles.size(), 2u);
  EXPECT_EQ(back.obstacles[0].shape, Shape::box);
  EXPECT_EQ(back.obstacles[0].motion.kind, MotionKind::circle);
  EXPECT_EQ(back.obstacles[1].shape, Shape::cylinder);
  EXPECT_EQ(back.obstacles[1].motion.kind, MotionKind::none);
}
