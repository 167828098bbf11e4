"""Track a sine with the adaptive fuzzy controller on one robot axis (eq. 23).

Loads a controller file, simulates it (Algorithm 1) with and without the
adaptation law of eq. 9, prints both IAEs (eq. 11) and writes the tracking plot.

    python examples/01_tracking.py [--plot out/01_tracking.png]
"""

import argparse
import pathlib

from harmonav.control import AdaptationParams, AdaptiveFuzzyController
from harmonav.plots import plot_tracking, save_figure
from harmonav.sim import Plant, Reference, SimulationOptions, simulate

HERE = pathlib.Path(__file__).resolve().parent


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--plot", default="out/01_tracking.png")
    args = ap.parse_args()

    controller = AdaptiveFuzzyController.load(str(HERE / "controllers" / "axis.json"))
    # start from a poor controller (all singletons halved) and let eq. 9 learn, with nu = 1
    controller = controller.with_singletons(0.5 * controller.fuzzy.singletons)
    controller = controller.with_adaptation(AdaptationParams(gain=1.0))
    reference = Reference.multisine(amplitudes=[1.0, 0.4], omegas=[0.05, 0.21])
    options = SimulationOptions(t_final=200.0, dt=1.0, record=True)

    fixed = simulate(
        controller.with_adaptation(AdaptationParams(enabled=False)), Plant.integrator(), reference, options
    )
    adapted = simulate(controller, Plant.integrator(), reference, options)
    print(f"IAE without adaptation: {fixed.iae:.4f}")
    print(f"IAE with adaptation:    {adapted.iae:.4f}")

    pathlib.Path(args.plot).parent.mkdir(parents=True, exist_ok=True)
    save_figure(
        plot_tracking(adapted, controller, title="adaptive fuzzy tracking of one robot axis"), args.plot
    )
    print(f"plot written to {args.plot}")


if __name__ == "__main__":
    main()
