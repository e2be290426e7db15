#!/usr/bin/env python3
"""The capacity planner against simulation: for every cell of an experiment's summary.csv,
`yardsim plan` for the same yard, demand and policy, and the error of its window and drain
throughput against the simulated means. Prints a Markdown table and the largest errors.

  tests/bench/plan_error.py [--yardsim build/yardsim/yardsim] [--yard-dir DIR] [--min-runs N]
                            [--by-load | --by-risk] OUT/summary.csv [...]

--by-load prints, instead of a row a cell, the mean and largest error by policy and load
(arrival rate over the bound: under 0.7, 0.7 to 1.1, above 1.1); --min-runs leaves out
cells with fewer successful runs (their means are a selection). --by-risk prints instead,
for the policies that can strand a vehicle, the cells by forecast failure risk (under 5 %,
5 to 30 %, 30 to 70 %, above 70 %) with the mean risk and the mean share of runs that
ended in facility failure; it counts every cell, --min-runs aside. The failures column of
a cell's row counts facility failures too; its runs ok leave out gridlocks as well.

A yard with a file DIR/NAME.yaml under a --yard-dir is read from it; other yards named
generated-N are written again with `yardsim yard generate --seed N` (the experiment's
generated:N yards use the generator's defaults). A cell whose runs all failed
has no simulated mean and is listed without errors.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile


def yard_argument(yardsim, name, scratch, yard_dirs=()):
    for yard_dir in yard_dirs or ():
        if os.path.exists(os.path.join(yard_dir, name + ".yaml")):
            return os.path.join(yard_dir, name + ".yaml")
    if not name.startswith("generated-"):
        return name
    path = os.path.join(scratch, name + ".yaml")
    if not os.path.exists(path):
        seed = name[len("generated-"):]
        subprocess.run([yardsim, "yard", "generate", "--seed", seed, "--out", path], check=True)
    return path


def forecast(yardsim, yard, demand, policy):
    out = subprocess.run([yardsim, "plan", "--yard", yard, "--demand", demand, "--policy", policy, "--json"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


RISK_BANDS = ((0.05, "under 5 %"), (0.3, "5 to 30 %"), (0.7, "30 to 70 %"), (float("inf"), "above 70 %"))


def risk_band(risk):
    """The band's index, so that bands sort in order, and its name."""
    return next((i, name) for i, (upper, name) in enumerate(RISK_BANDS) if risk < upper)


def error(predicted, simulated):
    return 100.0 * (predicted - simulated) / simulated


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--yardsim", default="build/yardsim/yardsim")
    parser.add_argument("--yard-dir", action="append",
                        help="yard files named after their yards (NAME.yaml), used first; repeatable")
    parser.add_argument("--min-runs", type=int, default=1)
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--by-load", action="store_true")
    group.add_argument("--by-risk", action="store_true")
    parser.add_argument("summaries", nargs="+")
    args = parser.parse_args()
    rows = []
    for path in args.summaries:
        with open(path, newline="") as f:
            rows.extend(csv.DictReader(f))
    worst = {"window": (0.0, ""), "drain": (0.0, "")}
    bands = {}
    risk_bands = {}
    one_row_a_cell = not (args.by_load or args.by_risk)
    if one_row_a_cell:
        print("| yard | demand | policy | runs ok | window sim | window plan | error | drain sim | drain plan | error |"
              " failures | risk |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as scratch:
        for r in rows:
            # "failures" counts every run that did not complete, the gridlocks among them.
            runs, failures = int(r["runs"]), int(r["failures"])
            facility_failures = failures - int(r["gridlocks"])
            if args.by_risk:
                if r["policy"] in ("isolated", "orchestrated"):
                    p = forecast(args.yardsim, yard_argument(args.yardsim, r["yard"], scratch, args.yard_dir),
                                 r["demand"], r["policy"])
                    risk_bands.setdefault((r["policy"], risk_band(p["failure_risk"])), []).append(
                        (p["failure_risk"], facility_failures / runs))
                continue
            if runs - failures < args.min_runs:
                continue
            p = forecast(args.yardsim, yard_argument(args.yardsim, r["yard"], scratch, args.yard_dir), r["demand"], r["policy"])
            band = "under 0.7" if p["load"] < 0.7 else ("0.7 to 1.1" if p["load"] <= 1.1 else "above 1.1")
            errors = bands.setdefault((r["policy"], band), {"window": [], "drain": []})
            cell = f"{r['yard']} {r['demand']} {r['policy']}"
            line = [r["yard"], r["demand"], r["policy"], str(runs - failures)]
            for key in ("window", "drain"):
                sim = float(r[f"throughput_{key}_mean"])
                plan = p[f"throughput_{key}"]
                if runs == failures or sim <= 0.0:
                    line += ["-", f"{plan:.2f}", "-"]
                    continue
                e = error(plan, sim)
                errors[key].append(e)
                if abs(e) > abs(worst[key][0]):
                    worst[key] = (e, cell)
                line += [f"{sim:.2f} ± {float(r[f'throughput_{key}_ci95']):.2f}", f"{plan:.2f}", f"{e:+.1f} %"]
            line += [f"{facility_failures}/{runs}", f"{p['failure_risk']:.2f}"]
            if one_row_a_cell:
                print("| " + " | ".join(line) + " |")
    if args.by_risk:
        print("| policy | forecast risk | cells | mean risk | facility failures, mean share of runs |")
        print("|---|---|---|---|---|")
        for (policy, band), cells in sorted(risk_bands.items()):
            risks, failed = zip(*cells)
            print(f"| {policy} | {band[1]} | {len(cells)} | {100 * sum(risks) / len(cells):.1f} % "
                  f"| {100 * sum(failed) / len(cells):.1f} % |")
        return 0
    if args.by_load:
        print("| policy | load | cells | window: mean abs error | largest | drain: mean abs error | largest |")
        print("|---|---|---|---|---|---|---|")
        for (policy, band), e in sorted(bands.items()):
            if not e["window"]:
                continue
            cells = [policy, band, str(len(e["window"]))]
            for key in ("window", "drain"):
                cells += [f"{sum(abs(x) for x in e[key]) / len(e[key]):.1f} %", f"{max(e[key], key=abs):+.1f} %"]
            print("| " + " | ".join(cells) + " |")
    print()
    for key, (e, cell) in worst.items():
        print(f"largest {key} error: {e:+.1f} % ({cell})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
