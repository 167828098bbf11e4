// harmonav::nav: moving obstacles, estimated between looks from the camera alone.
//
// The floor map against the current view: obstacle feet that a look finds where the map
// held well-seen floor, away from any obstacle it held (moved_in), are something that
// moved there. Such feet, with the view's other feet joined to them, are grouped into
// obstacles; an obstacle seen again at the next look near where its track predicts it
// gives the track its velocity (and its turn rate: movers on circles). Between looks a
// track is predicted at constant speed and turn rate, its place widening with the time
// since it was seen (by `growth` with a velocity, by `max_speed` without one). A track
// slower than `min_speed` is a still obstacle seen anew (the map holds it). With `paths` (off by
// default) a track's path is fitted to its last sightings instead: a circle, else a straight
// course turned back at the still obstacles the map holds (docs/navigation.md, "Fitted paths").
//
// What the loop does with them (pilot.cpp, on by default): looks again sooner while motion
// has been seen lately, while a track's velocity is not known yet, or when something appeared
// near the robot (`look_interval`); keeps the guard's steps off the predicted feet; and before
// a tracked part checks it against the movers' predicted places over `horizon`: in conflict
// it gives way (stands while standing is safe) or steps out of the way (straight forward or
// back, judged driven on as far as the map shows floor, whichever keeps farther from them).
// Giving way is bounded: `max_give_way` without getting nearer the goal is a safe stop.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <opencv2/core.hpp>
#include <unordered_set>
#include <vector>

namespace harmonav::nav {

struct MoverParams {
  bool enabled{true};          //!< estimate moving obstacles and give way to them
  double cluster{0.15};        //!< feet nearer than this to each other are one obstacle [m]
  int min_points{3};           //!< an obstacle needs this many feet on floor seen free before to count as moved
  double free_evidence{0.75};  //!< log-odds at or below minus this: floor seen free (twice, by default) [-]
  double still_gap{0.1};       //!< a foot this near an obstacle the map held is that obstacle seen again [m]
  double min_speed{0.04};      //!< slower tracks are still obstacles: no giving way, no looking sooner [m/s]
  double max_speed{0.5};       //!< the fastest a mover is taken to go [m/s]
  double growth{0.1};          //!< a track's predicted place widens by this per second [m/s]
  double forget{6.0};          //!< a track not seen for this long is dropped [s]
  double look_interval{0.6};   //!< while motion was seen within `linger`, at most this long between looks [s]
  double linger{30.0};         //!< [s]
  //! With the watch on, at most this long tracked between two looks, motion seen or not: a mover
  //! from beside the view is seen sooner [s]; 0: off (a look after the tracked fraction of the path).
  double max_look_gap{0.0};
  double margin{0.1};   //!< kept from a mover's predicted feet beyond the robot radius [m]
  double horizon{5.0};  //!< the path ahead and the place the robot stands on checked this far ahead [s]
  double max_give_way{
      20.0};  //!< giving way this long without getting 0.25 m nearer the goal ends the run: a safe stop [s]
  //! Paths fitted to a track's sightings: a circle when its last sightings lie on one, else a straight
  //! line turned back where it meets a still obstacle the map holds (a mover does not go through a
  //! wall). Off (the default, docs/navigation.md "Fitted paths"): constant speed and turn rate
  //! from the last sighting, through walls.
  bool paths{false};
  double fitted_forget{
      15.0};  //!< a track on a fitted path (a circle, or a line seen 3 times) is kept this long unseen [s]
  double fitted_growth{0.05};  //!< its predicted place widens by this per second [m/s]
  //! A mover slower than `still_gap` per look interval has its feet land beside the cells the last
  //! look mapped, so none of them reads as moved in. With `follow`: a track not found among what
  //! moved in is followed through the look's compact obstacle (a group of feet no wider than a
  //! mover's near side, of its size) nearest where it was, and takes the velocity of those sightings
  //! (least squares over `follow_baseline` at least) once two in a row are fast enough; and a compact
  //! obstacle that a look from the same spot (position and heading) `follow_baseline` to 1.5 s before
  //! saw elsewhere becomes a moving track (docs/navigation.md, "Following a track through the looks").
  //! Off by default: over 200 generated worlds of a fresh seed it cost a static world with each pair
  //! and no mover collision on fresh seeds (docs/navigation.md).
  bool follow{false};
  double follow_baseline{0.6};  //!< [s]
  void validate() const;        //!< throws ConfigError
};

//! One moving obstacle as the camera has seen it.
struct MoverTrack {
  Eigen::Vector2d centre{0, 0};    //!< of its feet, when last seen (world frame) [m]
  Eigen::Vector2d velocity{0, 0};  //!< [m/s]
  double turn_rate{0.0};           //!< of the velocity [rad/s]
  bool velocity_known{false};      //!< seen at two looks at least
  double seen{0.0};                //!< when last seen [s]
  int sightings{1};
  std::vector<Eigen::Vector2d> points;  //!< its feet when last seen, relative to `centre` [m]
  double size{0.0};                     //!< its feet's spread when first seen (MoverParams::follow) [m]
  int fast_follows{0};  //!< followed sightings in a row that found it at kFollowStill or faster (MoverParams::follow)
  struct Sighting {
    double t;
    Eigen::Vector2d centre;
  };
  std::vector<Sighting> history;  //!< its last sightings, oldest first
  //! Its sightings followed through blobs since it was last found among what moved in (MoverParams::follow)
  std::vector<Sighting> followed;
  bool on_circle{false};         //!< its sightings lie on a circle (MoverParams::paths)
  Eigen::Vector2d around{0, 0};  //!< that circle's centre [m]
  double circle_radius{0.0};     //!< [m]
  double angular_speed{0.0};     //!< about `around`, counter-clockwise positive [rad/s]
  double phase{0.0};             //!< its angle about `around` at `seen` [rad]
  std::vector<Eigen::Vector2d>
      course;  //!< not on a circle: its centre every kCourseStep from `seen`, turned back at walls
  static constexpr double kCourseStep = 0.1;  //!< [s]
  //! Its centre predicted at time t: on its circle, along its course, else at constant speed and
  //! turn rate from `seen`.
  Eigen::Vector2d predict(double t) const noexcept;
  //! Its path is fitted (a circle, or a course from 3 sightings at least): kept and widened by the
  //! `fitted_` parameters.
  bool fitted() const noexcept { return on_circle || (!course.empty() && sightings >= 3); }
  //! Its velocity is known and at least min_speed.
  bool moving(double min_speed) const noexcept { return velocity_known && velocity.norm() >= min_speed; }
};

//! The feet of a look (world frame) that stand where the map before that look held floor seen free
//! (log-odds <= -free_evidence) with no obstacle (log-odds > 0) within still_gap: `log_odds` of that
//! map, the world point of its cell (0, 0)'s corner and its cell size.
std::vector<Eigen::Vector2d> moved_in(const std::vector<Eigen::Vector2d>& feet, const cv::Mat& log_odds,
                                      const Eigen::Vector2d& origin, double resolution, const MoverParams& params);

class MoverWatch {
 public:
  //! Throws ConfigError for bad parameters.
  explicit MoverWatch(MoverParams params = {});
  const MoverParams& params() const noexcept { return params_; }
  //! One look at time t [s]: `feet`, every obstacle foot it mapped (FloorMap::view_feet), `moved`,
  //! those where the map held floor (moved_in). `in_view(p)`: whether the look saw floor at the point
  //! p (a track predicted there and not found is dropped). `still_near(p, r)`: whether a still
  //! obstacle the map holds lies within r of p (a track's course turns back there; none without it);
  //! the floor a track's feet have stood on is no such obstacle (on_trail).
  //! `eye`: where the robot stood (x, y [m], heading [rad], world frame); with it, a compact obstacle
  //! that no track claims and that a look from the same spot between `follow_baseline` and
  //! kBirthWindow before saw elsewhere is a new moving track (MoverParams::follow).
  void update(double t, const std::vector<Eigen::Vector2d>& feet, const std::vector<Eigen::Vector2d>& moved,
              const std::function<bool(const Eigen::Vector2d&)>& in_view,
              const std::function<bool(const Eigen::Vector2d&, double)>& still_near = {},
              const Eigen::Vector3d* eye = nullptr);
  //! Whether p lies within 0.1 m of a foot of a moving obstacle seen so far (its trail in the map;
  //! kept with `paths` only).
  bool on_trail(const Eigen::Vector2d& p) const;
  const std::vector<MoverTrack>& tracks() const noexcept { return tracks_; }
  //! A track moving (at min_speed at least) was seen within `linger` of time t.
  bool active(double t) const noexcept {
    return params_.enabled && last_motion_ >= 0.0 && t - last_motion_ <= params_.linger;
  }
  //! Whether a track is moving now.
  bool any_moving() const noexcept;
  //! Whether a track is moving now or was seen once only (its velocity unknown).
  bool any_may_move() const noexcept;
  //! Distance from p to the nearest track's predicted feet at time t, less their widening [m]; 1e6
  //! without tracks. `moving_only`: not of the tracks known to stand still, and a track seen once
  //! only widens over one look's interval at most (the next look sees it again).
  double clearance(const Eigen::Vector2d& p, double t, bool moving_only = false) const noexcept;
  //! The least clearance of a point standing still at p from t to t + duration [m].
  double clearance_standing(const Eigen::Vector2d& p, double t, double duration,
                            bool moving_only = false) const noexcept;

 private:
  MoverParams params_;
  std::vector<MoverTrack> tracks_;
  double last_motion_{-1.0};
  std::unordered_set<long long> trail_;  // cells of kTrailCell holding a mover's foot
  void add_trail(const Eigen::Vector2d& p);
  void fit_path(MoverTrack& tr, const std::function<bool(const Eigen::Vector2d&, double)>& still_near) const;

 public:
  //! A group of a look's feet that gave no detection, compact enough to be a mover (MoverParams::follow;
  //! internal to update()).
  struct Blob {
    Eigen::Vector2d centre{0, 0};
    double spread{0.0};
    std::vector<Eigen::Vector2d> points;  // world frame
    //! the obstacle's middle as seen from the eye: the centre pushed away from it (the camera sees the
    //! near side of an obstacle, so the feet's centre shifts with the view)
    Eigen::Vector2d middle{0, 0};
  };

 private:
  void follow(double t, const std::vector<Blob>& blobs, std::vector<char>& matched, std::vector<char>& used);
  void birth(double t, std::vector<Blob>& blobs, const std::vector<char>& used, const Eigen::Vector3d* eye);
  struct PastLook {
    double t;
    Eigen::Vector3d eye;
    std::vector<Blob> blobs;
  };
  std::vector<PastLook> past_;  // the last looks' blobs (MoverParams::follow), oldest first
};

}  // namespace harmonav::nav
