// harmonav::nav: the navigation loop driven from outside.
#include "harmonav/nav/stepped_pilot.hpp"

#include <stdexcept>

#include "harmonav/error.hpp"

namespace harmonav::nav {

std::string to_string(PlatformCall::Kind k) {
  switch (k) {
    case PlatformCall::Kind::capture:
      return "capture";
    case PlatformCall::Kind::drive:
      return "drive";
    case PlatformCall::Kind::wait:
      return "wait";
    case PlatformCall::Kind::finished:
      return "finished";
  }
  return "?";
}

namespace {
constexpr const char* kClosed = "the run was closed";
}  // namespace

//! The Platform the Pilot runs on: each call handed out through the SteppedPilot.
class SteppedPilot::Proxy final : public Platform {
 public:
  Proxy(SteppedPilot& owner, CallAnswer initial) : owner_(owner), state_(std::move(initial)) { state_.frame.release(); }

  bool capture(cv::Mat& frame, std::string& error, Outcome& outcome) override {
    PlatformCall c;
    c.kind = PlatformCall::Kind::capture;
    const CallAnswer a = ask(c);
    if (!a.ok || a.frame.empty()) {
      error = a.ok ? "capture answered without a frame" : a.message;
      outcome = a.ok ? Outcome::error : a.outcome;
      return false;
    }
    frame = a.frame;
    return true;
  }

  DriveResult drive(const robot::WheelSpeeds& wheels, double dt, StepRecord& rec) override {
    PlatformCall c;
    c.kind = PlatformCall::Kind::drive;
    c.wheels = wheels;
    c.duration = dt;
    const CallAnswer a = ask(c);
    DriveResult d;
    d.ok = a.ok;
    d.outcome = a.outcome;
    d.message = a.message;
    d.dp_left = a.dp_left;
    d.dp_right = a.dp_right;
    rec.clearance = a.clearance;
    if (a.pose) rec.pose = *a.pose;
    return d;
  }

  double time() const override { return state_.time; }

  void wait(double seconds) override {
    if (seconds == 0.0) return;  // nothing passes: not handed out
    PlatformCall c;
    c.kind = PlatformCall::Kind::wait;
    c.duration = seconds;
    ask(c);
  }

  std::optional<sim::Pose> true_pose() const override { return state_.pose; }

  void annotate(NavResult& res) const override {
    res.path_length = state_.path_length;
    res.min_clearance = state_.min_clearance;
    res.collided_with = state_.collided_with;
  }

 private:
  // Hands the call out and keeps the state it leaves; a call refused because the run was
  // closed fails (Outcome::stopped) and leaves the state as it was.
  CallAnswer ask(const PlatformCall& c) {
    std::optional<CallAnswer> a = owner_.call(c);
    if (!a) {
      CallAnswer refused = state_;
      refused.ok = false;
      refused.outcome = Outcome::stopped;
      refused.message = kClosed;
      return refused;
    }
    state_.time = a->time;
    state_.pose = a->pose;
    state_.path_length = a->path_length;
    state_.min_clearance = a->min_clearance;
    state_.collided_with = a->collided_with;
    return std::move(*a);
  }

  SteppedPilot& owner_;
  CallAnswer state_;
};

SteppedPilot::SteppedPilot(std::shared_ptr<const Pilot> pilot, Mission mission, CallAnswer initial)
    : pilot_(std::move(pilot)), mission_(std::move(mission)) {
  if (!pilot_) throw ConfigError("pilot", "missing");
  proxy_ = std::make_unique<Proxy>(*this, std::move(initial));
  thread_ = std::thread([this] {
    NavResult r = pilot_->run(*proxy_, mission_);  // never throws
    std::lock_guard<std::mutex> lock(mutex_);
    result_ = std::move(r);
    finished_ = true;
    pending_.reset();
    cv_.notify_all();
  });
}

SteppedPilot::~SteppedPilot() { close(); }

std::optional<CallAnswer> SteppedPilot::call(const PlatformCall& c) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (closing_) return std::nullopt;
  pending_ = c;
  handed_out_ = false;
  answer_.reset();
  cv_.notify_all();
  cv_.wait(lock, [this] { return answer_.has_value() || closing_; });
  pending_.reset();
  if (!answer_) return std::nullopt;
  std::optional<CallAnswer> a = std::move(answer_);
  answer_.reset();
  return a;
}

std::optional<PlatformCall> SteppedPilot::next_call(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_for(lock, timeout, [this] { return finished_ || (pending_.has_value() && !answer_); });
  if (finished_) return PlatformCall{};
  if (pending_ && !answer_) {
    handed_out_ = true;
    return *pending_;
  }
  return std::nullopt;
}

void SteppedPilot::answer(CallAnswer a) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!pending_ || !handed_out_ || answer_)
    throw std::logic_error(finished_ ? "the run has ended: no call to answer" : "no call handed out to answer");
  answer_ = std::move(a);
  pending_.reset();
  handed_out_ = false;
  cv_.notify_all();
}

void SteppedPilot::close() noexcept {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
    cv_.notify_all();
  }
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

bool SteppedPilot::finished() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return finished_;
}

NavResult SteppedPilot::result() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!finished_) throw std::logic_error("the run has not ended yet");
  return result_;
}

}  // namespace harmonav::nav
