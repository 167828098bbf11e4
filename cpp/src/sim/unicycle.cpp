#include "harmonav/sim/unicycle.hpp"

#include <cmath>

namespace harmonav::sim {

Pose unicycle_step(const Pose& pose, double v, double omega, double dt, int substeps) noexcept {
  if (substeps < 1) substeps = 1;
  const double h = dt / substeps;
  Pose p = pose;
  for (int s = 0; s < substeps; ++s) {
    // eq. (1) with v and omega held: RK4 on (x, y, phi)
    const double phi1 = p.phi;
    const double phi2 = p.phi + 0.5 * h * omega;
    const double phi4 = p.phi + h * omega;
    const double c = (std::cos(phi1) + 4.0 * std::cos(phi2) + std::cos(phi4)) / 6.0;
    const double sn = (std::sin(phi1) + 4.0 * std::sin(phi2) + std::sin(phi4)) / 6.0;
    p.x += h * v * c;
    p.y += h * v * sn;
    p.phi += h * omega;
  }
  return p;
}

}  // namespace harmonav::sim
