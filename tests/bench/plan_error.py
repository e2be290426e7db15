#!/usr/bin/env python3
"""The capacity planner against simulation: for every cell of an experiment's summary.csv,
`yardsim plan` for the same yard, demand and policy, and the error of its window and drain
throughput against the simulated means. Prints a Markdown table and the largest errors.

  tests/bench/plan_error.py [--yardsim build/yardsim/yardsim] [--yard-dir DIR] [--min-runs N] [--by-load]
                            OUT/summary.csv [...]

--by-load prints, instead of a row a cell, the mean and largest error by policy and load
(arrival rate over the bound: under 0.7, 0.7 to 1.1, above 1.1); --min-runs leaves out
cells with fewer successful runs (their means are a selection).

A yard with a file DIR/NAME.yaml under --yard-dir is read from it; other yards named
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


def yard_argument(yardsim, name, scratch, yard_dir=None):
    if yard_dir and os.path.exists(os.path.join(yard_dir, name + ".yaml")):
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


def error(predicted, simulated):
    return 100.0 * (predicted - simulated) / simulated


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--yardsim", default="build/yardsim/yardsim")
    parser.add_argument("--yard-dir", help="yard files named after their yards (NAME.yaml), used first")
    parser.add_argument("--min-runs", type=int, default=1)
    parser.add_argument("--by-load", action="store_true")
    parser.add_argument("summaries", nargs="+")
    args = parser.parse_args()
    rows = []
    for path in args.summaries:
        with open(path, newline="") as f:
            rows.extend(csv.DictReader(f))
    worst = {"window": (0.0, ""), "drain": (0.0, "")}
    bands = {}
    if not args.by_load:
        print("| yard | demand | policy | runs ok | window sim | window plan | error | drain sim | drain plan | error |"
              " failures | risk |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as scratch:
        for r in rows:
            runs, failures = int(r["runs"]), int(r["failures"]) + int(r["gridlocks"])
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
            line += [f"{failures}/{runs}", f"{p['failure_risk']:.2f}"]
            if not args.by_load:
                print("| " + " | ".join(line) + " |")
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
