"""What ``drlspec tune`` writes: ``TUNE.md`` (the path taken, the decisions, noise), ``tune.json`` and ``path.png``."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from drlspec.experiments.plots import save_figure
from drlspec.experiments.store import write_json
from drlspec.reproduce.document import Block, Bullets, Heading, Image, Paragraph, Table, to_markdown, write_atomic
from drlspec.tune.climb import Climb, Index
from drlspec.tune.evaluate import Estimate


@dataclass(frozen=True)
class Outcome:
    """A finished tuning: where it started and ended, and the optional confirmation batches."""

    title: str
    climb: Climb
    start: Index
    best: Index
    point_name: Any
    """Grid index → the point's name (``alpha=0.3,epsilon=0.01``)."""
    confirmation: dict[str, Estimate]
    """Label (``best``, ``shipped``) → a larger batch of that point."""
    higher_is_better: bool


def _estimate(estimate: Estimate) -> str:
    return f"{estimate.mean:,.2f} ± {estimate.sem:,.2f} ({estimate.runs} runs)"


def noise_summary(climb: Climb) -> str:
    """How often the plain climber (one batch, any improvement) would have been fooled."""
    if climb.options.plain:
        return "Plain climber (the original's rule): every improvement of one batch's mean was accepted."
    plain = [d for d in climb.decisions if d.plain_moves]
    refused = [d for d in plain if not d.accepted]
    reversed_ = [d for d in plain if d.reversed]
    return (
        f"Decisions: {len(climb.decisions)}; the plain climber would have moved {len(plain)} times. "
        f"The noise-aware rule refused {len(refused)} of those moves; in {len(reversed_)} of them re-evaluation "
        f"showed the challenger was not better at all (noise fooled the first batch), and in "
        f"{len(refused) - len(reversed_)} it stayed within the combined standard error."
    )


def path_rows(outcome: Outcome) -> list[tuple[str, ...]]:
    """One row per evaluation: number, point, runs, objective, the incumbent then."""
    rows: list[tuple[str, ...]] = []
    seen: set[Index] = set()
    for evaluation in outcome.climb.evaluations:
        kind = "re-evaluation" if evaluation.point in seen else "new point"
        seen.add(evaluation.point)
        rows.append(
            (
                str(evaluation.number),
                outcome.point_name(evaluation.point),
                kind,
                _estimate(evaluation.estimate),
                outcome.point_name(evaluation.incumbent or evaluation.point),
            )
        )
    return rows


def decision_rows(outcome: Outcome) -> list[tuple[str, ...]]:
    """One row per decision of the climber."""
    return [
        (
            outcome.point_name(d.challenger),
            outcome.point_name(d.incumbent),
            "moved" if d.accepted else "stayed",
            "moves" if d.plain_moves else "stays",
            f"{d.difference:,.2f} vs {d.margin:,.2f}",
            str(d.reevaluations),
        )
        for d in outcome.climb.decisions
    ]


def path_figure(outcome: Outcome) -> Any:
    """The objective of every evaluation (mean ± SE) and the incumbent's value along the way."""
    from matplotlib.figure import Figure

    figure = Figure(figsize=(9, 4.5), dpi=110, layout="constrained")
    axes = figure.subplots()
    evaluations = outcome.climb.evaluations
    numbers = [e.number for e in evaluations]
    axes.errorbar(
        numbers,
        [e.estimate.mean for e in evaluations],
        yerr=[e.estimate.sem for e in evaluations],
        fmt="o",
        markersize=4,
        capsize=2,
        label="evaluation (mean ± SE)",
    )
    incumbent = [outcome.climb.cache[e.incumbent or e.point].mean for e in evaluations]
    axes.step(numbers, incumbent, where="post", color="black", linewidth=1.2, label="incumbent when evaluated")
    for label, estimate in outcome.confirmation.items():
        axes.axhline(estimate.mean, linestyle="--", linewidth=1.0, label=f"{label}: {estimate.runs} runs")
    axes.set_xlabel("evaluation")
    direction = "higher" if outcome.higher_is_better else "lower"
    axes.set_ylabel(f"objective ({direction} is better)")
    axes.set_title(outcome.title, fontsize=9)
    axes.grid(alpha=0.3)
    axes.legend(fontsize=7)
    return figure


def write_report(outcome: Outcome, out: Path) -> Path:
    """Write ``TUNE.md``, ``path.png`` and ``tune.json`` under ``out``; the Markdown file."""
    climb = outcome.climb
    plot = save_figure(path_figure(outcome), out / "path.png")
    start, best = climb.cache[outcome.start], climb.cache[outcome.best]
    facts = [
        f"start {outcome.point_name(outcome.start)}: {_estimate(start)}",
        f"best {outcome.point_name(outcome.best)}: {_estimate(best)}",
        f"{len(climb.evaluations)} evaluations of {climb.options.runs} runs (budget {climb.options.budget}); "
        f"stopped because {climb.stopped}",
    ]
    facts += [f"{label}: {_estimate(e)}" for label, e in outcome.confirmation.items()]
    blocks: list[Block] = [
        Heading(outcome.title, 1),
        Bullets(tuple(facts)),
        Paragraph(noise_summary(climb)),
        Heading("Path", 2),
        Table(("#", "point", "kind", "objective", "incumbent"), tuple(path_rows(outcome))),
        Heading("Decisions", 2),
        Table(
            ("challenger", "incumbent", "noise-aware", "plain would", "better by vs combined SE", "re-evaluations"),
            tuple(decision_rows(outcome)),
        ),
        Image(plot, "objective per evaluation"),
    ]
    markdown = out / "TUNE.md"
    write_atomic(markdown, to_markdown(blocks, out))
    write_json(out / "tune.json", _data(outcome))
    return markdown


def _data(outcome: Outcome) -> dict[str, Any]:
    climb = outcome.climb
    return {
        "best": outcome.point_name(outcome.best),
        "start": outcome.point_name(outcome.start),
        "stopped": climb.stopped,
        "evaluations": [
            {
                "number": e.number,
                "point": outcome.point_name(e.point),
                "runs": e.runs,
                "mean": e.estimate.mean,
                "sem": e.estimate.sem,
            }
            for e in climb.evaluations
        ],
        "confirmation": {k: {"mean": e.mean, "sem": e.sem, "runs": e.runs} for k, e in outcome.confirmation.items()},
    }
