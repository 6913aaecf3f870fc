"""Train on the kinematic world, test on pymunk: the sim-to-"real" gap per scheme (issue 7).

Usage::

    python benchmarks/world_gap.py [--spec specs/ball_pushing.yaml] [--out results/world_gap/ball_pushing]
                                   [--runs 25] [--episodes N] [--test-episodes 1000] [--variant V ...]

Each scheme of the spec (the spec's world must be ``kinematic``) is trained with ``drlspec run``
into ``--out`` (runs already stored there are read, not retrained; the settings must match), then
the greedy test of ``drlspec evaluate`` runs its best run's policy in both worlds from the same
seeded test starts: ``--world kinematic`` (the thesis's test) and ``--world pymunk`` (the same
spec with contact by collision). The gap is pymunk minus kinematic, in points of the index (for
pushing, % goals over test episodes 10 … N); the thesis asked the same of its physical robot.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from drlspec import api  # noqa: E402  (after the path of a source checkout)
from drlspec.spec.build import load_spec  # noqa: E402


def arguments() -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--spec", default=str(ROOT / "specs" / "ball_pushing.yaml"))
    parser.add_argument("--out", default=None, help="results folder (default results/world_gap/<problem>)")
    parser.add_argument("--runs", type=int, default=25)
    parser.add_argument("--episodes", type=int, default=None, help="training episodes per run (default: the spec's)")
    parser.add_argument("--test-episodes", type=int, default=1000)
    parser.add_argument("--variant", action="append", default=[], help="only these schemes (repeatable)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the greedy test starts")
    parser.add_argument("--jobs", type=int, default=2)
    return parser.parse_args()


def main() -> None:
    args = arguments()
    loaded = load_spec(args.spec)
    variants = args.variant or list(loaded.spec.variants)
    out = Path(args.out or ROOT / "results" / "world_gap" / loaded.spec.problem.name)
    print(
        f"{loaded.spec.problem.name}: {args.runs} runs per scheme, "
        f"greedy test of the best run, {args.test_episodes} episodes"
    )
    rows = []
    for variant in variants:
        started = time.perf_counter()
        api.run(args.spec, [variant], runs=args.runs, episodes=args.episodes, jobs=args.jobs, out=str(out), quiet=True)
        trained = time.perf_counter()
        tests = {
            world: api.evaluate(
                str(out), variant, episodes=args.test_episodes, seed=args.seed, world=world, spec=args.spec
            )
            for world in ("kinematic", "pymunk")
        }
        kinematic, pymunk = tests["kinematic"], tests["pymunk"]
        rows.append((variant, kinematic, pymunk, trained - started, time.perf_counter() - trained))
    better = "higher" if loaded.spec.experiment.performance.higher_is_better else "lower"
    print(
        f"\nindex: {rows[0][1].index}, {better} is better "
        f"(greedy test, episodes {rows[0][1].first_counted}–{args.test_episodes})"
    )
    print(
        "| scheme | run | learning phase | greedy kinematic | greedy pymunk "
        "| gap (pymunk − kinematic) | s train / test |"
    )
    print("|---|---|---|---|---|---|---|")
    for variant, kinematic, pymunk, train_s, test_s in rows:
        print(
            f"| {variant} | {kinematic.run} | {kinematic.learning_index:.1f} | {kinematic.value:.1f} "
            f"| {pymunk.value:.1f} | {pymunk.value - kinematic.value:+.1f} | {train_s:.0f} / {test_s:.0f} |"
        )


if __name__ == "__main__":
    main()
