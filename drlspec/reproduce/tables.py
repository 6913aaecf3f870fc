"""The thesis tables ``drlspec reproduce`` regenerates: what each reports, row by row.

A row is matched to a shipped spec variant by its ``reference: {table, value}``; a row that no
shipped variant carries is listed with the reason it is not trained (a physical robot, another
simulator, a controller that is not a DRL scheme), never dropped. Variants that name a table
without being in its list of rows are added to it, so a new scheme shows up by itself.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class ThesisRow:
    """One row of a thesis table: the scheme's name there, its value and (where given) its time to threshold."""

    label: str
    value: float | None
    episodes_to_threshold: float | None = None
    not_trained: str = ""
    """Why no shipped spec can train this row (empty: a shipped variant is expected to carry it)."""
    stand_in: str = ""
    """The label of a variant of the table's problem that stands for this row when none carries its value."""


@dataclass(frozen=True)
class Companion:
    """A scheme of the table's problem that the table is checked with, though no thesis row names it."""

    label: str
    why: str


@dataclass(frozen=True)
class ThesisTable:
    """A thesis table: its rows, the problem it reports and the threshold of its time-to-threshold column."""

    id: str
    title: str
    problem: str
    rows: tuple[ThesisRow, ...]
    threshold: float | None = None
    """The level of the table's time-to-threshold column (``None``: the spec's own threshold)."""
    companions: tuple[Companion, ...] = ()
    unit: str = ""
    """What the rows' values count when it is not the spec's performance index (Table 5.2: memory cells)."""
    greedy_test: bool = False
    """The thesis's value is the best run's greedy test (``drlspec evaluate``), run after training."""
    bands: str = ""
    """The bands this table's figures are checked against, in words."""
    notes: tuple[str, ...] = field(default_factory=tuple)


PHYSICAL = "physical-robot experiment (not a simulation)"
SIMROBOT = "SimRobot 3D simulator, which drlspec does not include"
FLC = "fuzzy-logic controller of Leottau et al., not a DRL scheme"

TABLES: dict[str, ThesisTable] = {
    "5.2": ThesisTable(
        "5.2",
        "DRL vs. CRL computational consumption for 3DMC",
        "mountain_car_3d",
        (ThesisRow("DRL-ObsF-Ind", 17496, stand_in="DRL-ObsF-Ind"), ThesisRow("CRL-9a", 26244, stand_in="CRL-9a")),
        unit="memory cells",
        notes=("The rows are memory cells; the schemes are those of Table 5.3 (trained once).",),
        bands="memory cells exactly the thesis's; DRL-ObsF-Ind learns faster than CRL-9a (thesis ratio 1.56)",
    ),
    "5.3": ThesisTable(
        "5.3",
        "3DMC performances (return, higher is better)",
        "mountain_car_3d",
        (
            ThesisRow("DRL-ObsF-CAdec", -190.19),
            ThesisRow("DRL-ObsF-Lenient", -196.00),
            ThesisRow("DRL-ObsF-Ind", -207.35),
            ThesisRow("DRL-ObsF-CAinc", -216.64),
            ThesisRow("DRL-ObsL-CAinc", -186.59),
            ThesisRow("DRL-ObsL-Lenient", -197.12),
            ThesisRow("DRL-ObsL-CAdec", -231.30),
            ThesisRow("DRL-ObsL-Ind", -856.60),
            ThesisRow("CRL-9a", -219.72),
            ThesisRow("CRL-5a", -217.58),
        ),
        bands=(
            "against the original runs (docs/code-facts.md §15): median run ±15 % (not ObsL-Ind), episodes 1–10 "
            "±8 %, stuck runs 0–2 (CRL, ObsF), 0–8 (ObsL-CA/Lenient), 5–15 (ObsL-Ind), each run's first episode "
            "whose 10-episode average reaches −400 within max(2, 2.5·combined SE) episodes"
        ),
    ),
    "5.5": ThesisTable(
        "5.5",
        "Ball-pushing (% goals, higher is better; the thesis reports the best policy's greedy test)",
        "ball_pushing",
        (
            ThesisRow("DRL-CAdec", 76.69),
            ThesisRow("DRL-Lenient", 75.76),
            ThesisRow("DRL-Ind", 75.28),
            ThesisRow("DRL-Hybrid", 73.97),
            ThesisRow("DRL-CAinc", 71.24),
            ThesisRow("CRL", 62.15),
            ThesisRow("DRL-Ind (physical robot)", 68.57, not_trained=PHYSICAL),
            ThesisRow("CRL (physical robot)", 57.14, not_trained=PHYSICAL),
        ),
        companions=(Companion("DRL-Lenient-b0.6", "its original run gives Table 5.5's learning-phase band"),),
        greedy_test=True,
        bands=(
            "learning-phase % goals over the last 10 % within −3…+5 points of the original run (Lenient: the β 0.6 "
            "run; β 0.7 reported), cumulative % at the last episode ±3 points for DRL-Ind and CRL; greedy test reported"
        ),
    ),
    "5.7": ThesisTable(
        "5.7",
        "Ball-dribbling (fitness F %, lower is better; the thesis's value is the last 30 %)",
        "ball_dribbling",
        (
            ThesisRow("DRL+Transfer", 16.36, 356),
            ThesisRow("DRL-Lenient", 17.78, 585),
            ThesisRow("DRL-CAdec", 20.44, 771),
            ThesisRow("DRL-Ind", 23.29, 972),
            ThesisRow("eRL-FLC", 27.67, 61, not_trained=FLC),
            ThesisRow("RL-FLC", 34.40, 47, not_trained=FLC),
            ThesisRow("DRL-CAinc", 61.34),
            ThesisRow("CRL", 34.93, 1419),
        ),
        threshold=35.0,
        bands=(
            "last-10 % F within ±10 % of the original runs (Lenient 17.6, CAdec 20.3, DRL-Ind 22.5) and the ordering "
            "Lenient < CAdec < Ind; DRL+Transfer below DRL-Ind; CAinc and CRL reported (no stored run)"
        ),
    ),
    "5.8": ThesisTable(
        "5.8",
        "SCARA-RTG (steps per episode, lower is better)",
        "scara_rtg",
        (
            ThesisRow("DRL-Lenient", 159.05),
            ThesisRow("DRL-CAinc", 170.70),
            ThesisRow("DRL-Ind", 184.77),
            ThesisRow("DRL-CAdec", 209.57),
        ),
        bands="final steps (last 10 %) within ±20 % of the thesis (which equals the original runs)",
    ),
    "6.3": ThesisTable(
        "6.3",
        "In-walk kicking (% scored goals, higher is better)",
        "inwalk_kicking",
        (
            ThesisRow("DRL+NeASh-SrcHQ", 54.55, 775),
            ThesisRow("DRL+CoSh-SrcHQ", 50.28, 915),
            ThesisRow("DRL+NeASh-SrcLQ", 49.63, 1165),
            ThesisRow("DRL+CoSh-SrcLQ", 45.22, 1592),
            ThesisRow("DRL-Ind", 40.16, 1631),
            ThesisRow("DRL+NeASh (3D)", 58.53, 531, not_trained=SIMROBOT),
            ThesisRow("DRL+CoSh (3D)", 57.02, 688, not_trained=SIMROBOT),
            ThesisRow("DRL-Ind (3D)", 48.16, 1064, not_trained=SIMROBOT),
        ),
        threshold=40.0,
        bands="final % goals within ±8 points of the thesis; DRL+NeASh-SrcHQ's time to 40 % within ±20 % of 775",
    ),
    "6.4": ThesisTable(
        "6.4",
        "Ball-dribbling with transfer (fitness F %, lower is better; thesis: SimRobot 3D simulator)",
        "ball_dribbling",
        (
            ThesisRow("DRL+NeASh", 22.04, 225),
            ThesisRow("DRL+CoSh", 22.40, 267),
            ThesisRow("DRL-Ind", 29.19, 845, stand_in="DRL-Ind"),
            ThesisRow("RL-FLC", 34.40, 51, not_trained=FLC),
        ),
        threshold=30.0,
        bands="each transfer scheme's last-10 % F below DRL-Ind's, and its mean curve below 30 % sooner (issue 8)",
        notes=("The thesis ran these on the SimRobot 3D simulator; drlspec's dribbling world is the 2D one of §5.4.",),
    ),
}
"""Every table ``drlspec reproduce`` knows, by its thesis number."""

VALUE_TOLERANCE = 0.006
"""A spec's reference value matches a thesis row when it is this close (values are given to 2 decimals)."""
