#!/usr/bin/env python3
"""The fastest drain any policy could reach with a run's own arrivals and task times.

  tests/bench/drain_bound.py [--csv] TRACE.jsonl [...]

A run's drain throughput is its exited vehicles over the time from the first arrival to the
last exit. This script bounds that time from below for the run a trace records
(docs/trace-format.md): the same vehicles, arriving when they did, with the task times they
drew (a charge is fixed at arrival; the others as the trace shows them), under any policy and
any routing. Each task kind K is a relaxed scheduling problem on its bays alone: vehicle i
cannot start its K task before r_i, holds a bay for p_i, and cannot exit sooner than q_i after
it ends, with

  r_i = arrival + the shortest drive from the entrance into a K bay
        (for loading: + the vehicle's three other task times, which must all end first),
  q_i = the shortest drive from a K exit to the yard exit
        (for the other kinds: + its loading time and the drive through a loading station,
        since loading comes after every other task).

On c bays, the last exit is then no sooner than max over i of r_i + p_i + q_i, nor than
(sum of p + the c smallest r + the c smallest q) / c: each bay's first vehicle was released
no sooner than one of the c smallest r, and its last one leaves one of the c smallest q
after it. The bound ignores the other kinds' bays, every other vehicle on the road and the
time a bay stands empty between two vehicles, so no run reaches it. Vehicles that never exit
(they failed inspection) are left out, which only loosens the bound.

For each trace the script prints the drain, the bound ("best") and the Table I bound of the
kind that binds (capacity over mean task time), and checks every vehicle against r_i and q_i
(a vehicle that beat its own lower bound would be an error in this script, and stops it).
"""
import argparse
import collections
import heapq
import json
import sys

MEAN_MINUTES = {"charging": 60.0, "inspection": 10.0, "cleaning": 20.0, "loading": 20.0}
TASKS = tuple(MEAN_MINUTES)
STEPS = {">": [(1, 0)], "<": [(-1, 0)], "^": [(0, -1)], "v": [(0, 1)]}
ALL_STEPS = [(1, 0), (-1, 0), (0, -1), (0, 1)]


class Roads:
    """Shortest drives in ticks over the yard's road cells, one-way rules included. A station
    is also a way from its gate to its exit: one tick, plus the task's own time, which the
    bounds count apart (a task starts as the vehicle is in and it stands on the exit at its
    end tick)."""

    def __init__(self, rows, stations):
        self.rows = rows
        self.through = collections.defaultdict(list)
        for s in stations:
            self.through[tuple(s["gate"])].append(tuple(s["exit"]))

    def cell(self, x, y):
        if 0 <= y < len(self.rows) and 0 <= x < len(self.rows[y]):
            return self.rows[y][x]
        return "#"

    def is_road(self, c):
        return c in ".+><^vEX"

    def moves(self, x, y):
        c = self.cell(x, y)
        if c == "X":
            return
        for dx, dy in STEPS.get(c, ALL_STEPS):
            nx, ny = x + dx, y + dy
            b = self.cell(nx, ny)
            if not self.is_road(b) or b == "E":
                continue
            if b in STEPS and STEPS[b][0] == (-dx, -dy):
                continue
            yield nx, ny

    def distances(self, start):
        """Dijkstra over steps and station passages of one tick each."""
        dist = {tuple(start): 0}
        heap = [(0, tuple(start))]
        while heap:
            d, here = heapq.heappop(heap)
            if d > dist[here]:
                continue
            steps = [(there, 1) for there in self.moves(*here)] + [(e, 1) for e in self.through[here]]
            for there, cost in steps:
                if d + cost < dist.get(there, d + cost + 1):
                    dist[there] = d + cost
                    heapq.heappush(heap, (d + cost, there))
        return dist


class Run:
    def __init__(self, path):
        self.path = path
        self.arrival, self.exit, self.tasks = {}, {}, collections.defaultdict(dict)
        with open(path) as f:
            for line in f:
                o = json.loads(line)
                if o["type"] == "header":
                    self.header = o
                elif o["type"] == "vehicle":
                    self.arrival.setdefault(o["v"], o["t"])
                    if o["status"] == "exited":
                        self.exit[o["v"]] = o["t"]
                elif o["type"] == "task" and o["kind"] in MEAN_MINUTES:
                    span = self.tasks[o["v"]].setdefault(o["kind"], [None, None])
                    span[0 if o["event"] == "start" else 1] = o["t"]
        if not hasattr(self, "header") or not self.exit:
            sys.exit(f"{path}: no header or no exit")
        yard = self.header["yard"]
        self.tick_s = self.header["tick_seconds"]
        self.roads = Roads(yard["map"], yard["stations"])
        self.entrance, self.yard_exit = tuple(yard["entrance"]), tuple(yard["exit"])
        self.stations = yard["stations"]
        self.first = min(self.arrival.values())
        self.last = max(self.exit.values())

    def hours(self, ticks):
        return ticks * self.tick_s / 3600.0

    def of_kind(self, kind):
        return [s for s in self.stations if s["kind"] == kind]

    def drive(self, start, goals):
        dist = self.roads.distances(start)
        reached = [dist[tuple(g)] for g in goals if tuple(g) in dist]
        if not reached:
            sys.exit(f"{self.path}: no road from {start} to any of {goals}")
        return min(reached)

    def kind_bound(self, kind):
        """(last exit tick no sooner than, bays) for `kind`'s relaxed problem."""
        bays = sum(s["capacity"] for s in self.of_kind(kind))
        loading = self.of_kind("loading")
        # Entering a bay from its gate takes one tick; so does leaving the yard from X.
        into = self.drive(self.entrance, [s["gate"] for s in self.of_kind(kind)]) + 1
        out = min(self.drive(s["exit"], [self.yard_exit]) for s in self.of_kind(kind)) + 1
        if kind != "loading":
            out = min(self.drive(s["exit"], [l["gate"] for l in loading]) for s in self.of_kind(kind)) + 1
            out += min(self.drive(l["exit"], [self.yard_exit]) for l in loading) + 1
        jobs = []
        for v, exit_tick in self.exit.items():
            spans = self.tasks[v]
            if any(k not in spans or None in spans[k] for k in TASKS):
                sys.exit(f"{self.path}: vehicle {v} exited without four ended tasks")
            dur = {k: spans[k][1] - spans[k][0] for k in TASKS}
            r = self.arrival[v] + into + (sum(dur[k] for k in TASKS if k != "loading") if kind == "loading" else 0)
            q = out + (dur["loading"] if kind != "loading" else 0)
            start, end = spans[kind]
            if start < r or exit_tick - end < q:
                sys.exit(f"{self.path}: vehicle {v} beats its {kind} bound (start {start} < {r} or "
                         f"tail {exit_tick - end} < {q}): the bound is wrong")
            jobs.append((r, dur[kind], q))
        c = min(bays, len(jobs))
        single = max(r + p + q for r, p, q in jobs)
        rs = sorted(r for r, _, _ in jobs)[:c]
        qs = sorted(q for _, _, q in jobs)[:c]
        spread = -(-(sum(p for _, p, _ in jobs) + sum(rs) + sum(qs)) // c)
        return max(single, spread), bays

    def report(self):
        exited = len(self.exit)
        drain = exited / self.hours(self.last - self.first)
        best_tick, binding = max((self.kind_bound(k)[0], k) for k in TASKS)
        best = exited / self.hours(best_tick - self.first)
        table_bound = min(sum(s["capacity"] for s in self.of_kind(k)) * 60.0 / MEAN_MINUTES[k] for k in TASKS)
        return {"trace": self.path, "exited": exited, "drain": drain, "best": best, "binding": binding,
                "table_bound": table_bound, "drain_share": drain / table_bound, "best_share": best / table_bound,
                "of_best": drain / best}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--csv", action="store_true", help="one CSV line per trace, and no summary")
    parser.add_argument("traces", nargs="+")
    args = parser.parse_args()
    rows = [Run(p).report() for p in args.traces]
    keys = ["trace", "exited", "drain", "best", "binding", "table_bound", "drain_share", "best_share", "of_best"]
    if args.csv:
        print(",".join(keys))
        for r in rows:
            print(",".join(f"{r[k]:.4f}" if isinstance(r[k], float) else str(r[k]) for k in keys))
        return
    for r in rows:
        print(f"{r['trace']}: drain {r['drain']:.2f} veh/h, best {r['best']:.2f} ({r['binding']}), "
              f"Table I bound {r['table_bound']:.2f}: drain {r['drain_share']:.3f} of it, best "
              f"{r['best_share']:.3f}; drain {r['of_best']:.3f} of best")
    if len(rows) > 1:
        mean = lambda k: sum(r[k] for r in rows) / len(rows)
        print(f"mean over {len(rows)} runs: drain {mean('drain_share'):.3f} of the Table I bound, best "
              f"{mean('best_share'):.3f} (lowest {min(r['best_share'] for r in rows):.3f}, highest "
              f"{max(r['best_share'] for r in rows):.3f}); drain {mean('of_best'):.3f} of best")


if __name__ == "__main__":
    main()
