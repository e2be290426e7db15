#!/usr/bin/env python3
"""Where a run's bottleneck bays stood idle, from its trace (docs/trace-format.md).

  tests/bench/bottleneck_idle.py [--kind charging] TRACE.jsonl [...]

The run from its first arrival to its last exit is cut into four phases, and for each the
idle bay-hours of the kind's stations (bays without a task under way) are printed, in hours
per bay:
  fill  until every bay of the kind first has a task under way,
  full  from then to the last task start there,
  tail  from the last task start to the last task end,
  post  from the last task end to the last exit.
"span" is the whole run and "work / bays" the kind's task hours over its bay count: the run's
length had no bay ever been idle.
"""
import argparse
import json
import sys


def read(path, kind):
    tick_s, bays, first, last_exit, tasks = None, 0, None, None, []
    with open(path) as f:
        for line in f:
            o = json.loads(line)
            if o["type"] == "header":
                tick_s = o["tick_seconds"]
                bays = sum(s["capacity"] for s in o["yard"]["stations"] if s["kind"] == kind)
            elif o["type"] == "vehicle":
                first = o["t"] if first is None else first
                if o["status"] == "exited":
                    last_exit = o["t"]
            elif o["type"] == "task" and o["kind"] == kind:
                tasks.append((o["t"], 1 if o["event"] == "start" else -1))
    if tick_s is None or bays == 0 or not tasks or last_exit is None:
        sys.exit(f"{path}: no header, no {kind} station, no {kind} task or no exit")
    return tick_s, bays, first, last_exit, sorted(tasks)


def busy_ticks(tasks, a, b):
    """Bay-ticks with a task under way within [a, b)."""
    n, prev, area = 0, a, 0
    for t, step in tasks:
        if t >= b:
            break
        if t > a:
            area += n * (t - prev)
            prev = t
        n += step
    return area + n * (b - prev)


def report(path, kind):
    tick_s, bays, first, last_exit, tasks = read(path, kind)
    hours = lambda ticks: ticks * tick_s / 3600.0
    n, full_at = 0, None
    for t, step in tasks:
        n += step
        if n == bays and full_at is None:
            full_at = t
    starts = [t for t, step in tasks if step == 1]
    last_end = max(t for t, step in tasks if step == -1)
    work = busy_ticks(tasks, first, last_exit)
    print(f"{path}: {kind}, {bays} bays; span {hours(last_exit - first):.2f} h, work / bays {hours(work) / bays:.2f} h")
    phases = [("fill", first, full_at), ("full", full_at, starts[-1]), ("tail", starts[-1], last_end),
              ("post", last_end, last_exit)]
    for name, a, b in phases:
        if a is None or b is None or b < a:
            print(f"  {name:4s}  -")
            continue
        idle = bays * (b - a) - busy_ticks(tasks, a, b)
        print(f"  {name:4s}  {hours(b - a):5.2f} h long, idle {hours(idle) / bays:.3f} h per bay")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--kind", default="charging")
    parser.add_argument("traces", nargs="+")
    args = parser.parse_args()
    for path in args.traces:
        report(path, args.kind)


if __name__ == "__main__":
    main()
