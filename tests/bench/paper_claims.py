#!/usr/bin/env python3
"""The paper's claims against a summary.csv of `yardsim experiment` over the paper's grid.

    python3 tests/bench/paper_claims.py SUMMARY_CSV

Prints one markdown row per claim: the paper's figure, ours with its 95 % interval, and a
verdict. Throughput differences are between cell means over successful runs; their interval
combines the two cells' intervals as if independent (common random numbers make it, if
anything, narrower). Failure rates are proportions of the cell's runs, with normal intervals
whose variance is Agresti and Caffo's.
The demand levels of a yard are its own, ordered: low, medium, high.
"""
import csv
import math
import sys
from collections import defaultdict

Z = 1.96


def load(path):
    cells = {}
    for row in csv.DictReader(open(path)):
        cells[(row["yard"], int(row["demand"]), row["policy"])] = row
    return cells


def yards_and_demands(cells):
    demands = defaultdict(set)
    for yard, demand, _ in cells:
        demands[yard].add(demand)
    order = {"small": 0, "medium": 1, "large": 2}
    return [(y, sorted(demands[y])) for y in sorted(demands, key=lambda y: (order.get(y, 9), y))]


def throughput(cells, yard, demand, policy):
    row = cells[(yard, demand, policy)]
    return float(row["throughput_window_mean"]), float(row["throughput_window_ci95"])


def failure_rate(cells, yard, demand, policy):
    row = cells[(yard, demand, policy)]
    runs, failures = int(row["runs"]), int(row["failures"])
    # The variance as Agresti and Caffo adjust it (one failure and one success added), so
    # that a cell with no failure still has an interval.
    adjusted = (failures + 1) / (runs + 2)
    return failures / runs, adjusted * (1 - adjusted) / (runs + 2)


def fmt(x, half, unit=""):
    return f"{x:+.2f}{unit} [{x - half:+.2f}, {x + half:+.2f}]"


def throughput_claims(cells, grid):
    diffs = []
    for yard, demands in grid:
        for d in demands:
            (o, co), (i, ci) = throughput(cells, yard, d, "orchestrated"), throughput(cells, yard, d, "isolated")
            diffs.append((f"{yard} {d}", o - i, math.hypot(co, ci)))
    above = sum(1 for _, x, h in diffs if x - h > 0)
    below = sum(1 for _, x, h in diffs if x + h < 0)
    positive = sum(1 for _, x, _ in diffs if x > 0)
    verdict = "agree" if positive == len(diffs) and below == 0 else ("disagree" if below else "partly")
    low = min(diffs, key=lambda t: t[1])
    high = max(diffs, key=lambda t: t[1])
    yield ("Orchestrated throughput above isolated for every yard and demand",
           f"above in {positive} of {len(diffs)} cells, clearly (interval above 0) in {above}, clearly below in "
           f"{below}; from {low[1]:+.2f} ({low[0]}) to {high[1]:+.2f} ({high[0]}) vehicles/h", verdict)
    mean = sum(x for _, x, _ in diffs) / len(diffs)
    half = math.sqrt(sum(h * h for _, _, h in diffs)) / len(diffs)
    if mean - half <= 3.4 <= mean + half:
        verdict = "agree"
    elif mean - half > 0:
        verdict = "agree in sign, " + ("smaller" if mean + half < 3.4 else "larger")
    else:
        verdict = "disagree"
    yield ("+3.4 vehicles/h on average over all cells, successful runs", fmt(mean, half, " vehicles/h"), verdict)


def failure_rise(cells, grid, policy):
    """Mean over yards of failure rate (high demand) - failure rate (medium demand), points."""
    rises, variance = [], 0.0
    for yard, demands in grid:
        (ph, vh), (pm, vm) = failure_rate(cells, yard, demands[-1], policy), failure_rate(cells, yard, demands[1], policy)
        rises.append(ph - pm)
        variance += vh + vm
    return 100 * sum(rises) / len(rises), 100 * Z * math.sqrt(variance) / len(rises), rises, variance


def failure_claims(cells, grid):
    iso, iso_half, iso_rises, iso_var = failure_rise(cells, grid, "isolated")
    orc, orc_half, orc_rises, orc_var = failure_rise(cells, grid, "orchestrated")
    def near(paper, x, half):
        return "agree" if x - half <= paper <= x + half else "disagree"
    yield ("Failures rise at high demand by 33.3 points (isolated)",
           fmt(iso, iso_half, " points") + " (per yard: " + ", ".join(f"{100 * r:+.0f}" for r in iso_rises) + ")",
           near(33.3, iso, iso_half))
    yield ("... and by 4.7 points (orchestrated)",
           fmt(orc, orc_half, " points") + " (per yard: " + ", ".join(f"{100 * r:+.0f}" for r in orc_rises) + ")",
           near(4.7, orc, orc_half))
    gap = iso - orc
    gap_half = 100 * Z * math.sqrt(iso_var + orc_var) / len(grid)
    verdict = "agree" if gap - gap_half > 0 else ("disagree" if gap + gap_half < 0 else "not shown")
    yield ("Orchestration flattens the failure curve (isolated rises more)", fmt(gap, gap_half, " points"), verdict)
    lower, clearly_higher, text = 0, 0, []
    for yard, demands in grid:
        (po, vo), (pi, vi) = failure_rate(cells, yard, demands[-1], "orchestrated"), failure_rate(cells, yard, demands[-1], "isolated")
        half = Z * math.sqrt(vo + vi)
        lower += po < pi
        clearly_higher += po - pi - half > 0
        text.append(f"{yard} {demands[-1]}: {100 * po:.0f} % vs {100 * pi:.0f} %")
    verdict = "agree" if lower == len(grid) else ("disagree" if clearly_higher else "partly")
    yield ("Lower facility failure rate than isolated at high demand levels", "; ".join(text), verdict)


def distance_claim(cells, grid):
    ratios = []
    for yard, demands in grid:
        for d in demands:
            o = float(cells[(yard, d, "orchestrated")]["distance_m"])
            i = float(cells[(yard, d, "isolated")]["distance_m"])
            ratios.append(1 - o / i)
    less = sum(1 for r in ratios if r > 0)
    verdict = "agree" if less == len(ratios) else "partly"
    yield ("Orchestration reduces wasted movement",
           f"orchestrated drives less in {less} of {len(ratios)} cells, {100 * min(ratios):.0f}-{100 * max(ratios):.0f} % less",
           verdict)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    cells = load(sys.argv[1])
    grid = yards_and_demands(cells)
    if any(len(d) < 3 for _, d in grid):
        sys.exit("every yard needs three demand levels")
    print("| claim (paper) | ours (95 % interval) | verdict |")
    print("|---|---|---|")
    for claims in (throughput_claims, failure_claims, distance_claim):
        for claim, ours, verdict in claims(cells, grid):
            print(f"| {claim} | {ours} | **{verdict}** |")


if __name__ == "__main__":
    main()
