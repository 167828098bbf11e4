"""Vision-based navigation in the paper's environment I, with a designed controller pair.

The simulated camera renders what the robot sees, the image pipeline of
Algorithm 2 makes the binary image, the planner finds a path, and the two
adaptive fuzzy controllers designed by DyHS-HASBA-Pref track a quarter of it
before the robot looks again (sect. 4.2-4.5). Writes the top view of the run.

    python examples/02_navigation.py [--plot out/02_navigation.png]
"""

import argparse
import pathlib

from harmonav import nav
from harmonav.design import shipped_controllers
from harmonav.nav.plots import plot_trajectory


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--plot", default="out/02_navigation.png")
    args = ap.parse_args()

    world = nav.example_world("environment_1")
    pair = shipped_controllers("DyHS-HASBA-Pref")
    result = nav.Navigator(world, pair, nav.default_camera(), nav.default_config()).run()
    print(
        f"{world.name}: {result.outcome.name} after {result.time:.1f} s, IAE {result.iae:.3f}, "
        f"path {result.path_length:.2f} m, {result.looks} looks, min clearance {result.min_clearance:.3f} m"
    )
    pathlib.Path(args.plot).parent.mkdir(parents=True, exist_ok=True)
    plot_trajectory(world, result, args.plot, title="DyHS-HASBA-Pref in environment I")
    print(f"plot written to {args.plot}")


if __name__ == "__main__":
    main()
