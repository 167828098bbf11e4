#include "harmonav/design/training.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "harmonav/error.hpp"
#include "harmonav/rng.hpp"

namespace harmonav::design {

namespace {
constexpr double kPi = 3.14159265358979323846;
double wrap(double a) { return std::remainder(a, 2.0 * kPi); }
}  // namespace

void TrainingPathParams::validate() const {
  require_positive(speed, "speed");
  require_positive(planned_length, "planned_length");
  require(fraction > 0.0 && fraction <= 1.0, "fraction",
          "must lie in (0, 1], got " + harmonav::detail::to_text(fraction));
  require(segments >= 1 && segments <= 100000, "segments", "must lie in [1, 100000], got " + std::to_string(segments));
  require_non_negative(max_curvature, "max_curvature");
  require_finite(goal_heading, "goal_heading");
  require_non_negative(goal_pull, "goal_pull");
  require_non_negative(replan_jump, "replan_jump");
  require_non_negative(start_offset, "start_offset");
  require_positive(dt, "dt");
  const double duration = segments * fraction * planned_length / speed;
  require(duration / dt >= 2.0, "dt",
          "the path lasts " + harmonav::detail::to_text(duration) + " s: fewer than 2 sampling steps of " +
              harmonav::detail::to_text(dt) + " s");
  require(duration / dt <= 1e7, "segments", "the path would have more than 1e7 samples");
}

sim::Reference TrainingPath::x_reference() const {
  Eigen::MatrixXd v(t.size(), 2);
  v.col(0) = x;
  v.col(1) = vx;
  return sim::Reference::samples_with_derivatives(t, v);
}

sim::Reference TrainingPath::y_reference() const {
  Eigen::MatrixXd v(t.size(), 2);
  v.col(0) = y;
  v.col(1) = vy;
  return sim::Reference::samples_with_derivatives(t, v);
}

TrainingPath generate_training_path(const TrainingPathParams& p, std::uint64_t seed) {
  p.validate();
  Rng rng(seed);
  const double segment_length = p.fraction * p.planned_length;  // [m] tracked before the next plan
  const double total = segment_length * p.segments;
  const double ds = std::min(0.005, segment_length / 50.0);  // integration step along the path [m]
  const long points = static_cast<long>(std::ceil(total / ds)) + 1;
  std::vector<double> X(points), Y(points), H(points);

  double x = 0.0, y = 0.0;
  double heading = p.goal_heading + 0.3 * (2.0 * rng.uniform() - 1.0);
  // one plan: curvature = two smooth random waves (the turns around obstacles) and a pull toward the goal
  double a1 = 0, a2 = 0, w1 = 1, w2 = 1, f1 = 0, f2 = 0, s0 = 0;
  auto new_plan = [&](double s) {
    a1 = 0.6 * p.max_curvature * (2.0 * rng.uniform() - 1.0);
    a2 = 0.4 * p.max_curvature * (2.0 * rng.uniform() - 1.0);
    w1 = 2.0 * kPi / (p.planned_length * (0.5 + rng.uniform()));
    w2 = 2.0 * w1;
    f1 = 2.0 * kPi * rng.uniform();
    f2 = 2.0 * kPi * rng.uniform();
    s0 = s;
  };
  new_plan(0.0);
  int segment = 0;
  for (long i = 0; i < points; ++i) {
    const double s = static_cast<double>(i) * ds;
    const int seg = std::min(static_cast<int>(s / segment_length), p.segments - 1);
    if (seg != segment) {
      // replanning from where the robot is: a small offset across the path and a new plan
      segment = seg;
      const double jump = p.replan_jump * (2.0 * rng.uniform() - 1.0);
      x += -std::sin(heading) * jump;
      y += std::cos(heading) * jump;
      new_plan(s);
    }
    X[i] = x;
    Y[i] = y;
    H[i] = heading;
    const double u = s - s0;
    double kappa =
        a1 * std::sin(w1 * u + f1) + a2 * std::sin(w2 * u + f2) - p.goal_pull * wrap(heading - p.goal_heading);
    kappa = std::clamp(kappa, -p.max_curvature, p.max_curvature);
    // exact arc over ds
    const double dh = kappa * ds;
    const double mid = heading + 0.5 * dh;
    const double chord = std::abs(dh) > 1e-12 ? 2.0 * std::sin(0.5 * dh) / dh * ds : ds;
    x += chord * std::cos(mid);
    y += chord * std::sin(mid);
    heading += dh;
  }

  TrainingPath path;
  const double duration = total / p.speed;
  const long n = static_cast<long>(std::floor(duration / p.dt + 1e-9)) + 1;
  path.t.resize(n);
  path.x.resize(n);
  path.y.resize(n);
  path.vx.resize(n);
  path.vy.resize(n);
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * p.dt;
    const double s = std::min(p.speed * t, total);
    const long i = std::min(points - 1, static_cast<long>(std::llround(s / ds)));
    path.t[k] = t;
    path.x[k] = X[i];
    path.y[k] = Y[i];
    path.vx[k] = p.speed * std::cos(H[i]);  // x_r' = v cos(phi), eq. (23)
    path.vy[k] = p.speed * std::sin(H[i]);  // y_r' = v sin(phi)
  }
  path.x0 = X[0] - p.start_offset * std::cos(H[0]);
  path.y0 = Y[0] - p.start_offset * std::sin(H[0]);
  return path;
}

}  // namespace harmonav::design
