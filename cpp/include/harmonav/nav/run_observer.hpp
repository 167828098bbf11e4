// harmonav::nav: what sees a navigation run's records as they are made (a log written
// during the run, such as the MCAP log of harmonav-navigate).
#pragma once

#include "harmonav/nav/records.hpp"

namespace harmonav::nav {

//! Given to Pilot::run: sees each look and each sampling step once, in the order of the
//! run (a look before the steps it leads to), as soon as the loop makes its next platform
//! call after recording it, and the last records when the run ends. Called on the run's
//! thread; the calls must not throw (an observer keeps its own errors).
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_look(const LookRecord& look) noexcept = 0;
  virtual void on_step(const StepRecord& step) noexcept = 0;
};

}  // namespace harmonav::nav
