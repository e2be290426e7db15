#!/usr/bin/env bash
# Runs one scenario as separate processes on this machine over DDS on loopback: yardsim (the
# world), one yard-station process with every station, and K yard-agent hosts. Prints
# yardsim's summary; keeps one log per process; stops every process on exit, error or Ctrl-C.
#
#   deploy/run-local.sh [--yard medium] [--demand 160] [--policy orchestrated] [--seed 1]
#                       [--vendor cyclonedds|fastdds|mixed] [--hosts 4] [--domain 0]
#                       [--logs DIR] [--trace FILE] [--json] [--faults "--drop 0.1 ..."]
#                       [--pace F] [--slow "SHARE MS"] [--window MIN] [--no-drain]
#                       [--policy-file FILE] [--security DIR] [--model yardmesh|paper]
#                       [--faults-of yardsim|stations|host-I "..."] [--per-vehicle N]
# --vendor mixed puts yardsim, stations and even hosts on Cyclone DDS, odd hosts on Fast DDS (with
# --per-vehicle, even and odd vehicle ids likewise).
# --per-vehicle N gives each of vehicles 0..N-1 a yard-agent process of its own (yard-agent
# --vehicle V, as on vehicle computers), started YARD_JOIN_LEAD ticks (default 150) before
# its arrival and ending two ticks after it left (yardsim run --open-roster), so that as many
# run at once as vehicles are in the yard; the --hosts K hosts (default 0 when N covers every
# arrival, else 1) serve the ids from N on between them. Every process is a DDS participant.
# --faults passes fault-injection options (yardsim run --help) to every process; --faults-of
# NAME passes more to one process alone (repeatable), e.g. --faults-of host-1 "--stall-states-at 40".
# --pace F paces ticks at F x real time; --slow "SHARE MS" makes agent host 0 stall MS ms after
# that share of its ticks (yard-agent --slow-share), so that its vehicles turn stale.
# --window MIN makes the arrival window MIN minutes long (default 300, the paper's five hours);
# --no-drain ends the run with the window instead of draining the yard.
# --policy-file FILE gives every process the policy parameters of FILE (docs/policy-file.md).
# --model paper runs the paper's model read literally (docs/model.md); the world states it in
# RunConfig and every agent follows it.
# --security DIR secures every participant with DDS Security: DIR is the yard's PKI
# (deploy/security/make-pki.sh DIR --hosts K), yardsim is its identity world, yard-station
# stations and agent host I host-I. A secured yard runs one vendor: Cyclone DDS 0.10 and Fast
# DDS 2.9 do not complete a secure handshake with each other, so --vendor mixed is refused.
# YARD_BIN names the build directory (default: build); YARD_TICK_TIMEOUT the seconds a tick may
# take before yardsim gives up (default 30); YARD_STOP_AFTER the seconds a paced run lets a
# vehicle's state be late before it is stopped as an obstacle (default 5); YARD_CYCLONEDDS_PROFILE
# and YARD_FASTDDS_PROFILE replace the vendors' profiles (default deploy/dds/VENDOR-loopback.xml),
# e.g. with cyclonedds-lossy.xml.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${YARD_BIN:-$here/../build}
yard=medium demand=160 policy=orchestrated seed=1 vendor=cyclonedds hosts=4 domain=0
logs="" trace="" json="" faults=() pace="" slow=() drain=() window=() model=() per_vehicle=0 hosts_given=
declare -A faults_of=()
while (($#)); do
  case $1 in
    --yard) yard=$2; shift 2 ;;
    --demand) demand=$2; shift 2 ;;
    --policy) policy=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --vendor) vendor=$2; shift 2 ;;
    --hosts) hosts=$2; hosts_given=1; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --logs) logs=$2; shift 2 ;;
    --trace) trace=$2; shift 2 ;;
    --json) json=--json; shift ;;
    --faults) read -r -a faults <<<"$2"; shift 2 ;;
    --faults-of) (($# >= 3)) || { echo "run-local: --faults-of takes a process name and its options" >&2; exit 2; }
      [[ $2 =~ ^(yardsim|stations|host-[0-9]+)$ ]] || { echo "run-local: --faults-of names yardsim, stations or host-I, not [$2]" >&2; exit 2; }
      faults_of[$2]="${faults_of[$2]:-} $3"; shift 3 ;;
    --per-vehicle) per_vehicle=$2; shift 2 ;;
    --pace) pace=$2; shift 2 ;;
    --slow) read -r share ms <<<"$2"; slow=(--slow-share "$share" --slow-ms "$ms"); shift 2 ;;
    --no-drain) drain=(--no-drain); shift ;;
    --window) window=(--window "$2"); shift 2 ;;
    --model) model=(--model "$2"); shift 2 ;;
    --policy-file) [ -r "$2" ] || { echo "run-local: cannot read policy file $2" >&2; exit 2; }
      export YARD_POLICY_FILE; YARD_POLICY_FILE=$(realpath "$2"); shift 2 ;;
    --security) [ -d "$2" ] || { echo "run-local: no PKI folder $2 (make one with deploy/security/make-pki.sh)" >&2; exit 2; }
      export YARD_DDS_SECURITY; YARD_DDS_SECURITY=$(realpath "$2"); shift 2 ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0"; exit 0 ;;
    *) echo "run-local: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
case $vendor in cyclonedds|fastdds|mixed) ;; *) echo "run-local: --vendor is cyclonedds, fastdds or mixed" >&2; exit 2 ;; esac
if [ -n "${YARD_DDS_SECURITY:-}" ] && [ "$vendor" = mixed ]; then
  echo "run-local: a secured yard runs one vendor: Cyclone DDS 0.10 cannot parse the key agreement Fast DDS 2.9" \
    "proposes in the secure handshake (DH+MODP-2048), so their participants never authenticate each other;" \
    "choose --vendor cyclonedds or fastdds" >&2
  exit 2
fi
[[ $hosts =~ ^[0-9]+$ ]] || { echo "run-local: --hosts must be a number" >&2; exit 2; }
if ! [[ $per_vehicle =~ ^[0-9]+$ ]] || ((per_vehicle > 1000)); then
  echo "run-local: --per-vehicle takes a number of vehicles from 0 to 1000" >&2
  exit 2
fi
patience=()  # what each process gives discovery: a yard of many participants takes minutes
if ((hosts == 0 && per_vehicle == 0)); then
  echo "run-local: --hosts 0 leaves the vehicles nobody to serve; give --per-vehicle N for every arrival" >&2
  exit 2
fi
arrivals=()  # with --per-vehicle: "VEHICLE TICK" of each arrival, in order
if ((per_vehicle > 0)); then
  mapfile -t arrivals < <("$bin/yardsim/yardsim" run --yard "$yard" --demand "$demand" --seed "$seed" \
    "${window[@]}" --print-arrivals)
  if [ -z "$hosts_given" ]; then ((per_vehicle >= ${#arrivals[@]})) && hosts=0 || hosts=1; fi
  patience=(--join-timeout 600 --idle-timeout 600)
  lead=${YARD_JOIN_LEAD:-150}
  [[ $lead =~ ^[0-9]+$ ]] || { echo "run-local: YARD_JOIN_LEAD is a number of ticks" >&2; exit 2; }
fi
if ((hosts == 0 && per_vehicle < ${#arrivals[@]})); then
  echo "run-local: --hosts 0 leaves vehicles ${per_vehicle}-$((${#arrivals[@]} - 1)) nobody to serve" >&2
  exit 2
fi
if ((per_vehicle > 0)) && [ -n "${YARD_DDS_SECURITY:-}" ]; then
  echo "run-local: --per-vehicle with --security needs identities vehicle-0 ... (make-pki.sh makes host-I only)" >&2
  exit 2
fi
for exe in yardsim/yardsim station/yard-station agent/yard-agent; do
  [ -x "$bin/$exe" ] || { echo "run-local: $bin/$exe not built (run deploy/setup.sh)" >&2; exit 2; }
done
[ -n "$logs" ] || logs=$(mktemp -d -t yardmesh-logs.XXXXXX)
mkdir -p "$logs"

pids=()
cleanup() {
  local code=$?
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  exit "$code"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

vendor_of() {  # participant index -> transport
  if [ "$vendor" = mixed ]; then (( $1 % 2 == 0 )) && echo cyclonedds || echo fastdds; else echo "$vendor"; fi
}
profile_of() {
  if [ "$1" = cyclonedds ] && [ -n "${YARD_CYCLONEDDS_PROFILE:-}" ]; then echo "$YARD_CYCLONEDDS_PROFILE"
  elif [ "$1" = fastdds ] && [ -n "${YARD_FASTDDS_PROFILE:-}" ]; then echo "$YARD_FASTDDS_PROFILE"
  else echo "$here/dds/$1-loopback.xml"; fi
}

# Fast DDS 2.9's secure discovery races when several participants authenticate at once (a
# pair may never match, and a participant left short joins the domain again after 10 s:
# docs/vendor-issues.md); starting one process every 0.5 s makes that rarer.
stagger() { if [ -n "${YARD_DDS_SECURITY:-}" ] && [ "$vendor" = fastdds ]; then sleep 0.5; fi; }
own_faults() { read -r -a own <<<"${faults_of[$1]:-}"; }  # NAME: its --faults-of options in own
# While yardsim runs, starts the agent of each vehicle below --per-vehicle once the tick about
# to open (yardsim --progress) is within $lead ticks of its arrival; yardsim waits for a late
# one, so the lead only saves waiting. Each agent ends by itself after its vehicle left.
launch_vehicles() {
  local next=0 now vehicle tick
  while kill -0 "$world" 2>/dev/null; do
    { read -r now <"$logs/progress"; } 2>/dev/null || now=0
    while ((next < ${#arrivals[@]})); do
      read -r vehicle tick <<<"${arrivals[next]}"
      ((vehicle >= per_vehicle)) && { next=$((next + 1)); continue; }
      ((tick <= now + lead)) || break
      "$bin/agent/yard-agent" --yard "$yard" --vehicle "$vehicle" --policy "$policy" --seed "$seed" \
        --transport "$(vendor_of "$vehicle")" --profile "$(profile_of "$(vendor_of "$vehicle")")" --domain "$domain" "${faults[@]}" \
        "${patience[@]}" >"$logs/vehicle-$vehicle.log" 2>&1 &
      pids+=($!)
      next=$((next + 1))
    done
    sleep 0.05
  done
}
v=$(vendor_of 0)
own_faults stations
"$bin/station/yard-station" --yard "$yard" --all --transport "$v" --profile "$(profile_of "$v")" --domain "$domain" "${faults[@]}" \
  "${patience[@]}" "${own[@]}" >"$logs/stations.log" 2>&1 &
pids+=($!)
stagger
# Which ids agent host I serves: its share of the run's ids, or with --per-vehicle N its share
# of the ids from N on (the run's arrival count is known only to yardsim, so the last host's
# range is open-ended; ids past the last arrival are never used).
serves() {
  if ((per_vehicle == 0)); then echo "--host $1/$hosts"; return; fi
  local chunk=$(( (1000000 + hosts - 1) / hosts ))
  echo "--host-range $((per_vehicle + $1 * chunk))-$((per_vehicle + ($1 + 1) * chunk - 1))"
}
for ((i = 0; i < hosts; i++)); do
  v=$(vendor_of "$i")
  late=()
  ((i == 0)) && late=("${slow[@]}")
  own_faults "host-$i"
  read -r -a ids <<<"$(serves "$i")"
  "$bin/agent/yard-agent" --yard "$yard" "${ids[@]}" --policy "$policy" --seed "$seed" --transport "$v" \
    --profile "$(profile_of "$v")" --domain "$domain" "${faults[@]}" "${late[@]}" "${patience[@]}" "${own[@]}" >"$logs/agent-$i.log" 2>&1 &
  pids+=($!)
  stagger
done
v=$(vendor_of 0)
args=(run --yard "$yard" --demand "$demand" --policy "$policy" --seed "$seed" --transport "$v"
      --profile "$(profile_of "$v")" --domain "$domain" --external $((hosts + 1))
      --tick-timeout "${YARD_TICK_TIMEOUT:-30}" "${faults[@]}" "${drain[@]}" "${window[@]}" "${model[@]}")
own_faults yardsim
args+=("${own[@]}")
[ -n "$trace" ] && args+=(--trace "$trace")
[ -n "$json" ] && args+=("$json")
[ -n "$pace" ] && args+=(--pace "$pace" --stop-after "${YARD_STOP_AFTER:-5}")
((per_vehicle > 0)) && args+=(--start-timeout 600 --open-roster --progress "$logs/progress")
status=0
if ((per_vehicle == 0)); then
  "$bin/yardsim/yardsim" "${args[@]}" 2>"$logs/yardsim.log" || status=$?
else
  "$bin/yardsim/yardsim" "${args[@]}" >"$logs/yardsim.out" 2>"$logs/yardsim.log" &
  world=$!
  pids+=("$world")
  launch_vehicles
  wait "$world" || status=$?
  cat "$logs/yardsim.out"
fi
if ((status != 0)); then
  echo "run-local: yardsim failed (exit $status); logs in $logs:" >&2
  tail -n 5 "$logs"/*.log >&2
  exit "$status"
fi
# The other processes end by themselves after the final tick; give them a moment.
for pid in "${pids[@]}"; do
  for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
done
if [ -z "$json" ]; then echo "logs: $logs"; fi
