#!/usr/bin/env python3
"""Checks what readers from outside the project decoded during a live run against the run's
trace (docs/trace-format.md): every VehicleState, Arrival, TaskCompletion and StationStatus a
reader printed must say what the trace says of the same vehicle, station and tick, and two
readers of different vendors must have decoded the same samples field for field.

  outside_check.py TRACE YARD SEED DEMAND POLICY_CODE READER_OUTPUT...
"""
import bisect
import json
import sys
from collections import defaultdict

STATUS = ["waiting_outside", "driving", "at_gate", "in_station", "parked", "exited", "failed_inspection", "stranded"]
TOPICS = ["RunConfig", "Tick", "Arrival", "TaskCompletion", "VehicleState", "StationStatus", "ParticipantStatus"]
NO_STATION = 0xFFFF
IN_BAY = ("in_station", "parked", "failed_inspection")

failures = []


def fail(message):
    failures.append(message)
    if len(failures) <= 20:
        print("outside-check: " + message, file=sys.stderr)


def fields(line):
    topic, _, rest = line.partition(" ")
    return topic, dict(item.split("=", 1) for item in rest.split(" ") if "=" in item)


def load_trace(path):
    """Per vehicle, its trace lines in tick order; task ends; first lines (arrivals)."""
    header = None
    vehicle_lines = defaultdict(list)
    task_ends = set()
    with open(path) as trace:
        for text in trace:
            record = json.loads(text)
            kind = record["type"]
            if kind == "header":
                header = record
            elif kind == "vehicle":
                vehicle_lines[record["v"]].append(record)
            elif kind == "task" and record["event"] == "end":
                task_ends.add((record["v"], record["station"], record["t"]))
    return header, vehicle_lines, task_ends


def state_at(lines, tick):
    """The trace's state of a vehicle at `tick`: its last line at or before it."""
    at = bisect.bisect_right(lines, tick, key=lambda record: record["t"])
    return lines[at - 1] if at else None


def check_reader(path, expected, trace):
    header, vehicle_lines, task_ends = trace
    names = [station["name"] for station in header["yard"]["stations"]]
    capacities = [station["capacity"] for station in header["yard"]["stations"]]
    counts = defaultdict(int)
    decoded = {}  # (topic, key, tick) -> line, for comparing readers
    run_id = None
    final_seen = False
    with open(path) as output:
        for line in output:
            line = line.rstrip("\n")
            topic, f = fields(line)
            counts[topic] += 1
            if topic == "RunConfig":
                run_id = f["run"]
                got = (f["yard"], f["seed"], f["demand"], f["policy"])
                if got != expected:
                    fail(f"{path}: RunConfig says {got}, the run was {expected}")
                continue
            # A host announces itself (tick -1) before it has joined a run.
            joining = topic == "ParticipantStatus" and f["t"] == "-1" and f["run"] == "0"
            if run_id is not None and f.get("run") != run_id and not joining:
                fail(f"{path}: {topic} of another run: {line}")
            if topic == "Tick":
                final_seen = final_seen or f["final"] == "1"
            elif topic == "VehicleState":
                vehicle, tick = int(f["v"]), int(f["t"])
                decoded[(topic, vehicle, tick)] = line
                record = state_at(vehicle_lines.get(vehicle, []), tick)
                if record is None:
                    fail(f"{path}: vehicle {vehicle} is not in the trace at tick {tick}: {line}")
                    continue
                x, y = (int(n) for n in f["cell"].split(","))
                cell = None if (x, y) == (-1, -1) else [x, y]
                station = None if int(f["station"]) == NO_STATION else names[int(f["station"])]
                got = (cell, STATUS[int(f["status"])], station)
                want = (record["cell"], record["status"], record["station"])
                if got != want:
                    fail(f"{path}: vehicle {vehicle} at tick {tick}: decoded {got}, the trace has {want}")
            elif topic == "ParticipantStatus" and int(f["t"]) >= 0:
                # A host's report of a tick it decided. Names hold spaces: the host is its role and range.
                decoded[(topic, f["role"], f["first"], f["last"], int(f["t"]))] = line
            elif topic == "Arrival":
                vehicle, tick = int(f["v"]), int(f["t"])
                lines = vehicle_lines.get(vehicle, [])
                if not lines or lines[0]["t"] != tick:
                    fail(f"{path}: arrival of vehicle {vehicle} at {tick}, the trace has it first at "
                         f"{lines[0]['t'] if lines else 'no tick'}")
            elif topic == "TaskCompletion":
                key = (int(f["v"]), names[int(f["station"])], int(f["t"]))
                if key not in task_ends:
                    fail(f"{path}: no task end in the trace for {key}")
            elif topic == "StationStatus":
                station, tick = int(f["s"]), int(f["t"])
                decoded[(topic, station, tick)] = line
                if int(f["capacity"]) != capacities[station]:
                    fail(f"{path}: station {names[station]} capacity {f['capacity']}, the yard has {capacities[station]}")
                occupants = {int(o.split("@")[0]) for o in f["occupants"].split(";") if o}
                if len(occupants) > capacities[station]:
                    fail(f"{path}: station {names[station]} over capacity at tick {tick}: {line}")
                # A station's status of tick t is its occupancy as tick t opened: the trace's of t - 1.
                inside = {vehicle for vehicle, lines in vehicle_lines.items()
                          if (before := state_at(lines, tick - 1)) and before["status"] in IN_BAY
                          and before["station"] == names[station]}
                if occupants != inside:
                    fail(f"{path}: station {names[station]} at tick {tick} lists {sorted(occupants)}, the trace has "
                         f"{sorted(inside)} inside after tick {tick - 1}")
    for topic in TOPICS:
        if counts[topic] == 0:
            fail(f"{path}: decoded no {topic}")
    if not final_seen:
        fail(f"{path}: never saw the final Tick")
    summary = ", ".join(f"{topic} {counts[topic]}" for topic in TOPICS + ["InspectionFailure"])
    print(f"outside-check: {path}: {summary}")
    return decoded


def main():
    if len(sys.argv) < 7:
        print(__doc__, file=sys.stderr)
        return 2
    trace_path, yard, seed, demand, policy = sys.argv[1:6]
    trace = load_trace(trace_path)
    readers = [check_reader(path, (yard, seed, demand, policy), trace) for path in sys.argv[6:]]
    # Samples both readers decoded must agree in every printed field (paths and plan hashes too).
    first, *others = readers
    for other in others:
        common = first.keys() & other.keys()
        if not common:
            fail("the readers have no sample in common")
        for key in sorted(common):
            if first[key] != other[key]:
                fail(f"the readers decoded {key} differently:\n  {first[key]}\n  {other[key]}")
        print(f"outside-check: {len(common)} vehicle, station and host samples decoded alike by both readers")
    if failures:
        print(f"outside-check: {len(failures)} disagreement(s)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
