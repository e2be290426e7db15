#!/usr/bin/env python3
"""How far a run's last tasks at a kind ended from a balanced schedule of them, from its trace
(docs/trace-format.md).

  tests/bench/charging_balance.py [--kind charging] [--window-minutes 300] TRACE.jsonl [...]

At the end of the arrival window every task still to start at the kind is known (a charge's
length is the vehicle's need; for the other kinds the trace's own task times are used, which
no policy knows ahead). The script takes the bays as they were then (each busy until its task
under way ends) and the tasks started after, with the lengths they had in the run, and prints
in hours after the window's end:
  work    the tasks' bay-hours over the bays (with the busy bays' remainders): no schedule
          of them ends sooner;
  lpt     longest first, each on the bay that frees first;
  better  that schedule improved by moving or swapping tasks out of the bay that ends last
          while it ends sooner (a balanced schedule the policy could have followed);
  run     when the run's last such task ended.
Driving to a bay and switching vehicles are left out, so "better" is a bound on what a better
order alone could give, not a forecast.
"""

import argparse
import heapq
import json
import sys


def read(path, kind):
    tick_s, bays, starts, spans = None, 0, {}, []
    with open(path) as f:
        for line in f:
            o = json.loads(line)
            if o["type"] == "header":
                tick_s = o["tick_seconds"]
                bays = sum(s["capacity"] for s in o["yard"]["stations"] if s["kind"] == kind)
            elif o["type"] == "task" and o["kind"] == kind:
                if o["event"] == "start":
                    starts[o["v"]] = o["t"]
                elif o["v"] in starts:
                    spans.append((starts.pop(o["v"]), o["t"]))
    if tick_s is None or bays == 0 or not spans:
        sys.exit(f"{path}: no header, no {kind} station or no {kind} task")
    return tick_s, bays, spans


def longest_first(free_at, tasks):
    """Per bay, the tasks longest first puts on it, and each bay's end."""
    heap = [(t, b) for b, t in enumerate(free_at)]
    heapq.heapify(heap)
    on = [[] for _ in free_at]
    end = list(free_at)
    for task in sorted(tasks, reverse=True):
        t, b = heapq.heappop(heap)
        on[b].append(task)
        end[b] = t + task
        heapq.heappush(heap, (end[b], b))
    return on, end


def improve(on, end, rounds=10000):
    """Moves or swaps a task out of the bay that ends last while that makes it end sooner."""
    for _ in range(rounds):
        last = max(range(len(end)), key=lambda b: end[b])
        step = None
        for other in sorted(range(len(end)), key=lambda b: end[b]):
            if other == last:
                continue
            for a in on[last]:
                if end[other] + a < end[last]:
                    step = (other, a, None)
                    break
                swap = next((b for b in on[other] if b < a and end[other] - b + a < end[last]), None)
                if swap is not None:
                    step = (other, a, swap)
                    break
            if step:
                break
        if step is None:
            return max(end)
        other, a, b = step
        on[last].remove(a)
        on[other].append(a)
        end[last] -= a
        end[other] += a
        if b is not None:
            on[other].remove(b)
            on[last].append(b)
            end[other] -= b
            end[last] += b
    return max(end)


def report(path, kind, window_minutes):
    tick_s, bays, spans = read(path, kind)
    w = round(window_minutes * 60.0 / tick_s)
    busy = [e for s, e in spans if s <= w < e]
    tasks = [e - s for s, e in spans if s > w]
    free_at = [max(w, e) for e in busy] + [w] * (bays - len(busy))
    hours = lambda ticks: ticks * tick_s / 3600.0
    work = (sum(tasks) + sum(e - w for e in busy)) / bays
    on, end = longest_first(free_at, tasks)
    lpt = max(end)
    better = improve(on, end)
    run = max(e for s, e in spans)
    print(f"{path}: {kind}, {bays} bays, {len(tasks)} tasks started after the window; hours after it: "
          f"work {hours(work):.2f}, lpt {hours(lpt - w):.2f}, better {hours(better - w):.2f}, run {hours(run - w):.2f}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--kind", default="charging")
    parser.add_argument("--window-minutes", type=float, default=300.0)
    parser.add_argument("traces", nargs="+")
    args = parser.parse_args()
    for path in args.traces:
        report(path, args.kind, args.window_minutes)


if __name__ == "__main__":
    main()
