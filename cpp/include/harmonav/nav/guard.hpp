// harmonav::nav: the guard stage of the navigation loop, the safety that does not
// depend on the controllers: before a commanded step is driven, the footprint is
// predicted over it from the commanded wheels (the turn, then the straight part of
// a settled turn) and checked against the floor map, which remembers obstacles that
// have left the view (the blind zone in front of the robot). A step is refused when
// it would bring the footprint nearer than the margin to a mapped obstacle (unless it
// moves away from it) or onto floor the camera has never seen. With the moving obstacles
// tracked (movers.hpp), a step is also refused when it would bring the footprint nearer than
// the margin to a mover's predicted feet, over the step's time, and nearer than standing still.
// A refused step is replaced, where allowed, by the step that follows the planned path without
// a controller (GuardParams::fallback), so that a poor pair still gets through where its own
// steps would touch an obstacle.
//
// The feet it measures against: the floor map keeps one foot per cell, the one seen last from
// about the nearest range, so a later look can replace a jamb's corner by a point of its face a
// few centimetres away, more than the margin kept in a narrow passage (a doors world touched a
// jamb so). The guard remembers every foot the looks mapped (remember()) and measures near
// obstacles to the nearest of them whose cell the map still holds occupied.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "harmonav/nav/floor_map.hpp"
#include "harmonav/nav/movers.hpp"
#include "harmonav/nav/track.hpp"
#include "harmonav/sim/unicycle.hpp"

namespace harmonav::nav {

struct GuardParams {
  bool enabled{true};       //!< check every commanded step before it is driven
  double margin{0.05};      //!< kept beyond the robot radius from mapped obstacles [m]
  double min_margin{0.01};  //!< the least margin, in a passage that needs less than `margin` [m]
  bool unknown{true};       //!< refuse steps onto floor never seen (nor stood on)
  //! A refused step is replaced by the plain path-following step (toward the next reference
  //! point, Tracker::fallback_step: no controller) when the guard allows that one; false: tracking
  //! ends at the first refused step (the controllers' steps only).
  bool fallback{true};
  //! When the guard refuses the first step of a look and the robot stands within `margin` of an
  //! obstacle, it backs away from it this far [m] (straight, forward or back, guarded) before it
  //! turns to look elsewhere; 0: it turns at once.
  double back_off{0.06};
  void validate() const;  //!< throws ConfigError
};

//! What the guard found.
struct GuardVerdict {
  bool allowed{true};
  bool unknown{false};          //!< refused: the footprint would enter floor never seen
  bool mover{false};            //!< refused: the footprint would come too near a moving obstacle
  double clearance{1e6};        //!< least predicted footprint clearance over the step [m] (to mapped obstacles)
  Eigen::Vector2d where{0, 0};  //!< where it was refused (world frame) [m]
};

class Guard {
 public:
  //! Throws ConfigError for bad parameters or radius.
  Guard(GuardParams params, double robot_radius);
  const GuardParams& params() const noexcept { return params_; }
  //! Checks the commanded step from the estimated pose `from`, keeping `margin` [m] (clamped to
  //! [min_margin, params.margin]; negative: params.margin) from mapped obstacles. Never throws.
  //! With `movers`, the step starting at time t [s] is also checked against them.
  GuardVerdict check(FloorMap& map, const sim::Pose& from, const StepCommand& step, double dt, double margin = -1.0,
                     const MoverWatch* movers = nullptr, double t = 0.0) noexcept;
  //! Remembers the obstacle feet of a look (FloorMap::view_feet after integrate): the guard measures
  //! to the nearest foot ever seen in a cell that the map holds occupied, not only to the map's one.
  void remember(const std::vector<Eigen::Vector2d>& feet);
  //! The distance from p to the nearest mapped obstacle foot, the remembered ones included [m].
  double clearance(FloorMap& map, const Eigen::Vector2d& p) const noexcept;
  //! Whether the step may be driven (check(...).allowed). Always true when disabled.
  bool allows(FloorMap& map, const sim::Pose& from, const StepCommand& step, double dt) noexcept {
    return check(map, from, step, dt).allowed;
  }

 private:
  GuardParams params_;
  double radius_;
  std::unordered_map<std::int64_t, std::vector<Eigen::Vector2f>> feet_;  // per 5 cm square of the floor
};

}  // namespace harmonav::nav
