#!/bin/bash
# processes.sh CASE BUILD_DIR SOURCE_DIR: multi-process runs through deploy/run-local.sh,
# inside the caller's network namespace.
#   equal-<vendor>  the trace of a run in processes equals the in-process trace, both paper
#                   policies (mixed: orchestrated and adaptive)
#   equal-paper     under --model paper, both paper policies over Cyclone DDS: the trace in
#                   processes equals the in-process trace, and differs from model yardmesh's
#   killed          an agent host killed midway: yardsim fails within its tick timeout,
#                   naming the vehicles, and nothing is left running
#   mismatch        an agent started with another seed refuses to run, saying so
#   per-vehicle     every arrival's agent a yard-agent process of its own (run-local
#                   --per-vehicle N --hosts 0), one participant each: the trace equals in-process
#   lossy-<vendor>  10 % of UDP datagrams dropped by nftables: the trace still equals in-process
#                   (each vendor with its deploy/dds/VENDOR-lossy.xml profile)
#   rogue-<vendor>  a hostile participant joins midway: identical trace, every rejection counted
#   stalled-<vendor>  agent host 1's VehicleState reader stops for good at tick 40, and
#                   yardsim's at tick 90 (yard-agent --stall-states-at): each renews its
#                   readers once its peers are past the tick it waits for
#                   (transport::StallWatch), and the trace still equals in-process
#   paced-late      paced at 500x real time, one agent host stalls for 20 ms after 5 % of its
#                   ticks: its vehicles turn stale, everyone plans around them; no collision,
#                   no capacity violation, a valid trace, and the run completes
#   restarted       paced at 500x, agent host 1 of 3 killed with SIGKILL midway and started
#                   again 1 s later: its vehicles are stopped obstacles meanwhile, the new
#                   process takes them over, and the run completes with no collision
#   restarted-two   the same with hosts 1 and 2 of 6 killed at once and both started again
#   stations-restarted  paced at 500x, the yard-station process killed with SIGKILL midway
#                   and started again 2 s later: its stations admit nobody new meanwhile,
#                   the new process carries on from the agreed statuses, and the run completes
#                   with no collision and no capacity violation
#   matrix-<vendor>[-<yard>]  every preset at its middle demand with both policies, or one preset
#                   with the policy the grid gives it (so that ctest's cells cover each vendor
#                   and each preset with both policies at half the time), with 4 agent hosts
#                   over cyclonedds, fastdds or mixed: traces equal in-process
set -euo pipefail
case_name=$1 build=$2 src=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"; pkill -P $$ 2>/dev/null || true' EXIT
export YARD_BIN=$build
stalls() { grep -o '"stalled_ticks":[0-9]*' "$dir/summary.json" | cut -d: -f2; }
# The paced cases: the small yard at 60 in five hours, 11,754 ticks with the drain (53 s at 500x).
paced=(--yard small --demand 60 --policy orchestrated --seed 8)
case $case_name in
  equal-paper)
    # Loaded enough (the small yard at 100 in five hours) that arrivals meet circulating
    # traffic at the entrance, where the two models differ.
    scenario=(--yard small --demand 50 --window 150 --seed 5)
    for wrong in "--model paper --policy adaptive" "--model papers"; do
      # shellcheck disable=SC2086  # two options each
      if "$build/yardsim/yardsim" run "${scenario[@]}" $wrong >/dev/null 2>"$dir/err"; then
        echo "yardsim run $wrong was accepted" >&2
        exit 1
      fi
      grep -q -- "--model" "$dir/err"
    done
    for policy in isolated orchestrated; do
      "$build/yardsim/yardsim" run "${scenario[@]}" --policy $policy --trace "$dir/yardmesh.jsonl" >/dev/null
      "$build/yardsim/yardsim" run "${scenario[@]}" --policy $policy --model paper --trace "$dir/in.jsonl" >/dev/null
      "$src/deploy/run-local.sh" "${scenario[@]}" --policy $policy --model paper --hosts 3 --vendor cyclonedds \
        --trace "$dir/dds.jsonl" --json --logs "$dir/logs" >"$dir/summary.json"
      cmp "$dir/in.jsonl" "$dir/dds.jsonl"
      grep -q '"model":"paper"' "$dir/summary.json"
      if cmp -s <(tail -n +2 "$dir/yardmesh.jsonl") <(tail -n +2 "$dir/in.jsonl"); then
        echo "$policy: model paper gave the trace of model yardmesh; the scenario does not tell them apart" >&2
        exit 1
      fi
      echo "$policy, model paper, over cyclonedds in 5 processes: identical ($(wc -l <"$dir/dds.jsonl") lines)"
    done
    ;;
  equal-*)
    # The arrival rate of the small yard at 60 over a 150-minute window, then the drain: the
    # same load as the five-hour run in about two thirds of its ticks (7,534 against 11,575).
    vendor=${case_name#equal-}
    scenario=(--yard small --demand 30 --window 150 --seed 5)
    policies=(isolated orchestrated)
    # Over both vendors at once the policies that plan together (isolated runs over each
    # vendor on its own).
    [ "$vendor" = mixed ] && policies=(orchestrated adaptive)
    for policy in "${policies[@]}"; do
      "$build/yardsim/yardsim" run "${scenario[@]}" --policy $policy --trace "$dir/in.jsonl" --json >/dev/null
      "$src/deploy/run-local.sh" "${scenario[@]}" --policy $policy --hosts 3 --vendor "$vendor" \
        --trace "$dir/dds.jsonl" --json --logs "$dir/logs" >"$dir/summary.json"
      cmp "$dir/in.jsonl" "$dir/dds.jsonl"
      echo "$policy over $vendor in 5 processes: identical ($(wc -l <"$dir/dds.jsonl") lines, $(stalls) stalled ticks)"
    done
    ;;
  lossy-*)
    # Real packet loss below DDS: nftables drops 10 % of the UDP datagrams leaving any socket
    # of this (private) network namespace. DDS reliability and the lockstep's resending must
    # still give the in-process trace.
    vendor=${case_name#lossy-}
    nft add table inet yard_chaos
    nft add chain inet yard_chaos out '{ type filter hook output priority 0; }'
    nft add rule inet yard_chaos out meta l4proto udp numgen random mod 100 '<' 10 counter drop
    # Fast DDS repairs a loss only after a heartbeat, about 10 ms a tick here: it runs the five-hour
    # window without the drain, with 2 hosts (fewer datagrams a tick, so fewer of them lost).
    scenario=(--yard small --demand 60 --policy orchestrated --seed 8) hosts=3
    if [ "$vendor" = fastdds ]; then
      scenario=(--yard small --demand 40 --policy orchestrated --seed 8 --no-drain) hosts=2
    fi
    "$build/yardsim/yardsim" run "${scenario[@]}" --trace "$dir/in.jsonl" --json >/dev/null
    start=$(date +%s)
    YARD_CYCLONEDDS_PROFILE=$src/deploy/dds/cyclonedds-lossy.xml YARD_FASTDDS_PROFILE=$src/deploy/dds/fastdds-lossy.xml \
      "$src/deploy/run-local.sh" "${scenario[@]}" --hosts $hosts --vendor "$vendor" \
      --trace "$dir/dds.jsonl" --json --logs "$dir/logs" >"$dir/summary.json"
    cmp "$dir/in.jsonl" "$dir/dds.jsonl"
    dropped=$(nft list ruleset | grep -o 'counter packets [0-9]*' | grep -o '[0-9]*$')
    [ "${dropped:-0}" -gt 1000 ] || { echo "nftables dropped only ${dropped:-0} datagrams" >&2; exit 1; }
    echo "orchestrated over $vendor, $dropped UDP datagrams dropped (10 %): identical, $(( $(date +%s) - start )) s, $(stalls) stalled ticks"
    ;;
  rogue-*)
    # A hostile participant (tests/support/rogue.hpp) joins the live run at tick 20 and sends
    # forged and malformed samples every tick: the trace must still equal in-process, and
    # the participants' counters must show every reason of rejection.
    vendor=${case_name#rogue-}
    "$build/yardsim/yardsim" run --yard small --demand 60 --policy orchestrated --seed 5 --trace "$dir/in.jsonl" --json >/dev/null
    "$build/tests/yard-rogue" --yard small --after-tick 20 --transport cyclonedds \
      --profile "$src/deploy/dds/cyclonedds-loopback.xml" >"$dir/rogue.json" 2>"$dir/rogue.err" &
    rogue=$!
    "$src/deploy/run-local.sh" --yard small --demand 60 --policy orchestrated --seed 5 --hosts 3 --vendor "$vendor" \
      --trace "$dir/dds.jsonl" --json --logs "$dir/logs" >"$dir/summary.json"
    wait $rogue || { cat "$dir/rogue.err"; exit 1; }
    cmp "$dir/in.jsonl" "$dir/dds.jsonl"
    python3 - "$dir" <<'PY'
import glob, json, re, sys
d = sys.argv[1]
summary = json.load(open(d + "/summary.json"))
sent = json.load(open(d + "/rogue.json"))
reasons = {k: v for k, v in summary["rejected"].items() if k != "total"}
for log in glob.glob(d + "/logs/*.log"):
    for line in open(log):
        m = re.search(r"dropped samples: (.*)$", line.strip())
        if m and m.group(1) != "none":
            for part in m.group(1).split(", "):
                name, count = part.rsplit(" ", 1)
                reasons[name] = reasons.get(name, 0) + int(count)
expected = ["wrong_run", "wrong_sender", "conflicting_claim", "unknown_vehicle", "unknown_station", "cell_off_grid",
            "cell_not_road", "impossible_move", "bad_path", "out_of_range", "from_the_future"]
print("rogue sent", sent)
print("dropped", reasons)
assert summary["collisions"] == 0 and summary["capacity_violations"] == 0, summary
missing = [r for r in expected if reasons.get(r, 0) == 0]
assert not missing, "no rejection counted for " + ", ".join(missing)
PY
    ;;
  stalled-*)
    vendor=${case_name#stalled-}
    scenario=(--yard small --demand 30 --window 60 --seed 5 --policy orchestrated)
    "$build/yardsim/yardsim" run "${scenario[@]}" --trace "$dir/in.jsonl" >/dev/null
    "$src/deploy/run-local.sh" "${scenario[@]}" --hosts 3 --vendor "$vendor" --trace "$dir/dds.jsonl" --json \
      --logs "$dir/logs" --faults-of host-1 "--stall-states-at 40" --faults-of yardsim "--stall-states-at 90" \
      >"$dir/summary.json"
    cmp "$dir/in.jsonl" "$dir/dds.jsonl"
    grep -h "opened its readers again" "$dir/logs/agent-1.log" "$dir/logs/yardsim.log"
    for log in agent-1 yardsim; do
      grep -q "opened its readers again" "$dir/logs/$log.log" || { echo "$log never renewed its readers" >&2; exit 1; }
    done
    echo "two readers stalled for good over $vendor: renewed, identical trace"
    ;;
  paced-late)
    # Over Cyclone DDS: with a Fast DDS host a lockstep tick takes 3.4-3.6 ms on average on 2
    # cores (1.5 ms over Cyclone alone), too close to the 4.5 ms of 500x. A host that falls behind that way stays behind, its vehicles hold
    # for good and the yard gridlocks (docs/reliability.md, "A host that falls behind").
    start=$(date +%s)
    "$src/deploy/run-local.sh" "${paced[@]}" --hosts 3 --vendor cyclonedds \
      --pace 500 --slow "0.05 20" --trace "$dir/paced.jsonl" --json --logs "$dir/logs" >"$dir/summary.json"
    "$build/tests/trace-check" "$dir/paced.jsonl"
    grep -h "stalled .* time(s)" "$dir/logs/agent-0.log"
    python3 - "$dir/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print({k: s[k] for k in ("result", "arrivals", "exited", "throughput_window", "stale_vehicle_ticks", "collisions",
                         "capacity_violations", "illegal_moves")})
assert s["result"] == "completed", s["result"]
assert s["collisions"] == 0 and s["capacity_violations"] == 0 and s["illegal_moves"] == 0, s
assert s["stale_vehicle_ticks"] > 1000, "the slow host was hardly ever late: " + str(s["stale_vehicle_ticks"])
assert s["exited"] + s["failed_inspections"] == s["arrivals"], s
PY
    echo "paced with a late host: safe, $(( $(date +%s) - start )) s"
    ;;
  restarted|restarted-two)
    # restarted: host 1 of 3 killed and started again. restarted-two: hosts 1 and 2 of 6 at
    # the same moment (vehicles 9-17 and 18-26; ids arrive in order, and 18 s in both have
    # vehicles in the yard), so that each restarted host takes over vehicles while those of
    # the other are still stopped.
    if [ "$case_name" = restarted ]; then hosts=3 killed_hosts="1"; else hosts=6 killed_hosts="1 2"; fi
    start=$(date +%s)
    YARD_STOP_AFTER=1 "$src/deploy/run-local.sh" "${paced[@]}" --hosts $hosts \
      --pace 500 --trace "$dir/paced.jsonl" --json --logs "$dir/logs" >"$dir/summary.json" &
    launcher=$!
    sleep 18
    # Only this test's hosts: other tests run in parallel, in other namespaces but not other
    # process trees.
    for h in $killed_hosts; do pkill -KILL -P "$launcher" -f "yard-agent.*--host $h/$hosts"; done
    echo "killed agent host(s) $killed_hosts of $hosts at $(( $(date +%s) - start )) s"
    # Down for 5 s (1,120 ticks at 500x), longer than the 805 ticks (30 min of yard time)
    # without a road move that make a gridlock: while its vehicles are stopped they block the
    # one-way loop, and the world counts no gridlock time until they are heard from again,
    # however long the new process takes to join. 500x, not faster, so that a loaded CI
    # machine keeps up with the clock.
    sleep 5
    restarted=""
    for h in $killed_hosts; do
      "$build/agent/yard-agent" --yard small --host $h/$hosts --policy orchestrated --seed 8 --transport cyclonedds \
        --profile "$src/deploy/dds/cyclonedds-loopback.xml" 2>"$dir/restarted-$h.log" &
      restarted="$restarted $!"
    done
    echo "restarted at $(( $(date +%s) - start )) s"
    wait $launcher || { tail -n 5 "$dir"/logs/*.log "$dir"/restarted-*.log; exit 1; }
    for pid in $restarted; do wait $pid || { cat "$dir"/restarted-*.log; exit 1; }; done
    grep -h "taking over\|took over\|run over" "$dir"/restarted-*.log
    for h in $killed_hosts; do
      grep -q "took over [1-9][0-9]* vehicle" "$dir/restarted-$h.log" ||
        { echo "restarted host $h took over no vehicle: was it killed with none in the yard?" >&2; exit 1; }
    done
    "$build/tests/trace-check" "$dir/paced.jsonl"
    python3 - "$dir/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print({k: s.get(k) for k in ("result", "arrivals", "exited", "stopped_vehicles", "recovered_vehicles", "collisions",
                             "capacity_violations", "illegal_moves", "incidents")})
assert s["result"] == "completed", s["result"]
assert s["collisions"] == 0 and s["capacity_violations"] == 0 and s["illegal_moves"] == 0, s
assert s["stopped_vehicles"] > 0, "nothing was stopped: were the hosts killed with vehicles in the yard?"
assert s["recovered_vehicles"] == s["stopped_vehicles"], "not every stopped vehicle was taken over again"
assert s["exited"] + s["failed_inspections"] == s["arrivals"], s
PY
    echo "killed and restarted: safe and recovered, $(( $(date +%s) - start )) s"
    ;;
  stations-restarted)
    start=$(date +%s)
    YARD_STOP_AFTER=1 "$src/deploy/run-local.sh" "${paced[@]}" --hosts 2 \
      --pace 500 --trace "$dir/paced.jsonl" --json --logs "$dir/logs" >"$dir/summary.json" &
    launcher=$!
    sleep 18
    pkill -KILL -P "$launcher" -f "yard-station"
    echo "killed the stations host at $(( $(date +%s) - start )) s"
    # Down for 2 s (448 ticks at 500x), longer than --stop-after 1: yardsim declares every
    # station stopped and publishes the statuses everyone last agreed on, which the new
    # process carries on from. No gridlock time counts while the stations are stopped.
    sleep 2
    "$build/station/yard-station" --yard small --all --transport cyclonedds \
      --profile "$src/deploy/dds/cyclonedds-loopback.xml" 2>"$dir/restarted.log" &
    restarted=$!
    echo "restarted it at $(( $(date +%s) - start )) s"
    wait $launcher || { tail -n 5 "$dir"/logs/*.log "$dir/restarted.log"; exit 1; }
    wait $restarted || { cat "$dir/restarted.log"; exit 1; }
    grep -h "under way\|run over" "$dir/restarted.log"
    "$build/tests/trace-check" "$dir/paced.jsonl"
    python3 - "$dir/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print({k: s.get(k) for k in ("result", "arrivals", "exited", "stale_station_ticks", "behind_resends", "stopped_stations",
                             "recovered_stations", "collisions", "capacity_violations", "illegal_moves", "incidents")})
assert s["result"] == "completed", s["result"]
assert s["collisions"] == 0 and s["capacity_violations"] == 0 and s["illegal_moves"] == 0, s
assert s["stopped_stations"] == 7, "every station of the small yard should have been stopped"
assert s["recovered_stations"] == s["stopped_stations"], "not every stopped station came back"
assert s["exited"] + s["failed_inspections"] == s["arrivals"], s
PY
    echo "stations killed and restarted: safe and recovered, $(( $(date +%s) - start )) s"
    ;;
  matrix-*)
    # matrix-VENDOR or matrix-VENDOR-YARD (one preset only, so that ctest spreads the work).
    vendor=${case_name#matrix-} only=""
    case $vendor in *-*) only=${vendor#*-} vendor=${vendor%%-*} ;; esac
    policies=(isolated orchestrated) vendor_index=0
    case $vendor in fastdds) vendor_index=1 ;; mixed) vendor_index=2 ;; esac
    yard_index=0
    for spec in small:80 medium:160 large:225; do
      yard=${spec%:*} demand=${spec#*:}
      yard_index=$((yard_index + 1))
      [ -z "$only" ] || [ "$only" = "$yard" ] || continue
      cell=("${policies[@]}")
      [ -z "$only" ] || cell=("${policies[$(( (vendor_index + yard_index) % 2 ))]}")
      for policy in "${cell[@]}"; do
        "$build/yardsim/yardsim" run --yard $yard --demand $demand --policy $policy --seed 3 --trace "$dir/in.jsonl" --json >/dev/null
        start=$(date +%s)
        "$src/deploy/run-local.sh" --yard $yard --demand $demand --policy $policy --seed 3 --hosts 4 --vendor $vendor \
          --trace "$dir/dds.jsonl" --json --logs "$dir/logs" >"$dir/summary.json"
        cmp "$dir/in.jsonl" "$dir/dds.jsonl"
        echo "$yard $demand $policy over $vendor: identical, $(( $(date +%s) - start )) s, $(stalls) stalled ticks"
      done
    done
    ;;
  killed)
    start=$(date +%s)
    YARD_TICK_TIMEOUT=5 "$src/deploy/run-local.sh" --yard medium --demand 160 --seed 2 --hosts 2 --logs "$dir/logs" \
      >"$dir/out" 2>"$dir/err" &
    launcher=$!
    # Only this test's processes (children of its launcher): other tests run in parallel.
    for _ in $(seq 100); do pgrep -P "$launcher" -f "yard-agent.*--host 1/2" >/dev/null && break; sleep 0.1; done
    sleep 2
    children=$(pgrep -P "$launcher" | tr '\n' ' ')
    pkill -KILL -P "$launcher" -f "yard-agent.*--host 1/2"
    status=0
    wait $launcher || status=$?
    elapsed=$(( $(date +%s) - start ))
    cat "$dir/logs/yardsim.log"
    [ $status -ne 0 ] || { echo "yardsim did not fail" >&2; exit 1; }
    grep -q "no word from vehicles 88-175" "$dir/logs/yardsim.log" || { echo "no clear message" >&2; exit 1; }
    [ $elapsed -lt 60 ] || { echo "took $elapsed s" >&2; exit 1; }
    for pid in $children; do
      if kill -0 "$pid" 2>/dev/null; then echo "process $pid left: $(tr '\0' ' ' </proc/$pid/cmdline)" >&2; exit 1; fi
    done
    echo "failed after $elapsed s as it should"
    ;;
  per-vehicle)
    scenario=(--yard small --demand 20 --seed 3 --policy orchestrated)
    "$build/yardsim/yardsim" run "${scenario[@]}" --trace "$dir/in.jsonl" --json >"$dir/in.json"
    arrivals=$(grep -o '"arrivals":[0-9]*' "$dir/in.json" | cut -d: -f2)
    "$src/deploy/run-local.sh" "${scenario[@]}" --per-vehicle "$arrivals" --hosts 0 --trace "$dir/dds.jsonl" --json \
      --logs "$dir/logs" >"$dir/summary.json"
    cmp "$dir/dds.jsonl" "$dir/in.jsonl"
    grep -q "\"hosts_joined\":$((arrivals + 1))," "$dir/summary.json" || { cat "$dir/summary.json"; exit 1; }
    # Each vehicle's own process served it, and no other, and ended by itself once it had left;
    # the first had ended before the last started (processes come and go with their vehicles).
    for ((v = 0; v < arrivals; v++)); do
      grep -q "serving vehicles $v-$v\$" "$dir/logs/vehicle-$v.log"
      grep -q "run over" "$dir/logs/vehicle-$v.log" || { echo "vehicle $v's agent did not end by itself" >&2; exit 1; }
    done
    first_end=$(grep "run over" "$dir/logs/vehicle-0.log" | cut -c2-24)
    last_start=$(head -n 1 "$dir/logs/vehicle-$((arrivals - 1)).log" | cut -c2-24)
    [[ $first_end < $last_start ]] || { echo "vehicle 0 ended at $first_end, after the last began ($last_start)" >&2; exit 1; }
    echo "$arrivals vehicles, each in a yard-agent of its own, over cyclonedds: identical ($(wc -l <"$dir/dds.jsonl") lines)"
    # Some vehicles with processes of their own, the rest on one host.
    "$src/deploy/run-local.sh" "${scenario[@]}" --per-vehicle 6 --hosts 1 --trace "$dir/mixed.jsonl" --json \
      --logs "$dir/logs-mixed" >"$dir/mixed.json"
    cmp "$dir/mixed.jsonl" "$dir/in.jsonl"
    grep -q '"hosts_joined":8,' "$dir/mixed.json" || { cat "$dir/mixed.json"; exit 1; }
    echo "6 vehicles in processes of their own, the other $((arrivals - 6)) on one host: identical"
    # Odd vehicle ids over Fast DDS, the rest of the yard over Cyclone DDS.
    "$src/deploy/run-local.sh" "${scenario[@]}" --vendor mixed --per-vehicle "$arrivals" --hosts 0 \
      --trace "$dir/vendors.jsonl" --json --logs "$dir/logs-vendors" >/dev/null
    cmp "$dir/vendors.jsonl" "$dir/in.jsonl"
    grep -q "fastdds domain" "$dir/logs-vendors/vehicle-1.log" || { head -3 "$dir/logs-vendors/vehicle-1.log"; exit 1; }
    echo "the same with the odd vehicles' agents over fastdds: identical"
    ;;
  mismatch)
    "$build/yardsim/yardsim" run --yard small --demand 60 --seed 1 --transport cyclonedds \
      --profile "$src/deploy/dds/cyclonedds-loopback.xml" --external 2 --start-timeout 20 >/dev/null 2>&1 &
    world=$!
    status=0
    "$build/agent/yard-agent" --yard small --host 0/1 --seed 2 --transport cyclonedds \
      --profile "$src/deploy/dds/cyclonedds-loopback.xml" 2>"$dir/err" || status=$?
    kill $world 2>/dev/null || true
    cat "$dir/err"
    [ $status -eq 2 ] && grep -q "seed: the run uses 1, this process 2" "$dir/err"
    # Other policy parameters: the station host refuses too, and says what it runs with.
    printf 'priority:\n  trust: 3\n' >"$dir/policy.yaml"
    "$build/yardsim/yardsim" run --yard small --demand 60 --seed 1 --transport cyclonedds \
      --profile "$src/deploy/dds/cyclonedds-loopback.xml" --external 2 --start-timeout 20 >/dev/null 2>&1 &
    world=$!
    status=0
    "$build/station/yard-station" --yard small --all --policy-file "$dir/policy.yaml" --transport cyclonedds \
      --profile "$src/deploy/dds/cyclonedds-loopback.xml" 2>"$dir/err" || status=$?
    kill $world 2>/dev/null || true
    cat "$dir/err"
    [ $status -eq 2 ] && grep -q "policy parameters: the run's digest .*priority 60/20/5/3" "$dir/err"
    ;;
  *) echo "unknown case $case_name" >&2; exit 2 ;;
esac
