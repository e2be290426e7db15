#!/usr/bin/env python3
"""Holds what yard-view serves, draws and prints to the run's trace, read here on its own
terms (docs/trace-format.md): the state at tick T is each vehicle's last line at or before T.

  view_check.py api TRACE URL T...        /api/state?t=T at each T, /api/yard, /api/run, errors
  view_check.py newest TRACE URL          /api/state without t: the trace's end tick
  view_check.py drawn TRACE PROBE [T]     what the page drew (page_probe.py), at T when given
  view_check.py frame TRACE TEXT T        yard-view --frame T: vehicles and occupied bays
  view_check.py events TRACE EVENTS MIN [--paths]
                                          a saved /api/events stream: at least MIN states, in
                                          tick order, each as the trace has it (some with paths)
"""
import json
import re
import sys
import urllib.error
import urllib.request

failures = []


def fail(message):
    failures.append(message)
    if len(failures) <= 20:
        print("view-check: " + message, file=sys.stderr)


class Trace:
    def __init__(self, path):
        self.changes = {}
        self.end = None
        with open(path) as f:
            self.header = json.loads(f.readline())
            for line in f:
                j = json.loads(line)
                if j["type"] == "vehicle":
                    self.changes.setdefault(j["v"], []).append(j)
                elif j["type"] == "end":
                    self.end = j
        self.yard = self.header["yard"]
        self.bays = {s["name"]: {tuple(b) for b in s["bays"]} for s in self.yard["stations"]}

    def state(self, t):
        vehicles = []
        occupants = {s["name"]: [] for s in self.yard["stations"]}
        for v in sorted(self.changes):
            lines = [c for c in self.changes[v] if c["t"] <= t]
            if not lines:
                continue
            now = lines[-1]
            vehicles.append({"v": v, "cell": now["cell"], "status": now["status"], "station": now["station"]})
            if now["station"] is not None and now["cell"] is not None and tuple(now["cell"]) in self.bays[now["station"]]:
                occupants[now["station"]].append(v)
        exited = sum(1 for v in vehicles if v["status"] == "exited")
        return {"t": t, "vehicles": vehicles, "arrivals": len(vehicles), "exited": exited,
                "stations": [{"name": s["name"], "occupants": occupants[s["name"]]} for s in self.yard["stations"]]}

    def failure(self, t):
        if self.end["failure_tick"] is None or self.end["failure_tick"] > t:
            return None
        return {"result": self.end["result"], "failure_tick": self.end["failure_tick"], "cause": self.end["cause"]}


def compare(what, got, expected, failure):
    for key in ("t", "arrivals", "exited"):
        if got[key] != expected[key]:
            fail(f"{what}: {key} {got[key]}, the trace says {expected[key]}")
    strip = lambda vs: [{k: v[k] for k in ("v", "cell", "status", "station")} for v in vs]
    if strip(got["vehicles"]) != expected["vehicles"]:
        diff = [(a, b) for a, b in zip(strip(got["vehicles"]), expected["vehicles"]) if a != b][:3]
        fail(f"{what}: {len(got['vehicles'])} vehicles against {len(expected['vehicles'])}; first differences {diff}")
    stations = [{"name": s["name"], "occupants": s["occupants"]} for s in got["stations"]]
    if stations != expected["stations"]:
        fail(f"{what}: station occupants differ from the trace's")
    got_failure = got.get("failure")
    if (got_failure is None) != (failure is None):
        fail(f"{what}: failure {got_failure}, the trace says {failure}")
    elif failure is not None:
        for key in ("result", "failure_tick", "cause"):
            if got_failure[key] != failure[key]:
                fail(f"{what}: failure {key} {got_failure[key]!r}, the trace says {failure[key]!r}")
        if not got_failure.get("cells"):
            fail(f"{what}: a failure without the cells where it happened")


def get(url):
    try:
        with urllib.request.urlopen(url, timeout=30) as reply:
            return reply.status, json.loads(reply.read())
    except urllib.error.HTTPError as e:
        return e.code, json.loads(e.read())


def check_api(trace, url, ticks):
    for t in ticks:
        status, body = get(f"{url}/api/state?t={t}")
        if status != 200:
            fail(f"/api/state?t={t}: HTTP {status} {body}")
            continue
        compare(f"/api/state?t={t}", body, trace.state(t), trace.failure(t))
    status, yard = get(url + "/api/yard")
    if yard != trace.yard:
        fail("/api/yard is not the trace header's yard")
    status, run = get(url + "/api/run")
    end = trace.end
    if run["end_tick"] != end["t"] or run["outcome"]["result"] != end["result"] or run["outcome"]["cause"] != end["cause"]:
        fail(f"/api/run says {run['end_tick']} {run['outcome']}, the trace's end line {end}")
    for key in ("seed", "policy", "demand"):
        if run[key] != trace.header[key]:
            fail(f"/api/run {key} {run[key]}, the header's {trace.header[key]}")
    for query, code in ((f"t={end['t'] + 1}", 404), ("t=-1", 404), ("t=12x", 400), ("t=", 400)):
        status, body = get(f"{url}/api/state?{query}")
        if status != code or "error" not in body:
            fail(f"/api/state?{query}: HTTP {status} {body}, expected {code} with an error")
    status, body = get(url + "/no-such-page")
    if status != 404:
        fail(f"/no-such-page: HTTP {status}")


def check_newest(trace, url):
    status, body = get(url + "/api/state")
    if status != 200 or body["t"] != trace.end["t"]:
        fail(f"/api/state without t: HTTP {status}, tick {body.get('t')}, the trace ends at {trace.end['t']}")


def check_drawn(trace, probe_path, t):
    probe = json.load(open(probe_path))
    drawn = probe["drawn"]
    compare(f"the page at tick {drawn['t']}", drawn, trace.state(drawn["t"]), trace.failure(drawn["t"]))
    if t is not None and drawn["t"] != t:
        fail(f"the page drew tick {drawn['t']}, not {t}")
    if probe["tick_text"] != str(drawn["t"]):
        fail(f"the page shows tick {probe['tick_text']!r} but drew {drawn['t']}")


def check_frame(trace, text_path, t):
    rows = open(text_path).read().split("\n")
    state = trace.state(t)
    on_road = 0
    for v in state["vehicles"]:
        if v["cell"] is None:
            continue
        x, y = v["cell"]
        in_bay = v["station"] is not None and tuple(v["cell"]) in trace.bays[v["station"]]
        want = "*" if in_bay else str(v["v"] % 10)
        on_road += 0 if in_bay else 1
        if rows[y][x] not in (want, "!"):
            fail(f"frame at {t}: [{x}, {y}] shows {rows[y][x]!r}, vehicle {v['v']} ({v['status']}) wants {want!r}")
    for s in trace.yard["stations"]:
        taken = {tuple(v["cell"]) for v in state["vehicles"] if v["cell"] is not None}
        for x, y in s["bays"]:
            if (x, y) not in taken and rows[y][x] != trace.yard["map"][y][x]:
                fail(f"frame at {t}: empty bay [{x}, {y}] shows {rows[y][x]!r}")
    status = rows[len(trace.yard["map"])]
    if not status.startswith(f"tick {t} ") or f"arrivals {state['arrivals']} " not in status:
        fail(f"frame at {t}: status line {status!r}")
    print(f"view-check: frame at tick {t}: {on_road} vehicles on the road, {len(state['vehicles'])} arrived")


def check_events(trace, events_path, least, paths):
    states = []
    for line in open(events_path):
        if line.startswith("data: "):
            states.append(json.loads(line[6:])["state"])
    if len(states) < least:
        fail(f"{events_path}: {len(states)} events, expected at least {least}")
    ticks = [s["t"] for s in states]
    if ticks != sorted(ticks):
        fail(f"{events_path}: ticks out of order {ticks[:10]}")
    for s in states:
        compare(f"event at tick {s['t']}", s, trace.state(s["t"]), trace.failure(s["t"]))
    with_paths = sum(1 for s in states if any("path" in v for v in s["vehicles"]))
    if paths and states and with_paths == 0:
        fail(f"{events_path}: no event carries a broadcast path")
    print(f"view-check: {len(states)} events, ticks {ticks[:1]}..{ticks[-1:]}, {with_paths} with paths")


def main():
    kind, trace = sys.argv[1], Trace(sys.argv[2])
    if kind == "api":
        check_api(trace, sys.argv[3], [int(t) for t in sys.argv[4:]])
    elif kind == "newest":
        check_newest(trace, sys.argv[3])
    elif kind == "drawn":
        check_drawn(trace, sys.argv[3], int(sys.argv[4]) if len(sys.argv) > 4 else None)
    elif kind == "frame":
        check_frame(trace, sys.argv[3], int(sys.argv[4]))
    elif kind == "events":
        check_events(trace, sys.argv[3], int(sys.argv[4]), "--paths" in sys.argv)
    else:
        sys.exit(f"view-check: unknown check {kind}")
    if failures:
        sys.exit(f"view-check: {len(failures)} differences")
    print(f"view-check: {kind} matches the trace")


main()
