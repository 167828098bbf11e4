"""The Gymnasium environment harmonav/Navigation-v0, with the paper's controllers as the policy.

The environment steps the simulated robot of ``harmonav navigate``; PilotPolicy is the
navigation loop itself (look, plan, track a quarter of the path with the two adaptive fuzzy
controllers designed by DyHS-HASBA-Pref, look again), each of its platform calls an action.
The episode is the run ``harmonav navigate`` makes on the same world: the example checks it
against the Navigator and writes the world, the step log and a summary, so that

    harmonav navigate --world OUT/world.json --controllers OUT/pair.json --out OUT/navigate

writes the same steps.csv.

    python examples/03_gym.py [--worlds examples] [--seed 13] [--out out/03_gym]
"""

import argparse
import json
import pathlib

import gymnasium
import numpy as np

import harmonav.gym
from harmonav import nav
from harmonav.design import shipped_controllers
from harmonav.nav.plots import write_steps_csv


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--worlds", default="examples", help="world source (harmonav.gym.world_source)")
    ap.add_argument(
        "--seed", type=int, default=13, help="the episode's seed: picks the world (13: environment I)"
    )
    ap.add_argument("--controllers", default="DyHS-HASBA-Pref", help="a shipped configuration")
    ap.add_argument("--out", default="out/03_gym")
    args = ap.parse_args()

    pair = shipped_controllers(args.controllers)
    config = nav.default_config(controllers=pair)  # the pair's dt and v_ref, as harmonav navigate
    env = gymnasium.make(harmonav.gym.ENV_ID, worlds=args.worlds, config=config, step_mode="platform")
    policy = harmonav.gym.PilotPolicy(env, pair)

    obs, info = env.reset(seed=args.seed)
    action = policy.reset(obs, info)
    episode_return, steps = 0.0, 0
    terminated = truncated = False
    while action is not None:
        obs, reward, terminated, truncated, info = env.step(action)
        episode_return += reward
        steps += 1
        action = policy.act(obs, info)
    result = policy.result()
    world = env.unwrapped.world
    env.close()
    pose = info["pose"]
    print(
        f"{world.name} (seed {args.seed}): {result.outcome.name} after {result.time:.1f} s, "
        f"{len(result.steps['t'])} sampling steps in {steps} environment steps, return {episode_return:.2f}, "
        f"final pose ({pose[0]:.3f}, {pose[1]:.3f}, {pose[2]:.3f})"
    )

    # the same world with the Navigator of `harmonav navigate`: the same run
    direct = nav.Navigator(world, pair, nav.default_camera(), config).run()
    assert direct.outcome == result.outcome, (direct.outcome, result.outcome)
    for name, column in direct.steps.items():
        assert np.array_equal(column, result.steps[name]), name
    assert (terminated or truncated) == (result.outcome.name in ("reached_goal", "collision", "timeout"))
    assert np.array_equal(pose, [direct.steps["x"][-1], direct.steps["y"][-1], direct.steps["phi"][-1]])
    print("the same run as harmonav navigate: outcome, every step, final pose")

    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    world.save(str(out / "world.json"))
    pair.save(str(out / "pair.json"))
    write_steps_csv(result, out / "steps.csv")
    summary = {
        "world": world.name,
        "seed": args.seed,
        "outcome": result.outcome.name,
        "sampling_steps": len(result.steps["t"]),
        "environment_steps": steps,
        "return": episode_return,
        "final_pose": [float(v) for v in pose],
        "episode_end": info["outcome"],
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(f"wrote world.json, pair.json, steps.csv and summary.json to {out}/")


if __name__ == "__main__":
    main()
