#!/bin/bash
# secure.sh CASE BUILD_DIR SOURCE_DIR: DDS Security (deploy/security/make-pki.sh) on runs of
# separate processes through deploy/run-local.sh --security, inside the caller's network
# namespace.
#   equal-<vendor>      a secured run equals the in-process trace (Fast DDS: also a secured run
#                       of every participant in one process)
#   intruders-<vendor>  while a secured run goes on: a participant with no certificate and one
#                       certified by another CA forge samples for 20 s and hear nobody; one with
#                       an expired certificate and a certified vehicle host that opens the
#                       world's writers are refused; the monitor identity reads the run to its
#                       end from every participant (joining again if some participant never
#                       matched it) and is refused writers. The trace equals in-process and no participant
#                       dropped a single sample (none of the forgeries arrived); every tool's
#                       standard output holds its JSON alone (vendor logs go to standard error).
#   mixed               a secured yard over both vendors is refused at start, saying why; a
#                       Fast DDS host started by hand beside a Cyclone DDS world makes both give
#                       up with the reason
#   lossy-cyclonedds    secured, with nftables dropping 10 % of UDP datagrams: the trace still
#                       equals in-process
#   rejoin-fastdds      host 0 starts alone and, matched by nobody for 10 s, joins the domain
#                       again with its GUID (transport::DiscoveryWatch); the others start then,
#                       and the run equals in-process
#   world-rejoin-fastdds  yardsim hears nothing from the stations host from tick 40 until it
#                       joins the domain again (--cut-stations-at): it renews its readers twice in vain,
#                       rejoins, publishes RunConfig anew, and the run equals in-process
set -euo pipefail
case_name=$1 build=$2 src=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"; pkill -P $$ 2>/dev/null || true' EXIT
export YARD_BIN=$build
"$src/deploy/security/make-pki.sh" "$dir/pki" --hosts 3 >/dev/null
# The small yard's arrival rate over 150 minutes and the drain (7,534 ticks). The other secured
# Fast DDS yards get the same rate over 100 minutes without the drain (2,683 ticks, about 7 s at
# 2.6 ms a secured tick here); one with intruders must outlast the monitor's 10 s of hearing
# less than the run before it joins again (transport::DiscoveryWatch), so it runs the whole.
scenario=(--yard small --demand 30 --window 150 --seed 5 --policy orchestrated)
case $case_name in equal-fastdds | rejoin-fastdds | world-rejoin-fastdds) scenario=(--yard small --demand 20 --window 100 --no-drain --seed 5 --policy orchestrated) ;; esac
in_process() { "$build/yardsim/yardsim" run "${scenario[@]}" --trace "$dir/in.jsonl" --json >/dev/null; }
secured_run() {  # VENDOR [run-local options]: the secured run's trace in dds.jsonl
  local vendor=$1
  shift
  "$src/deploy/run-local.sh" "${scenario[@]}" --hosts 3 --vendor "$vendor" --security "$dir/pki" \
    --trace "$dir/dds.jsonl" --json --logs "$dir/logs" "$@" >"$dir/summary.json"
}
profile_of() { echo "$src/deploy/dds/$1-loopback.xml"; }
rogue() {  # NAME VENDOR [yard-rogue options]: in the background, its output in NAME.json/.err
  local name=$1 vendor=$2
  shift 2
  "$build/tests/yard-rogue" --yard small --transport "$vendor" --profile "$(profile_of "$vendor")" \
    --join-timeout 60 "$@" >"$dir/$name.json" 2>"$dir/$name.err" &
}
# The rogue NAME heard no participant (the JSON it printed says 0 senders).
heard_nobody() {
  grep -q '"senders_heard":0' "$dir/$1.json" || { echo "$1 heard the run:" >&2; cat "$dir/$1.json" "$dir/$1.err" >&2; exit 1; }
}
# The rogue NAME was refused: it exited 1 and its error matches PATTERN.
refused() {
  local name=$1 pattern=$2 pid=$3
  if wait "$pid"; then echo "$name was not refused:" >&2; cat "$dir/$name.json" >&2; exit 1; fi
  grep -Eq "$pattern" "$dir/$name.err" || { echo "$name failed otherwise:" >&2; cat "$dir/$name.err" >&2; exit 1; }
  echo "$name refused: $(grep -Eo "$pattern.*" "$dir/$name.err" | head -1 | cut -c1-160)"
}
# No participant dropped any sample: yardsim's summary and every host's last log line.
nothing_dropped() {
  python3 - "$dir" <<'PY'
import glob, json, sys
d = sys.argv[1]
summary = json.load(open(d + "/summary.json"))
assert summary["rejected"]["total"] == 0, summary["rejected"]
for log in glob.glob(d + "/logs/agent-*.log") + [d + "/logs/stations.log"]:
    lines = [l for l in open(log) if "dropped samples:" in l]
    assert lines and lines[-1].rstrip().endswith("dropped samples: none"), (log, lines[-1:])
print("no participant dropped a sample")
PY
}

case $case_name in
  equal-*)
    vendor=${case_name#equal-}
    in_process
    secured_run "$vendor"
    cmp "$dir/in.jsonl" "$dir/dds.jsonl"
    grep -q "secured as host-2" "$dir/logs/agent-2.log"
    echo "secured over $vendor in 5 processes: identical ($(wc -l <"$dir/dds.jsonl") lines)"
    if [ "$vendor" = fastdds ]; then
      "$build/yardsim/yardsim" run "${scenario[@]}" --transport fastdds --profile "$(profile_of fastdds)" \
        --security "$dir/pki" --trace "$dir/one.jsonl" --json >/dev/null 2>"$dir/one.err" || { cat "$dir/one.err"; exit 1; }
      cmp "$dir/in.jsonl" "$dir/one.jsonl"
      echo "secured over fastdds in one process: identical"
    fi
    ;;
  intruders-*)
    vendor=${case_name#intruders-}
    in_process
    "$src/deploy/security/make-pki.sh" "$dir/other" --hosts 1 >/dev/null
    "$src/deploy/security/make-pki.sh" "$dir/pki" --add stale-host --role vehicles --expired >/dev/null
    rogue plain "$vendor" --blind 20
    plain=$!
    rogue other-ca "$vendor" --blind 20 --security "$dir/other" --identity world --role world
    other=$!
    rogue expired "$vendor" --blind 20 --security "$dir/pki" --identity stale-host --role vehicles
    expired=$!
    rogue host-as-world "$vendor" --blind 20 --security "$dir/pki" --identity host-2 --role world
    host_as_world=$!
    rogue monitor-writes "$vendor" --listen --security "$dir/pki" --identity monitor --role any
    monitor_writes=$!
    # The monitor first, on its own: a Fast DDS participant authenticating while others do can
    # stay unmatched (docs/vendor-issues.md), and run-local.sh starts its processes 0.5 s apart.
    rogue monitor "$vendor" --listen --security "$dir/pki" --identity monitor --role monitor
    monitor=$!
    sleep 1
    secured_run "$vendor" &
    run=$!
    wait $run || { tail -n 3 "$dir"/logs/*.log; exit 1; }
    cmp "$dir/in.jsonl" "$dir/dds.jsonl"
    echo "secured run over $vendor with six intruders: identical"
    nothing_dropped
    wait $plain && heard_nobody plain
    wait $other && heard_nobody other-ca
    echo "no certificate, another CA: heard nobody in 20 s, injected nothing"
    refused expired "certificate of stale-host .* expired on" $expired
    refused host-as-world "cannot create the writer of RunConfig" $host_as_world
    refused monitor-writes "cannot create the writer of RunConfig" $monitor_writes
    wait $monitor || { cat "$dir/monitor.err"; exit 1; }
    # What the refusals made the vendor log went to standard error: standard output holds
    # only what the tools print for programs to read.
    if grep -v '^{' "$dir"/*.json; then
      echo "a vendor's log reached standard output" >&2
      exit 1
    fi
    grep -h "joined the domain again" "$dir/monitor.err" || true
    python3 - "$dir/monitor.json" "$dir/in.jsonl" <<'PY'
import json, sys
seen = json.load(open(sys.argv[1]))
last = max(json.loads(l).get("t", -1) for l in open(sys.argv[2]))
assert seen["senders_heard"] == 5 and seen["newest_tick"] >= last - 1, (seen, last)
print("the monitor read the run to tick", seen["newest_tick"], "from", seen["senders_heard"], "participants")
PY
    ;;
  mixed)
    in_process
    if "$src/deploy/run-local.sh" "${scenario[@]}" --vendor mixed --security "$dir/pki" >/dev/null 2>"$dir/refused.err"; then
      echo "a mixed secured yard was not refused" >&2
      exit 1
    fi
    grep -q "a secured yard runs one vendor" "$dir/refused.err"
    echo "run-local refused: $(cut -c1-120 "$dir/refused.err")"
    # By hand: a Cyclone DDS world, stations and host 0, and a Fast DDS host 1.
    cyclone=(--transport cyclonedds --profile "$(profile_of cyclonedds)" --security "$dir/pki")
    "$build/station/yard-station" --yard small --all "${cyclone[@]}" --join-timeout 15 >"$dir/stations.log" 2>&1 &
    "$build/agent/yard-agent" --yard small --host 0/2 "${cyclone[@]}" --join-timeout 15 >"$dir/agent-0.log" 2>&1 &
    "$build/agent/yard-agent" --yard small --host 1/2 --transport fastdds --profile "$(profile_of fastdds)" \
      --security "$dir/pki" --join-timeout 10 >"$dir/agent-1.log" 2>&1 &
    fast=$!
    if "$build/yardsim/yardsim" run "${scenario[@]}" "${cyclone[@]}" --external 3 --start-timeout 10 \
      >/dev/null 2>"$dir/yardsim.err"; then
      echo "yardsim started a run with a Fast DDS host in a secured Cyclone DDS yard" >&2
      exit 1
    fi
    grep -q "same DDS vendor" "$dir/yardsim.err"
    if wait $fast; then echo "the Fast DDS host joined a secured Cyclone DDS yard" >&2; exit 1; fi
    grep -q "same DDS vendor" "$dir/agent-1.log"
    echo "a Fast DDS host in a secured Cyclone DDS yard: yardsim and the host gave up within their timeouts, saying why"
    ;;
  rejoin-fastdds)
    in_process
    fast=(--transport fastdds --profile "$(profile_of fastdds)" --security "$dir/pki")
    "$build/agent/yard-agent" --yard small --host 0/3 "${fast[@]}" >"$dir/agent-0.log" 2>&1 &
    for _ in $(seq 300); do grep -q "joined the domain again" "$dir/agent-0.log" && break; sleep 0.1; done
    grep "joined the domain again" "$dir/agent-0.log" || { echo "host 0 did not rejoin:" >&2; cat "$dir/agent-0.log" >&2; exit 1; }
    "$build/station/yard-station" --yard small --all "${fast[@]}" >"$dir/stations.log" 2>&1 &
    for i in 1 2; do
      sleep 0.5
      "$build/agent/yard-agent" --yard small --host "$i/3" "${fast[@]}" >"$dir/agent-$i.log" 2>&1 &
    done
    sleep 0.5
    "$build/yardsim/yardsim" run "${scenario[@]}" "${fast[@]}" --external 4 --trace "$dir/dds.jsonl" \
      >/dev/null 2>"$dir/yardsim.err" || { tail -n 5 "$dir"/*.log "$dir/yardsim.err"; exit 1; }
    cmp "$dir/in.jsonl" "$dir/dds.jsonl"
    echo "host 0 joined the domain again, and the run over fastdds is identical"
    ;;
  world-rejoin-fastdds)
    in_process
    secured_run fastdds --faults-of yardsim "--cut-stations-at 40"
    cmp "$dir/in.jsonl" "$dir/dds.jsonl"
    grep -c "opened its readers again" "$dir/logs/yardsim.log" | grep -qx 2 ||
      { echo "yardsim did not renew its readers twice:" >&2; cat "$dir/logs/yardsim.log" >&2; exit 1; }
    grep "tick 40 .*joined the domain again" "$dir/logs/yardsim.log" ||
      { echo "yardsim did not join the domain again:" >&2; cat "$dir/logs/yardsim.log" >&2; exit 1; }
    echo "yardsim joined the domain again after two renewals in vain, and the run over fastdds is identical"
    ;;
  lossy-cyclonedds)
    nft add table inet yard_chaos
    nft add chain inet yard_chaos out '{ type filter hook output priority 0; }'
    nft add rule inet yard_chaos out meta l4proto udp numgen random mod 100 '<' 10 counter drop
    in_process
    YARD_CYCLONEDDS_PROFILE=$src/deploy/dds/cyclonedds-lossy.xml secured_run cyclonedds
    cmp "$dir/in.jsonl" "$dir/dds.jsonl"
    dropped=$(nft list ruleset | grep -o 'counter packets [0-9]*' | grep -o '[0-9]*$')
    [ "${dropped:-0}" -gt 1000 ] || { echo "nftables dropped only ${dropped:-0} datagrams" >&2; exit 1; }
    echo "secured over cyclonedds, $dropped UDP datagrams dropped (10 %): identical"
    ;;
  *)
    echo "secure.sh: unknown case $case_name" >&2
    exit 2
    ;;
esac
