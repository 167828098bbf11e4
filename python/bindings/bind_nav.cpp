// Bindings of harmonav::nav.
#include <pybind11/typing.h>

#include "harmonav/nav/defaults.hpp"
#include "harmonav/nav/floor_map.hpp"
#include "harmonav/nav/navigator.hpp"
#include "harmonav/nav/pair_settings.hpp"
#include "harmonav/nav/plan.hpp"
#include "harmonav/nav/render.hpp"
#include "harmonav/nav/robot_setup.hpp"
#include "harmonav/nav/world.hpp"
#include "interrupt.hpp"
#include "params.hpp"

namespace harmonav::python {

using namespace harmonav::nav;

namespace {

//! A copy of a one-channel float Mat as a matrix.
Eigen::MatrixXf float_matrix(const cv::Mat& l) {
  Eigen::MatrixXf out(l.rows, l.cols);
  for (int r = 0; r < l.rows; ++r)
    for (int c = 0; c < l.cols; ++c) out(r, c) = l.at<float>(r, c);
  return out;
}

py::dict steps_table(const std::vector<StepRecord>& steps) {
  const auto n = static_cast<py::ssize_t>(steps.size());
  auto column = [&](auto get) {
    py::array_t<double> a(n);
    auto* p = a.mutable_data();
    for (py::ssize_t i = 0; i < n; ++i) p[i] = get(steps[static_cast<std::size_t>(i)]);
    return a;
  };
  py::dict d;
  d["t"] = column([](const StepRecord& s) { return s.t; });
  d["look"] = column([](const StepRecord& s) { return s.look; });
  d["x"] = column([](const StepRecord& s) { return s.pose.x; });
  d["y"] = column([](const StepRecord& s) { return s.pose.y; });
  d["phi"] = column([](const StepRecord& s) { return s.pose.phi; });
  d["x_est"] = column([](const StepRecord& s) { return s.estimate.x; });
  d["y_est"] = column([](const StepRecord& s) { return s.estimate.y; });
  d["phi_est"] = column([](const StepRecord& s) { return s.estimate.phi; });
  d["r_x"] = column([](const StepRecord& s) { return s.r_x; });
  d["r_y"] = column([](const StepRecord& s) { return s.r_y; });
  d["u_x"] = column([](const StepRecord& s) { return s.u_x; });
  d["u_y"] = column([](const StepRecord& s) { return s.u_y; });
  d["speed"] = column([](const StepRecord& s) { return s.speed; });
  d["heading_error"] = column([](const StepRecord& s) { return s.heading_error; });
  d["v_left"] = column([](const StepRecord& s) { return s.v_left; });
  d["v_right"] = column([](const StepRecord& s) { return s.v_right; });
  d["action"] = column([](const StepRecord& s) { return static_cast<double>(s.action); });
  d["dp_left"] = column([](const StepRecord& s) { return s.dp_left; });
  d["dp_right"] = column([](const StepRecord& s) { return s.dp_right; });
  d["clearance"] = column([](const StepRecord& s) { return s.clearance; });
  d["tracking"] = column([](const StepRecord& s) { return s.tracking ? 1.0 : 0.0; });
  return d;
}

}  // namespace

void bind_nav(py::module_& m) {
  py::enum_<Shape>(m, "Shape").value("cylinder", Shape::cylinder).value("box", Shape::box);
  py::enum_<MotionKind>(m, "MotionKind")
      .value("none", MotionKind::none)
      .value("line", MotionKind::line)
      .value("circle", MotionKind::circle);
  ParamsBinder<Motion>(m, "Motion", "How an obstacle moves")
      .field("kind", &Motion::kind)
      .field("to", &Motion::to, "line: far end [m]")
      .field("centre", &Motion::centre, "circle: centre [m]")
      .field("speed", &Motion::speed, "[m/s]")
      .field("clockwise", &Motion::clockwise)
      .done();
  ParamsBinder<Obstacle>(m, "Obstacle", "A cylinder or a box standing on the floor")
      .field("shape", &Obstacle::shape)
      .field("position", &Obstacle::position, "[m]")
      .field("radius", &Obstacle::radius, "[m]")
      .field("size", &Obstacle::size, "box lengths [m]")
      .field("yaw", &Obstacle::yaw, "[rad]")
      .field("height", &Obstacle::height, "[m]")
      .field("colour", &Obstacle::colour, "(b, g, r)")
      .field("stripes", &Obstacle::stripes)
      .field("motion", &Obstacle::motion)
      .done()
      .def("position_at", &Obstacle::position_at, py::arg("t"), "The obstacle's centre at the time t [s] (its motion).")
      .def("distance", &Obstacle::distance, py::arg("point"), py::arg("t") = 0.0,
           "The distance [m] from the floor point (x, y) to the obstacle's outline at the time t [s] (< 0 inside).");
  ParamsBinder<FloorStyle>(m, "FloorStyle", "Floor texture")
      .field("colour", &FloorStyle::colour)
      .field("colour2", &FloorStyle::colour2)
      .field("tile", &FloorStyle::tile, "[m]")
      .field("grain", &FloorStyle::grain, "[m]")
      .field("noise", &FloorStyle::noise)
      .done();
  ParamsBinder<LightStyle>(m, "LightStyle", "The world's lighting, on top of the camera's own")
      .field("gain", &LightStyle::gain, "brightness factor")
      .field("variation", &LightStyle::variation, "relative amplitude of a slow brightness change")
      .field("period", &LightStyle::period, "[s]")
      .field("noise", &LightStyle::noise, "sensor noise [grey levels]")
      .done();
  py::class_<PassageCheck>(m, "PassageCheck", "Whether the footprint gets from the start to the goal")
      .def_readonly("passable", &PassageCheck::passable)
      .def_readonly("length", &PassageCheck::length, "of the shortest way [m]")
      .def_readonly("narrowest", &PassageCheck::narrowest, "least clearance beyond the radius along it [m]")
      .def("__repr__", [](const PassageCheck& c) {
        return repr_call("PassageCheck", {{"passable", c.passable ? "True" : "False"},
                                          {"length", pyrepr_double(c.length)},
                                          {"narrowest", pyrepr_double(c.narrowest)}});
      });
  ParamsBinder<World>(m, "World", "A world: floor, obstacles, start and goal")
      .field("name", &World::name)
      .field("start", &World::start)
      .field("goal", &World::goal, "[m]")
      .field("goal_tolerance", &World::goal_tolerance, "[m]")
      .field("obstacles", &World::obstacles)
      .field("floor", &World::floor)
      .field("sky", &World::sky)
      .field("light", &World::light)
      .field("reference_path_length", &World::reference_path_length, "[m] (NaN: unknown)")
      .done()
      .def("clearance", &World::clearance, py::arg("point"), py::arg("t") = 0.0,
           "The distance [m] from the floor point (x, y) to the nearest obstacle at the time t [s].")
      .def("nearest", &World::nearest, py::arg("point"), py::arg("t") = 0.0,
           "The index of the obstacle nearest the floor point (x, y) at the time t [s] (-1: none).")
      .def("bounds", &World::bounds)
      .def(
          "to_json", [](const World& w, int indent) { return world_to_json(w, indent); }, py::arg("indent") = 2,
          "The world file's text (format harmonav.world); indent: spaces (-1: one line).")
      .def(
          "save", [](const World& w, const std::string& path) { save_world(w, path); }, py::arg("path"),
          "Writes the world file to `path`.");
  m.def("world_from_json", &world_from_json, py::arg("text"), py::arg("source") = "",
        "A world from a world file's text (harmonav or BARN format); `source` names it in errors.");
  m.def("load_world", &load_world, py::arg("path"), "Reads the world file at `path` (harmonav or BARN format).");
  m.def("world_to_json", &world_to_json, py::arg("world"), py::arg("indent") = 2,
        "The world file's text of `world`; indent: spaces (-1: one line).");
  m.def(
      "check_passage",
      [](const World& w, double radius, double side_margin, double resolution) {
        const World copy = w;  // another thread may change the Python object while the search runs
        py::gil_scoped_release release;
        return check_passage(copy, radius, side_margin, resolution);
      },
      py::arg("world"), py::arg("radius"), py::arg("side_margin") = 0.03, py::arg("resolution") = 0.02,
      "Whether a footprint of `radius` [m] passes from `world`'s start to its goal with `side_margin` [m] a side:\n"
      "a grid search (cells of `resolution` [m]) over the footprint's centre, obstacles standing still only.\n"
      "Releases the GIL on a copy of the world: searches in threads run in parallel.");
  m.def("save_world", &save_world, py::arg("world"), py::arg("path"), "Writes `world` to the file `path`.");

  ParamsBinder<RenderParams>(m, "RenderParams", "The simulated camera")
      .field("noise_std", &RenderParams::noise_std)
      .field("light_gain", &RenderParams::light_gain)
      .field("light_variation", &RenderParams::light_variation)
      .field("light_period", &RenderParams::light_period, "[s]")
      .field("max_range", &RenderParams::max_range, "[m]")
      .field("ambient", &RenderParams::ambient)
      .field("seed", &RenderParams::seed)
      .done();
  py::class_<Renderer>(m, "Renderer",
                       "Renders the robot camera's view of a world. render() releases the GIL; a Renderer is safe\n"
                       "to share: concurrent calls take turns (it reuses per-pixel buffers, so a frame allocates\n"
                       "nothing), each getting the frame a private Renderer gives. One per thread renders in parallel.")
      .def(py::init<std::shared_ptr<const vision::CameraModel>, RenderParams>(), py::arg("camera"),
           py::arg_v("params", RenderParams{}, "RenderParams()"),
           "camera: the model rendered through; params: noise, lighting, range and seed (RenderParams).")
      .def(
          "render",
          [](Renderer& r, const World& w, const sim::Pose& pose, double t) {
            cv::Mat header;
            auto out = new_image(r.camera().height(), r.camera().width(), 3, header);
            bool ok;
            {
              py::gil_scoped_release release;
              ok = r.render(w, pose, t, header);
            }
            if (!ok) throw ConfigError("pose", "must be finite");
            return out;
          },
          py::arg("world"), py::arg("pose"), py::arg("t") = 0.0,
          "The BGR frame (H x W x 3 uint8) of `world` seen from the robot's `pose` at the time t [s].")
      .def_static("floor_colour", &Renderer::floor_colour, py::arg("style"), py::arg("x"), py::arg("y"),
                  "The colour of the floor of FloorStyle `style` at the floor point (x, y) [m].");

  ParamsBinder<FloorMapParams>(m, "FloorMapParams", "The floor map accumulated from frames, read along ground rays")
      .field("resolution", &FloorMapParams::resolution, "[m]")
      .field("margin", &FloorMapParams::margin, "first extent around the start and the goal [m]")
      .field("grow_step", &FloorMapParams::grow_step, "the map grows by at least this [m]")
      .field("max_range", &FloorMapParams::max_range, "floor seen farther is not used [m]")
      .field("occupied_range", &FloorMapParams::occupied_range, "obstacle feet farther are not mapped [m]")
      .field("sample_spacing", &FloorMapParams::sample_spacing, "ground samples along and between rays [m]")
      .field("obstacle_depth", &FloorMapParams::obstacle_depth, "floor behind a foot also occupied [m]")
      .field("hit", &FloorMapParams::hit)
      .field("miss", &FloorMapParams::miss)
      .field("clamp", &FloorMapParams::clamp)
      .field("patterned_foot_pixels", &FloorMapParams::patterned_foot_pixels,
             "on a floor found patterned, a ray's obstacle foot needs this many non-floor pixels in a row "
             "(elsewhere two)")
      .done();
  py::enum_<CellState>(m, "CellState")
      .value("unknown", CellState::unknown)
      .value("free", CellState::free)
      .value("occupied", CellState::occupied);
  py::class_<FloorMap>(m, "FloorMap", "Floor map from camera frames (the map-update stage); it grows as needed")
      .def(py::init<const Eigen::Vector4d&, std::shared_ptr<const vision::CameraModel>, FloorMapParams>(),
           py::arg("area"), py::arg("camera"), py::arg_v("params", FloorMapParams{}, "FloorMapParams()"),
           "area: (x_min, y_min, x_max, y_max) [m] the map covers at first; camera: the model the frames come\n"
           "through; params: resolution, range and the evidence of each frame (FloorMapParams).")
      .def(
          "integrate",
          [](FloorMap& fm, const py::array& binary, const sim::Pose& pose) {
            const cv::Mat in = image_view(binary, "binary", false);
            if (!fm.integrate(in, pose)) throw ConfigError("binary", "must match the camera's size; pose finite");
          },
          py::arg("binary"), py::arg("pose"),
          "Adds a binary image (the pipeline's, the camera's size) seen from the robot's `pose`.")
      .def("mark_footprint", &FloorMap::mark_footprint, py::arg("pose"), py::arg("radius"),
           "Marks the floor under a footprint of `radius` [m] at `pose` as traversed (free).")
      .def("ensure", &FloorMap::ensure, py::arg("area"),
           "Grows the map to cover `area` (min x, min y, max x, max y) [m].")
      .def_property_readonly("log_odds", [](const FloorMap& fm) { return float_matrix(fm.log_odds()); })
      .def_property_readonly("seen", [](const FloorMap& fm) { return to_array(fm.seen()); })
      .def_property_readonly("traversed", [](const FloorMap& fm) { return to_array(fm.traversed()); })
      .def_property_readonly("origin", &FloorMap::origin)
      .def_property_readonly("resolution", &FloorMap::resolution)
      .def_property_readonly("shape", [](const FloorMap& fm) { return py::make_tuple(fm.rows(), fm.cols()); })
      .def_property_readonly("rays", &FloorMap::rays, "ground rays across the field of view")
      .def(
          "obstacle_points", [](const FloorMap& fm) { return points(fm.obstacle_points()); },
          "the obstacle feet of the occupied cells (n x 2) [m]")
      .def("block", &FloorMap::block, py::arg("point"),
           "Marks the floor `point` (x, y) [m] as an obstacle for planning and the guard (not evidence).")
      .def_property_readonly("blind_radius", &FloorMap::blind_radius, "[m]")
      .def("state", &FloorMap::state, py::arg("point"), "The CellState of the floor `point` (x, y) [m].")
      .def("occupied", &FloorMap::occupied, py::arg("point"), "Whether the floor point (x, y) [m] is mapped occupied.")
      .def("known", &FloorMap::known, py::arg("point"), "Whether the floor `point` (x, y) [m] has been seen.")
      .def("clearance", &FloorMap::clearance, py::arg("point"),
           "The distance [m] from the floor `point` (x, y) to the nearest mapped obstacle foot.");
  ParamsBinder<GridPlannerParams>(m, "GridPlannerParams", "A* on the floor map: the costs of a path")
      .field("unknown_cost", &GridPlannerParams::unknown_cost, "extra cost per metre through cells never seen")
      .field("clearance_cost", &GridPlannerParams::clearance_cost)
      .field("preferred_clearance", &GridPlannerParams::preferred_clearance, "[m]")
      .field("partial_progress", &GridPlannerParams::partial_progress, "[m]")
      .done();
  py::class_<GridPlanner>(m, "GridPlanner", "A* on a floor map (8-connected, inflated obstacles)")
      .def(py::init<GridPlannerParams>(), py::arg_v("params", GridPlannerParams{}, "GridPlannerParams()"),
           "params: the costs of a path (GridPlannerParams).")
      .def_property_readonly("params", &GridPlanner::params, py::return_value_policy::copy)
      .def(
          "plan",
          [](GridPlanner& g, FloorMap& fm, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double inflation) {
            return points(g.plan(fm, a, b, inflation));
          },
          py::arg("map"), py::arg("start"), py::arg("goal"), py::arg("inflation"),
          "The path (n x 2) [m] from start to goal on the FloorMap `map`, kept `inflation` [m] off\n"
          "obstacles; empty without one.");

  py::enum_<PlannerKind>(m, "PlannerKind")
      .value("image", PlannerKind::image)
      .value("floor_map", PlannerKind::floor_map);
  py::enum_<FloorModel>(m, "FloorModel", "what reads a frame as free floor")
      .value("algorithm2", FloorModel::algorithm2, "the paper's Algorithm 2")
      .value("appearance", FloorModel::appearance, "the floor appearance model learned in front of the robot")
      .value("both", FloorModel::both, "free only where both read floor")
      .value("auto", FloorModel::automatic,
             "both, or the appearance model alone where Algorithm 2 splits the floor in front at the start");
  py::enum_<Feedback>(m, "Feedback").value("odometry", Feedback::odometry).value("true_pose", Feedback::true_pose);
  py::enum_<TurnMode>(m, "TurnMode", "how long a turn of Algorithm 3 lasts within a sampling step")
      .value("settle", TurnMode::settle, "turn until the heading is reached, then straight for the rest of the step")
      .value("held", TurnMode::held, "the wheel speeds held for the whole step (Algorithm 3 read literally)");
  py::enum_<Outcome>(m, "Outcome")
      .value("reached_goal", Outcome::reached_goal)
      .value("collision", Outcome::collision)
      .value("no_path", Outcome::no_path)
      .value("timeout", Outcome::timeout)
      .value("error", Outcome::error)
      .value("stopped", Outcome::stopped);
  ParamsBinder<NavParams>(m, "NavParams", "The navigation loop as a whole: clock, speed, end, footprint")
      .field("dt", &NavParams::dt, "control sampling time [s]")
      .field("substeps", &NavParams::substeps, "simulator: RK4 steps per sampling step")
      .field("odometry_interval", &NavParams::odometry_interval,
             "the wheels held in pieces of at most this, the odometry updated after each [s]")
      .field("pulse_interpolation", &NavParams::pulse_interpolation,
             "between encoder pulses, the commanded travel kept within the counted pulse interval")
      .field("speed", &NavParams::speed, "v_ref along the planned path [m/s]")
      .field("auto_speed", &NavParams::auto_speed, "slow v_ref to the controllers' r_m' range")
      .field("min_auto_speed", &NavParams::min_auto_speed, "[m/s]")
      .field("time_limit", &NavParams::time_limit, "[s]")
      .field("stall_time", &NavParams::stall_time,
             "no progress of stall_progress toward the goal for this long ends the run as a timeout [s]; 0: off")
      .field("stall_progress", &NavParams::stall_progress, "[m]")
      .field("robot_radius", &NavParams::robot_radius, "[m]")
      .field("feedback", &NavParams::feedback)
      .field("score_speed", &NavParams::score_speed, "[m/s]")
      .field("keep_map", &NavParams::keep_map, "return the floor map at the end of the run (NavResult.map)")
      .field("livelock_looks", &NavParams::livelock_looks,
             "this many looks in a row from one place block the way tried; the third time: safe stop (0: off)")
      .field("livelock_distance", &NavParams::livelock_distance, "[m]")
      .field("lift_livelock_marks", &NavParams::lift_livelock_marks,
             "unblock the cells livelocks blocked once they wall the goal off, and plan again")
      .done();
  ParamsBinder<LookParams>(m, "LookParams", "The look stage: stand, take a frame, read the floor")
      .field("floor_model", &LookParams::floor_model, "auto (default), algorithm2 (the paper's), appearance or both")
      .field("appearance", &LookParams::appearance, "the floor appearance model")
      .field(
          "patterned_below", &LookParams::patterned_below,
          "auto: patterned when Algorithm 2 reads less (and more than 1 minus it) of the clear floor in front as floor")
      .field("look_time", &LookParams::look_time, "time spent standing per look [s]")
      .field("spin_speed", &LookParams::spin_speed, "wheel speed of turns in place to look [m/s]")
      .field("record_frames_every", &LookParams::record_frames_every, "keep the images of every n-th look (0: none)")
      .field("learn_seen_floor", &LookParams::learn_seen_floor,
             "after the start, the appearance model learns only reference pixels whose floor the map holds seen free "
             "(no obstacle cell next to it); off: every reference pixel that reads as floor")
      .done();
  ParamsBinder<PlanParams>(m, "PlanParams", "The plan stage: a path, a turn to look first, or no path")
      .field("kind", &PlanParams::kind, "floor_map (default) or image (the paper's)")
      .field("horizon", &PlanParams::horizon, "[m]")
      .field("inflation_margin", &PlanParams::inflation_margin, "[m]")
      .field("look_turn", &PlanParams::look_turn, "[rad]")
      .field("scan_turn", &PlanParams::scan_turn, "[rad]")
      .field("no_path_timeout", &PlanParams::no_path_timeout, "[s]")
      .field("look_around", &PlanParams::look_around, "turn once around on the spot at the start, looking")
      .field("grid", &PlanParams::grid, "floor_map: the A* costs")
      .field("image", &PlanParams::image, "image: the image-plane planner (half_width: the robot radius)")
      .done();
  ParamsBinder<GuardParams>(m, "GuardParams", "The guard stage: each commanded step checked against the map")
      .field("enabled", &GuardParams::enabled)
      .field("margin", &GuardParams::margin, "kept beyond the robot radius [m]")
      .field("min_margin", &GuardParams::min_margin, "the least margin, in a passage that needs less [m]")
      .field("unknown", &GuardParams::unknown, "refuse steps onto floor never seen")
      .field("fallback", &GuardParams::fallback,
             "replace a refused step by the plain path-following step when that one is allowed")
      .field("back_off", &GuardParams::back_off,
             "how far a robot within the margin backs away when its first step is refused [m]; 0: off")
      .done();
  ParamsBinder<MoverParams>(m, "MoverParams",
                            "Moving obstacles: estimated between looks from the map against the view, given way to")
      .field("enabled", &MoverParams::enabled)
      .field("cluster", &MoverParams::cluster, "feet nearer than this are one obstacle [m]")
      .field("min_points", &MoverParams::min_points, "feet on floor seen free before that make an obstacle moved")
      .field("free_evidence", &MoverParams::free_evidence, "log-odds at or below minus this: floor seen free")
      .field("still_gap", &MoverParams::still_gap, "a foot this near an obstacle the map held is that one [m]")
      .field("min_speed", &MoverParams::min_speed, "slower tracks are still obstacles [m/s]")
      .field("max_speed", &MoverParams::max_speed, "the fastest a mover is taken to go [m/s]")
      .field("growth", &MoverParams::growth, "a track's predicted place widens by this per second [m/s]")
      .field("forget", &MoverParams::forget, "a track not seen for this long is dropped [s]")
      .field("look_interval", &MoverParams::look_interval,
             "while motion was seen within linger, at most this long between looks [s]")
      .field("linger", &MoverParams::linger, "[s]")
      .field("max_look_gap", &MoverParams::max_look_gap,
             "with the watch on, at most this long tracked between two looks, motion seen or not [s]; 0: off")
      .field("margin", &MoverParams::margin, "kept from a mover's predicted feet beyond the robot radius [m]")
      .field("horizon", &MoverParams::horizon, "the path and the robot's place checked this far ahead [s]")
      .field("max_give_way", &MoverParams::max_give_way,
             "giving way this long without getting 0.25 m nearer the goal ends the run as a safe stop [s]")
      .field("paths", &MoverParams::paths,
             "a track's path fitted to its sightings: a circle, else a line turned back at the walls; off: "
             "constant speed and turn rate")
      .field("fitted_forget", &MoverParams::fitted_forget, "a track on a fitted path is kept this long unseen [s]")
      .field("fitted_growth", &MoverParams::fitted_growth,
             "a track on a fitted path: its predicted place widens by this per second [m/s]")
      .field("follow", &MoverParams::follow,
             "a track not found among what moved in is followed through the look's compact obstacle nearest where "
             "it was (its velocity once two in a row are fast enough), and an obstacle a look from the same spot "
             "saw elsewhere is a moving track: movers too slow to move in are found")
      .field("follow_baseline", &MoverParams::follow_baseline,
             "a followed track's velocity from its sightings over this long at least; births against a look "
             "this long before at least [s]")
      .done();
  ParamsBinder<TrackParams>(m, "TrackParams", "The track stage: reference signals, controllers, Algorithm 3")
      .field("fraction", &TrackParams::fraction, "of each planned path tracked before looking again")
      .field("max_tracking_error", &TrackParams::max_tracking_error, "[m]; 0: off")
      .field("corridor", &TrackParams::corridor, "[m]; 0: off")
      .field("turns", &TrackParams::turns, "settle (default) or held: see TurnMode")
      .field("first_step_rate", &TrackParams::first_step_rate,
             "the first step of a look sees the rate r_m' of the path's first segment (false: 0)")
      .field("interpolation", &TrackParams::interpolation)
      .field("look_before_narrow", &TrackParams::look_before_narrow,
             "a narrow passage ahead farther than twice this: the tracked part ends this far before it, to look "
             "from near first [m]; 0: off")
      .done();
  ParamsBinder<NavConfig>(m, "NavConfig", "Everything that configures a navigation, stage by stage")
      .field("loop", &NavConfig::loop)
      .field("look", &NavConfig::look)
      .field("pipeline", &NavConfig::pipeline)
      .field("map", &NavConfig::map)
      .field("plan", &NavConfig::plan)
      .field("guard", &NavConfig::guard)
      .field("movers", &NavConfig::movers)
      .field("track", &NavConfig::track)
      .field("render", &NavConfig::render)
      .field("wheels", &NavConfig::wheels)
      .field("servo", &NavConfig::servo, "the wheels' servos (the simulated wheels turn as they do)")
      .field("odometry", &NavConfig::odometry)
      .field("encoders", &NavConfig::encoders)
      .done();

  py::class_<LookRecord>(m, "LookRecord", "One look: frame, plan, action")
      .def_readonly("t", &LookRecord::t)
      .def_readonly("pose", &LookRecord::pose)
      .def_readonly("estimate", &LookRecord::estimate)
      .def_readonly("status", &LookRecord::status)
      .def_property_readonly("path", [](const LookRecord& l) { return points(l.path); })
      .def_property_readonly("pixels", [](const LookRecord& l) { return points(l.pixels); })
      .def_readonly("tracked_length", &LookRecord::tracked_length)
      .def_readonly("action", &LookRecord::action)
      .def_property_readonly("frame",
                             [](const LookRecord& l) -> py::object {
                               if (l.frame.empty()) return py::none();
                               return to_array(l.frame);
                             })
      .def_property_readonly("binary", [](const LookRecord& l) -> py::object {
        if (l.binary.empty()) return py::none();
        return to_array(l.binary);
      });
  py::class_<MapSnapshot>(m, "MapSnapshot", "The floor map at the end of a run")
      .def_readonly("origin", &MapSnapshot::origin, "world point of cell (0, 0)'s corner [m]")
      .def_readonly("resolution", &MapSnapshot::resolution, "[m]")
      .def_property_readonly("log_odds", [](const MapSnapshot& s) { return float_matrix(s.log_odds); })
      .def_property_readonly("seen", [](const MapSnapshot& s) { return to_array(s.seen); })
      .def_property_readonly("traversed", [](const MapSnapshot& s) { return to_array(s.traversed); })
      .def("empty", &MapSnapshot::empty);
  // dynamic_attr: the step log is built once, on first access, and kept in the instance
  py::class_<NavResult>(m, "NavResult", "Metrics and logs of one navigation", py::dynamic_attr())
      .def_readonly("outcome", &NavResult::outcome)
      .def_readonly("success", &NavResult::success)
      .def_readonly("time", &NavResult::time, "[s]")
      .def_readonly("path_length", &NavResult::path_length, "[m]")
      .def_readonly("iae", &NavResult::iae,
                    "axes IAE: sum of (|r_x - x| + |r_y - y|) dt [m s] (eq. 11 per axis, summed)")
      .def_readonly("iae_x", &NavResult::iae_x)
      .def_readonly("iae_y", &NavResult::iae_y)
      .def_readonly("iae_distance", &NavResult::iae_distance,
                    "sum of the distance to the step's reference point times dt [m s] (eq. 11 on the distance)")
      .def_readonly("iae_path", &NavResult::iae_path,
                    "sum of the distance to the look's planned path times dt [m s] (the paper's navigation IAE)")
      .def_readonly("min_clearance", &NavResult::min_clearance, "[m]")
      .def_readonly("score", &NavResult::score)
      .def_readonly("optimal_time", &NavResult::optimal_time, "[s]")
      .def_readonly("reference_speed", &NavResult::reference_speed, "v_ref used [m/s]")
      .def_readonly("looks", &NavResult::looks)
      .def_readonly("collided_with", &NavResult::collided_with)
      .def_readonly("collision_point", &NavResult::collision_point, "where the footprint touched it [m]")
      .def_readonly("collision_moving", &NavResult::collision_moving, "the obstacle hit moves")
      .def_readonly("collision_in_view", &NavResult::collision_in_view, "it was in view at the last look")
      .def_readonly("collision_robot_speed", &NavResult::collision_robot_speed,
                    "the robot's speed toward it at the contact [m/s]")
      .def_readonly("guard_stops", &NavResult::guard_stops)
      .def_readonly("guard_fallbacks", &NavResult::guard_fallbacks)
      .def_readonly("tracking_aborts", &NavResult::tracking_aborts)
      .def_readonly("livelocks", &NavResult::livelocks)
      .def_readonly("turn_time", &NavResult::turn_time, "time spent turning on the spot [s]")
      .def_readonly("give_way_time", &NavResult::give_way_time, "time spent giving way to moving obstacles [s]")
      .def_readonly("free_side", &NavResult::free_side, "the side the pipeline took as free floor")
      .def_readonly("message", &NavResult::message)
      .def_readonly("compute_seconds", &NavResult::compute_seconds, "wall-clock [s]")
      .def_readonly("looks_log", &NavResult::looks_log)
      .def_readonly("map", &NavResult::map, "the floor map at the end (with NavParams.keep_map)")
      .def_property_readonly(
          "steps",
          [](const py::object& self) -> py::typing::Dict<py::str, py::array_t<double>> {
            py::dict cache = self.attr("__dict__");
            if (!cache.contains("_steps")) {
              py::dict table = steps_table(self.cast<const NavResult&>().steps);
              for (auto item : table) item.second.attr("flags").attr("writeable") = false;
              cache["_steps"] = table;
            }
            // a new dict of the same read-only columns: no copies of the data
            return py::reinterpret_steal<py::dict>(PyDict_Copy(py::object(cache["_steps"]).ptr()));
          },
          "Every sampling step, as a dict of numpy columns (t, look, x, y, phi, x_est, y_est, phi_est,\n"
          "r_x, r_y, u_x, u_y, speed, heading_error, v_left, v_right, action, dp_left, dp_right,\n"
          "clearance, tracking), built once and read-only; action holds robot.WheelAction values")
      .def("__repr__", [](const NavResult& r) {
        return repr_call("NavResult", {{"outcome", "Outcome." + to_string(r.outcome)},
                                       {"time", pyrepr_double(r.time)},
                                       {"path_length", pyrepr_double(r.path_length)},
                                       {"iae", pyrepr_double(r.iae)},
                                       {"min_clearance", pyrepr_double(r.min_clearance)},
                                       {"score", pyrepr_double(r.score)},
                                       {"looks", std::to_string(r.looks)}});
      });
  py::class_<Navigator>(m, "Navigator",
                        "The see-plan-track loop in a simulated world. run() releases the GIL and is safe from many\n"
                        "threads at once: every run has its own simulated robot, renderer, pipeline and controllers'\n"
                        "state, so runs in threads go in parallel and each gets what a sequential run gets.\n"
                        "Ctrl-C stops a run within a step (KeyboardInterrupt); the Navigator stays usable.")
      .def(py::init<World, control::ControllerPair, std::shared_ptr<const vision::CameraModel>, NavConfig>(),
           py::arg("world"), py::arg("controllers"), py::arg("camera"), py::arg_v("config", NavConfig{}, "NavConfig()"),
           "A navigation of `world` (sect. 4.2-4.5), ready to run.\n\n"
           "Args:\n"
           "    world: obstacles, start pose and goal (nav.example_world, nav.load_world, a BARN scene).\n"
           "    controllers: the x- and y-direction controllers (a ControllerPair, copied).\n"
           "    camera: the camera model seeing the floor (nav.default_camera(), vision.load_camera).\n"
           "    config: every stage's parameters; nav.default_config(controllers=pair) takes dt and v_ref\n"
           "        from the pair's metadata.\n\n"
           "Raises:\n"
           "    ConfigError: a bad configuration, or a start inside an obstacle.")
      .def_property_readonly("world", &Navigator::world, py::return_value_policy::copy)
      .def_property_readonly("config", &Navigator::config, py::return_value_policy::copy)
      .def(
          "run", [](Navigator& n) { return interruptible([&] { return n.run(); }); },
          "Runs one navigation until the goal, a collision, no path or the time limit.\n\n"
          "Returns:\n"
          "    NavResult: the outcome, metrics (IAE, path length, clearance, BARN score), the step log\n"
          "    (steps) and each look (looks_log).\n\n"
          "Releases the GIL: runs in threads go in parallel. Ctrl-C stops it (KeyboardInterrupt).");
  m.def("barn_score", &barn_score, py::arg("success"), py::arg("time"), py::arg("optimal_time"),
        "The BARN score success * t_opt / clip(t, 2 t_opt, 8 t_opt): success (reached the goal), time [s]\n"
        "of the run, optimal_time t_opt [s].");

  ParamsBinder<RobotSetup>(m, "RobotSetup", "A robot as it is built (robot file, format harmonav.robot)")
      .field("name", &RobotSetup::name)
      .field("servo", &RobotSetup::servo)
      .field("link", &RobotSetup::link)
      .field("wheel_base", &RobotSetup::wheel_base, "[m]")
      .field("wheel_radius", &RobotSetup::wheel_radius, "[m]")
      .field("pulses_per_turn", &RobotSetup::pulses_per_turn, "encoder pulses per wheel turn")
      .field("robot_radius", &RobotSetup::robot_radius, "footprint radius [m]")
      .field("reference_speed", &RobotSetup::reference_speed, "v_ref of the loop for this robot [m/s]")
      .field("command_timeout_ms", &RobotSetup::command_timeout_ms, "[ms]")
      .field("settle_time", &RobotSetup::settle_time, "[s]")
      .field("flush_frames", &RobotSetup::flush_frames)
      .done()
      .def("apply", &RobotSetup::apply, py::arg("config"),
           "Fills the wheel, servo, odometry and footprint parts and v_ref of the NavConfig `config`.")
      .def("differences", &RobotSetup::differences, py::arg("other"),
           "the fields in which two robots differ, as 'field: this vs other'")
      .def(
          "to_json", [](const RobotSetup& r, int indent) { return robot_setup_to_json(r, indent); },
          py::arg("indent") = 2, "The robot file's text; indent: spaces (-1: one line).");
  m.def("robot_setup_from_json", &robot_setup_from_json, py::arg("text"), py::arg("source") = "",
        "A robot from a robot file's text; `source` names it in errors.");
  m.def("load_robot_setup", &load_robot_setup, py::arg("path"),
        "Reads the robot file (format harmonav.robot) at `path`.");
  m.def("robot_of", &robot_of, py::arg("config"), "The robot the navigation configuration `config` drives.");
  m.def("config_for", &config_for, py::arg("robot"),
        "The navigation set-up of harmonav::nav::config_for for a robot (Python: nav.default_config(robot=...))");

  py::class_<PairSettings>(m, "PairSettings",
                           "What a controller pair was designed for (from its metadata; None where it does not say)")
      .def(py::init([](std::optional<double> sampling_time, std::optional<double> reference_speed,
                       std::optional<bool> first_step_rate, std::optional<RobotSetup> robot) {
             return PairSettings{sampling_time, reference_speed, first_step_rate, std::move(robot)};
           }),
           py::kw_only(), py::arg("sampling_time") = py::none(), py::arg("reference_speed") = py::none(),
           py::arg("first_step_rate") = py::none(), py::arg("robot") = py::none(),
           "Args:\n"
           "    sampling_time: Delta t of the design [s].\n"
           "    reference_speed: the speed of the training references [m/s].\n"
           "    first_step_rate: whether the training references had their rate at each path's first step.\n"
           "    robot: the RobotSetup the pair was designed for.")
      .def_readwrite("sampling_time", &PairSettings::sampling_time, "Delta t of the design [s]")
      .def_readwrite("reference_speed", &PairSettings::reference_speed, "speed of the training references [m/s]")
      .def_readwrite("first_step_rate", &PairSettings::first_step_rate,
                     "whether the training references had their rate at the first step of each path")
      .def_readwrite("robot", &PairSettings::robot, "the robot the pair was designed for")
      .def("empty", &PairSettings::empty)
      .def("__repr__", [](const PairSettings& s) {
        auto opt = [](const std::optional<double>& v) { return v ? pyrepr_double(*v) : std::string("None"); };
        return repr_call(
            "PairSettings",
            {{"sampling_time", opt(s.sampling_time)},
             {"reference_speed", opt(s.reference_speed)},
             {"first_step_rate", s.first_step_rate ? (*s.first_step_rate ? "True" : "False") : "None"},
             {"robot", s.robot ? "RobotSetup(name=" + py::repr(py::str(s.robot->name)).cast<std::string>() + ", ...)"
                               : std::string("None")}});
      });
  m.def("settings_from_metadata", &settings_from_metadata, py::arg("metadata_json"),
        "The PairSettings in a pair's metadata: metadata_json, the JSON object's text.");
  m.def("pair_settings", &pair_settings, py::arg("pair"),
        "sampling_time and reference_speed from the pair's metadata (or the x controller's)");
  m.def("base_config", &default_config, py::arg("robot_width"),
        "The set-up of harmonav::nav::default_config for a robot robot_width [m] wide (Python: nav.default_config)");
  m.def("robot_mismatch", &robot_mismatch, py::arg("settings"), py::arg("config"),
        "'' when the pair of these PairSettings `settings` was designed for the robot `config` drives (or\n"
        "does not say), else what differs");
  m.def("apply_pair_settings", &apply_pair_settings, py::arg("pair"), py::arg("config"),
        "sets config.loop.dt, config.loop.speed (and auto_speed off) and config.track.first_step_rate from the "
        "pair's metadata; returns what was applied");
}

}  // namespace harmonav::python
