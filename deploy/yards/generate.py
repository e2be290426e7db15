#!/usr/bin/env python3
"""Regenerates the preset yard files small/medium/large.yaml.

The presets are comb layouts: eastbound lanes stacked between a northbound column on the
left and a southbound column on the right, and one westbound return lane at the bottom.
Station blocks two bays deep hang off the lanes; a block's gate is the lane cell under (or
over) its upstream end and its exit the lane cell at its downstream end. All roads are one
way, so the isolated baseline can never meet another vehicle head-on. The YAML files are the
source of truth; this script only documents how they were laid out.
"""
import sys

# Per yard: number of eastbound lanes, then for every frontage (0 = above lane 0, 1 = below
# lane 0, 2 = above lane 1, ..., last two = above/below the return lane) the stations on it,
# west to east, as (name, kind, symbol, capacity).
YARDS = {
    "small": (1, [
        [("parking", "parking", "P", 30)],
        [("charging-a", "charging", "C", 7), ("inspection", "inspection", "I", 10)],
        [("cleaning", "cleaning", "W", 10), ("charging-b", "charging", "D", 7)],
        [("loading-a", "loading", "L", 8), ("loading-b", "loading", "M", 8)],
    ]),
    "medium": (2, [
        [("parking-a", "parking", "P", 30)],
        [("charging-a", "charging", "C", 14), ("inspection-a", "inspection", "I", 10)],
        [("cleaning-a", "cleaning", "W", 10), ("inspection-b", "inspection", "J", 10)],
        [("charging-b", "charging", "D", 14), ("cleaning-b", "cleaning", "V", 10)],
        [("loading-a", "loading", "L", 15), ("loading-b", "loading", "M", 15)],
        [("parking-b", "parking", "Q", 30)],
    ]),
    "large": (3, [
        [("parking-a", "parking", "P", 30), ("loading-a", "loading", "L", 17)],
        [("charging-a", "charging", "C", 14), ("inspection-a", "inspection", "I", 10), ("cleaning-a", "cleaning", "W", 10)],
        [("inspection-b", "inspection", "J", 10), ("cleaning-b", "cleaning", "V", 10), ("loading-b", "loading", "M", 17)],
        [("charging-b", "charging", "D", 14), ("inspection-c", "inspection", "K", 10), ("cleaning-c", "cleaning", "U", 10)],
        [("charging-c", "charging", "F", 14), ("inspection-d", "inspection", "N", 10), ("cleaning-d", "cleaning", "T", 10)],
        [("loading-c", "loading", "O", 17), ("loading-d", "loading", "R", 17)],
        [("parking-b", "parking", "Q", 30), ("parking-c", "parking", "S", 30)],
        [],
    ]),
}

DESCRIPTIONS = {
    "small": "Paper Table II, small yard: charging 14, cleaning 10, inspection 10, loading 16, parking 30.",
    "medium": "Paper Table II, medium yard: charging 28, cleaning 20, inspection 20, loading 30, parking 60.",
    "large": "Paper Table II, large yard: charging 42, cleaning 40, inspection 40, loading 68, parking 90.",
}


def width_of(capacity):
    return (capacity + 1) // 2


def build(name):
    lanes, frontages = YARDS[name]
    assert len(frontages) == 2 * lanes + 2
    inner = max(sum(width_of(s[3]) + 1 for s in f) for f in frontages) + 1
    width = inner + 6  # border, column, spacer on each side
    # rows: border, 2 block rows, lane 0, 4 rows, lane 1, ..., return lane, 2 block rows, border
    lane_rows = [3 + 5 * i for i in range(lanes)] + [3 + 5 * lanes]
    height = lane_rows[-1] + (4 if frontages[-1] else 2)
    grid = [["#"] * width for _ in range(height)]
    left, right = 1, width - 2
    for y in range(lane_rows[0], lane_rows[-1] + 1):
        grid[y][left] = "^"
        grid[y][right] = "v"
    for i, y in enumerate(lane_rows[:-1]):
        for x in range(left + 1, right):
            grid[y][x] = ">"
        grid[y][left] = ">" if i == 0 else "."
    bottom = lane_rows[-1]
    for x in range(left + 1, right):
        grid[bottom][x] = "<"
    grid[bottom][left] = "^"
    grid[bottom][right] = "<"
    grid[lane_rows[0]][right] = "v"
    # Entrance on the left border between the last eastbound lane and the return lane feeds
    # the northbound column; the exit on the right border leaves the southbound column.
    entrance_y = lane_rows[-2] + 2
    grid[entrance_y][0] = "E"
    exit_y = lane_rows[0] + 2
    grid[exit_y][width - 1] = "X"
    grid[exit_y][right] = "."
    stations = []
    used_lane_cells = {}  # lane -> x of every gate and exit on it
    for index, frontage in enumerate(frontages):
        lane = index // 2
        above = index % 2 == 0
        lane_y = lane_rows[lane]
        rows = [lane_y - 1, lane_y - 2] if above else [lane_y + 1, lane_y + 2]
        eastbound = lane < lanes
        x = left + 2
        for (sname, kind, symbol, capacity) in frontage:
            w = width_of(capacity)
            used = used_lane_cells.setdefault(lane, set())
            # Gates and exits are one per cell: slide the block east until its two lane
            # cells are free (the other side of the lane may already use them).
            while x in used or x + w - 1 in used:
                x += 1
            used.update({x, x + w - 1})
            bays = []
            for r, y in enumerate(rows):
                for c in range(w):
                    if len(bays) < capacity:
                        grid[y][x + c] = symbol
                        bays.append((x + c, y))
            first, last = x, x + w - 1
            gate = (first, lane_y) if eastbound else (last, lane_y)
            exit_cell = (last, lane_y) if eastbound else (first, lane_y)
            stations.append((sname, kind, symbol, capacity, gate, exit_cell))
            x += w + 1
    return width, height, grid, stations


def main():
    for name in YARDS:
        _, _, grid, stations = build(name)
        out = [f"# Generated by deploy/yards/generate.py; see docs/yard-format.md.",
               f"name: {name}", f"description: \"{DESCRIPTIONS[name]}\"", "map: |"]
        out += ["  " + "".join(row) for row in grid]
        out.append("stations:")
        for (sname, kind, symbol, capacity, gate, exit_cell) in stations:
            out.append(f"  - name: {sname}")
            out.append(f"    kind: {kind}")
            out.append(f"    symbol: {symbol}")
            out.append(f"    capacity: {capacity}")
            out.append(f"    gate: [{gate[0]}, {gate[1]}]")
            out.append(f"    exit: [{exit_cell[0]}, {exit_cell[1]}]")
        path = f"{sys.argv[1] if len(sys.argv) > 1 else '.'}/{name}.yaml"
        with open(path, "w") as f:
            f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
