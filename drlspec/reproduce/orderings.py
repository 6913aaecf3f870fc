"""Checks that span a table's schemes: Table 5.2's consumption, the dribbling orderings."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from itertools import pairwise

from drlspec.reproduce.bands import Check, SchemeData, dribbling_last10, time_to

THESIS_TIME_RATIO = 0.97 / 0.62
"""Table 5.2: CRL-9a's learning time over DRL-ObsF-Ind's (0.97 h / 0.62 h)."""


def table_5_2(schemes: Mapping[str, SchemeData], threshold: float | None) -> list[Check]:
    """Memory cells exactly the thesis's, and DRL-ObsF-Ind learning faster than CRL-9a."""
    checks = []
    for label, data in schemes.items():
        cells = data.summary.memory_cells
        thesis = None if data.thesis is None else int(data.thesis)
        checks.append(
            Check(
                f"{label}: memory cells",
                "—" if cells is None else f"{cells:,}",
                "—" if thesis is None else f"thesis {thesis:,}",
                "exact",
                cells == thesis if thesis else None,
            )
        )
    drl, crl = schemes.get("DRL-ObsF-Ind"), schemes.get("CRL-9a")
    if drl and crl and drl.summary.wall_time_s > 0:
        ratio = crl.summary.wall_time_s / drl.summary.wall_time_s
        checks.append(
            Check(
                "CRL-9a / DRL-ObsF-Ind learning time",
                f"{ratio:.2f} ({crl.summary.wall_time_s:.1f} s / {drl.summary.wall_time_s:.1f} s)",
                f"thesis {THESIS_TIME_RATIO:.2f}",
                "> 1 (DRL faster)",
                ratio > 1,
            )
        )
    return checks


def _ordering(schemes: Mapping[str, SchemeData], labels: tuple[str, ...]) -> list[Check]:
    if not all(label in schemes for label in labels):
        return []
    values = [dribbling_last10(schemes[label]) for label in labels]
    holds = all(a < b for a, b in pairwise(values))
    text = " < ".join(f"{label} {value:.1f}" for label, value in zip(labels, values, strict=True))
    return [Check("ordering of last-10 % F", text, "thesis: " + " < ".join(labels), "holds", holds)]


def table_5_7(schemes: Mapping[str, SchemeData], threshold: float | None) -> list[Check]:
    """Lenient < CAdec < Ind, and DRL+Transfer below DRL-Ind."""
    checks = _ordering(schemes, ("DRL-Lenient", "DRL-CAdec", "DRL-Ind"))
    return checks + _ordering(schemes, ("DRL+Transfer", "DRL-Ind"))


def _independent(schemes: Mapping[str, SchemeData]) -> str | None:
    return next((label for label in schemes if label == "DRL-Ind"), None)


def table_6_4(schemes: Mapping[str, SchemeData], threshold: float | None) -> list[Check]:
    """Each transfer scheme below DRL-Ind (last-10 % F) and reaching the threshold sooner."""
    independent = _independent(schemes)
    if independent is None:
        return []
    base = schemes[independent]
    base_final, base_time = dribbling_last10(base), time_to(base, threshold)
    checks = []
    for label, data in schemes.items():
        if label == independent:
            continue
        final, reached = dribbling_last10(data), time_to(data, threshold)
        checks.append(
            Check(
                f"{label}: F below DRL-Ind",
                f"{final:.1f} vs {base_final:.1f}",
                "thesis 22.0 vs 29.2",
                "below",
                final < base_final,
            )
        )
        sooner = reached is not None and (base_time is None or reached < base_time)
        checks.append(
            Check(
                f"{label}: episodes to F < {threshold:g}",
                f"{reached or 'never'} vs {base_time or 'never'}",
                "thesis 225–267 vs 845",
                "sooner",
                sooner,
            )
        )
    return checks


TABLE_CHECKS: dict[str, Callable[[Mapping[str, SchemeData], float | None], list[Check]]] = {
    "5.2": table_5_2,
    "5.7": table_5_7,
    "6.4": table_6_4,
}
"""Per table: the checks across its schemes."""
