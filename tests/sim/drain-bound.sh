#!/bin/bash
# drain-bound.sh BUILD_DIR SOURCE_DIR: tests/bench/drain_bound.py bounds real runs from above
# (a charging-bound preset and a generated yard that loading binds), names the kind that
# binds, and refuses a trace in which a vehicle exits sooner than its own bound allows.
set -euo pipefail
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
yardsim=$build/yardsim/yardsim
bound=$src/tests/bench/drain_bound.py

"$yardsim" run --yard small --demand 100 --policy adaptive --seed 3 --trace "$dir/small.jsonl" >/dev/null
"$yardsim" yard generate --seed 19 --out "$dir/g19.yaml"
"$yardsim" run --yard "$dir/g19.yaml" --demand 60 --policy adaptive --seed 2 --trace "$dir/g19.jsonl" >/dev/null
python3 "$bound" --csv "$dir/small.jsonl" "$dir/g19.jsonl" >"$dir/bound.csv"
python3 - "$dir/bound.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 2, rows
small, g19 = rows
for r in rows:
    drain, best = float(r["drain"]), float(r["best"])
    assert 0 < drain < best, r
assert small["binding"] == "charging" and float(small["table_bound"]) == 14.0, small
assert g19["binding"] == "loading", g19
PY

# A vehicle that exits right after its charge ends beats its bound: the script says so.
python3 - "$dir/small.jsonl" "$dir/doctored.jsonl" <<'PY'
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
end = next(o["t"] for o in lines if o["type"] == "task" and o["kind"] == "charging" and o["event"] == "end")
v = next(o["v"] for o in lines if o["type"] == "task" and o["kind"] == "charging" and o["event"] == "end")
for o in lines:
    if o["type"] == "vehicle" and o["v"] == v and o["status"] == "exited":
        o["t"] = end + 1
with open(sys.argv[2], "w") as f:
    f.writelines(json.dumps(o) + "\n" for o in lines)
PY
if python3 "$bound" "$dir/doctored.jsonl" >"$dir/out" 2>"$dir/err"; then
  echo "drain-bound: a vehicle exiting one tick after its charge was accepted" >&2
  exit 1
fi
grep -q "the bound is wrong" "$dir/err" || { cat "$dir/err" >&2; exit 1; }
echo "drain-bound: ok"
