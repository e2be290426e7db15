#!/bin/bash
# view.sh CASE BUILD_DIR SOURCE_DIR: yard-view against the trace of the same run, inside the
# caller's network namespace (tests/transport/netns-run.sh), so that its ports and DDS domain
# meet nobody else's.
#   replay           a medium-yard trace: the API at several ticks, the event stream, headless
#                    Chromium's drawing of the page (paused and playing), a screenshot mid-run
#                    (BUILD_DIR/view/yard-view-medium.png, the one in docs/images), the terminal frame
#   errors           a missing, truncated, cut-short or foreign trace, a port in use and a bad
#                    address each end yard-view with an error that says so
#   live-<vendor>    yard-view joined to a run of processes over <vendor>: the stream while it
#                    runs, then the API and the page at several ticks against the run's trace
#   live-failure     a run that ends in a facility failure: the live view names the tick, the
#                    cause and the place as the trace's end line does
#   live-secure      a secured yard (DDS Security, Cyclone DDS): the view joins as the monitor
set -euo pipefail
case_name=$1 build=$(cd "$2" && pwd) src=$(cd "$3" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"; pkill -P $$ 2>/dev/null || true' EXIT
view=$build/view/yard-view
check() { python3 "$src/tests/view/view_check.py" "$@"; }
export YARD_DDS_DOMAIN=${YARD_DDS_DOMAIN:-0}

# Starts yard-view with the given options in the background; sets view_pid.
launch_view() {
  "$view" --port 0 "$@" >"$dir/view.out" 2>"$dir/view.err" &
  view_pid=$!
}

# Waits until yard-view serves (live: once it joined the run); sets url.
await_view() {
  for _ in $(seq 1 1200); do
    grep -q "serving http" "$dir/view.out" 2>/dev/null && break
    kill -0 $view_pid 2>/dev/null || { cat "$dir/view.err" >&2; echo "yard-view exited before serving" >&2; exit 1; }
    sleep 0.05
  done
  url=$(grep -o 'http://[0-9.]*:[0-9]*' "$dir/view.out")
  [ -n "$url" ] || { cat "$dir/view.err" >&2; echo "yard-view never said where it serves" >&2; exit 1; }
}

start_view() {
  launch_view "$@"
  await_view
}

# What headless Chromium drew of the page $1 once at tick $2 or later, into $3.
probe_page() {
  python3 "$src/tests/view/page_probe.py" "$url/$1" "$3" "$2"
}

# Ticks of the trace to check: the first, some spread over the run, and the last.
ticks_of() {
  local end=$1
  echo 0 $((end / 7)) $((end / 3)) $((end / 2)) $((2 * end / 3)) $((end - 1)) "$end"
}

end_tick() { tail -1 "$1" | python3 -c 'import json,sys; print(json.load(sys.stdin)["t"])'; }

expect_error() {
  local what=$1 pattern=$2
  shift 2
  if "$@" >"$dir/out" 2>"$dir/err"; then echo "$what: yard-view did not fail" >&2; exit 1; fi
  grep -q "$pattern" "$dir/err" || { echo "$what: no \"$pattern\" in:" >&2; cat "$dir/err" >&2; exit 1; }
  echo "$what: $(grep -o 'error\] .*' "$dir/err" | head -1)"
}

case $case_name in
  replay)
    "$build/yardsim/yardsim" run --yard medium --demand 160 --seed 2 --trace "$dir/t.jsonl" >/dev/null
    end=$(end_tick "$dir/t.jsonl")
    start_view --trace "$dir/t.jsonl"
    check api "$dir/t.jsonl" "$url" $(ticks_of "$end")
    check newest "$dir/t.jsonl" "$url"
    curl -sN --max-time 2 "$url/api/events" >"$dir/events" || true
    python3 - "$dir/events" "$end" <<'EOF'
import json, sys
events = [json.loads(l[6:]) for l in open(sys.argv[1]) if l.startswith("data: ")]
assert len(events) == 1 and events[0]["state"]["t"] == int(sys.argv[2]), f"replay stream: {len(events)} events"
print("view-check: a replay's stream sends the last tick once")
EOF
    mid=$((end / 4))
    for t in "$mid" "$((end / 2))" "$end"; do
      probe_page "?t=$t" "$t" "$dir/page.json"
      check drawn "$dir/t.jsonl" "$dir/page.json" "$t"
    done
    # Played, the page moves on by itself.
    probe_page "?t=$mid&play=1&speed=3000" "$((mid + 200))" "$dir/page.json"
    check drawn "$dir/t.jsonl" "$dir/page.json"
    mkdir -p "$build/view"
    timeout 60 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1400,800 \
      --virtual-time-budget=8000 --screenshot="$build/view/yard-view-medium.png" "$url/?t=$((end / 2))" 2>"$dir/chromium.err"
    [ "$(head -c 8 "$build/view/yard-view-medium.png" | od -An -tx1 | tr -d ' ')" = 89504e470d0a1a0a ] ||
      { echo "the screenshot is not a PNG" >&2; exit 1; }
    echo "screenshot of tick $((end / 2)): $build/view/yard-view-medium.png"
    "$view" --trace "$dir/t.jsonl" --frame "$mid" >"$dir/frame.txt" 2>/dev/null
    check frame "$dir/t.jsonl" "$dir/frame.txt" "$mid"
    # The ncurses view in a pseudo-terminal: it plays, and 'q' ends it. The key goes in once
    # it has drawn a tick past 0, however long loading the trace took.
    mkfifo "$dir/keys"
    TERM=xterm timeout 60 script -qefc "$view --trace $dir/t.jsonl --terminal --speed 1000" "$dir/terminal.log" \
      <"$dir/keys" >/dev/null &
    terminal=$!
    exec 7>"$dir/keys"
    for _ in $(seq 1 500); do
      grep -aq "tick [1-9][0-9]*  " "$dir/terminal.log" 2>/dev/null && break
      sleep 0.1
    done
    printf q >&7
    exec 7>&-
    wait $terminal || { echo "the terminal view did not end on q" >&2; exit 1; }
    grep -aq "tick [1-9][0-9]*  " "$dir/terminal.log" || { echo "the terminal view drew no tick" >&2; exit 1; }
    echo "terminal view: played to $(grep -ao 'tick [0-9]*  ' "$dir/terminal.log" | tail -1) and quit on q"
    ;;
  errors)
    "$build/yardsim/yardsim" run --yard small --demand 20 --seed 3 --trace "$dir/t.jsonl" >/dev/null
    expect_error "missing trace" "cannot read trace" "$view" --trace "$dir/none.jsonl"
    head -c "$(( $(wc -c <"$dir/t.jsonl") - 40 ))" "$dir/t.jsonl" >"$dir/cut.jsonl"
    expect_error "truncated line" "cut short" "$view" --trace "$dir/cut.jsonl"
    head -n 50 "$dir/t.jsonl" >"$dir/short.jsonl"
    expect_error "no end line" "no end line" "$view" --trace "$dir/short.jsonl"
    : >"$dir/empty.jsonl"
    expect_error "empty file" "empty, not a trace" "$view" --trace "$dir/empty.jsonl"
    expect_error "not a trace" "not a trace" "$view" --trace "$src/deploy/yards/small.yaml"
    sed '3s/"status":"[a-z_]*"/"status":"flying"/' "$dir/t.jsonl" >"$dir/bad.jsonl"
    expect_error "unknown status" "bad.jsonl:3: unknown status" "$view" --trace "$dir/bad.jsonl"
    start_view --trace "$dir/t.jsonl"
    port=${url##*:}
    expect_error "port in use" "in use" "$view" --trace "$dir/t.jsonl" --port "$port"
    expect_error "bad address" "not an IP address" "$view" --trace "$dir/t.jsonl" --bind no.such.host
    expect_error "address not here" "cannot listen on 10.255.0.1" "$view" --trace "$dir/t.jsonl" --bind 10.255.0.1
    kill -0 $view_pid || { echo "the first view died" >&2; exit 1; }
    ;;
  live-*)
    vendor=${case_name#live-}
    # The medium yard at its middle demand's arrival rate for two hours, then the drain; the
    # small yard over Fast DDS, whose runs of processes take about four times as long.
    scenario=(--yard medium --demand 64 --window 120 --seed 4) hosts=3 paths=--paths
    [ "$vendor" = fastdds ] && scenario=(--yard small --demand 24 --window 120 --seed 4)
    secured=()
    if [ "$vendor" = failure ]; then
      # Isolated vehicles plan no paths to broadcast.
      vendor=cyclonedds scenario=(--yard small --demand 260 --seed 1 --policy isolated) hosts=2 paths=
    elif [ "$vendor" = secure ]; then
      # A secured yard: the view joins with the PKI's monitor identity, which reads everything.
      vendor=cyclonedds scenario=(--yard small --demand 30 --window 60 --no-drain --seed 5) hosts=2
      "$src/deploy/security/make-pki.sh" "$dir/pki" --hosts $hosts >/dev/null
      secured=(--security "$dir/pki")
    fi
    profile=$src/deploy/dds/$vendor-loopback.xml
    # The view serves once it has joined the run: started first, it waits for the run's RunConfig.
    launch_view --transport "$vendor" --profile "$profile" "${secured[@]}"
    # A second view, in the terminal's text, prints one tick once the run reaches it.
    frame_tick=1000
    "$view" --transport "$vendor" --profile "$profile" "${secured[@]}" --frame $frame_tick >"$dir/frame.txt" 2>"$dir/frame.err" &
    frame_view=$!
    YARD_BIN=$build "$src/deploy/run-local.sh" "${scenario[@]}" --hosts $hosts --vendor "$vendor" --domain "$YARD_DDS_DOMAIN" \
      "${secured[@]}" --trace "$dir/t.jsonl" --json --logs "$dir/logs" >"$dir/summary.json" &
    run=$!
    await_view
    curl -sN --max-time 120 "$url/api/events" >"$dir/events" &
    stream=$!
    wait $run || true
    [ -f "$dir/t.jsonl" ] || { echo "the run left no trace" >&2; cat "$dir/logs"/*.log >&2; exit 1; }
    # The run is over; the view, which may be behind it (docs/performance.md), records the
    # rest from what it holds and its last tick once the final Tick reaches it. The stream
    # stays open until it has sent that last tick too.
    for _ in $(seq 1 600); do
      grep -q "the run is over" "$dir/view.err" && break
      sleep 0.1
    done
    grep "the run is over" "$dir/view.err" || { cat "$dir/view.err" >&2; exit 1; }
    end=$(end_tick "$dir/t.jsonl")
    for _ in $(seq 1 100); do
      grep -q "\"state\":{\"t\":$end," "$dir/events" && break
      sleep 0.1
    done
    kill $stream 2>/dev/null || true
    wait $stream 2>/dev/null || true
    wait $frame_view || { cat "$dir/frame.err" >&2; exit 1; }
    check frame "$dir/t.jsonl" "$dir/frame.txt" $frame_tick
    check events "$dir/t.jsonl" "$dir/events" 5 $paths
    # A view started before the run holds it from the first Tick it hears. Ticks reach only
    # live readers, and under DDS Security the view's handshake with the world can end a few
    # ticks into the run, so the first tick checked is the first the view holds, which must
    # lie in the run's first tenth.
    first=$(curl -s "$url/api/state?t=0" | python3 -c 'import json, re, sys
m = re.search(r"ticks (\d+) to", json.load(sys.stdin).get("error", ""))
print(m.group(1) if m else 0)')
    [ "$first" -le $((end / 10)) ] || { echo "the view holds the run only from tick $first of $end" >&2; exit 1; }
    check api "$dir/t.jsonl" "$url" "$first" $(ticks_of "$end" | cut -d' ' -f2-)
    check newest "$dir/t.jsonl" "$url"
    probe_page "" "$end" "$dir/page.json"
    check drawn "$dir/t.jsonl" "$dir/page.json" "$end"
    probe_page "?t=$((end / 2))" "$((end / 2))" "$dir/page.json"
    check drawn "$dir/t.jsonl" "$dir/page.json" "$((end / 2))"
    echo "live over $vendor: $(tail -1 "$dir/t.jsonl")"
    ;;
  *)
    echo "view.sh: unknown case $case_name" >&2
    exit 2
    ;;
esac
