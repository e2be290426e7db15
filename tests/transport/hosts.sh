#!/bin/bash
# hosts.sh VENDOR PROFILE_KIND BUILD_DIR SOURCE_DIR
# Makes four hosts out of network namespaces — yardsim, stations, two agent hosts — joined by
# veth to a bridge in a fifth, all created here with addresses only inside them, runs one
# scenario across them with the "lan" or "unicast" profile of VENDOR, and checks that the
# trace equals the in-process run. Removes every namespace on exit.
set -euo pipefail
vendor=$1 kind=$2 build=$3 src=$4
tag="ym$$"
hosts=(world stations agent0 agent1)
declare -A address=([world]=10.231.7.1 [stations]=10.231.7.2 [agent0]=10.231.7.3 [agent1]=10.231.7.4)
dir=$(mktemp -d)
cleanup() {
  for ns in $(ip netns list | awk '{print $1}' | grep "^$tag-" || true); do
    ip netns pids "$ns" 2>/dev/null | xargs -r kill -9 2>/dev/null || true
    ip netns delete "$ns" 2>/dev/null || true
  done
  rm -rf "$dir"
}
trap cleanup EXIT
ip netns add "$tag-switch"
ip -n "$tag-switch" link add br0 type bridge
ip -n "$tag-switch" link set br0 up
for h in "${hosts[@]}"; do
  ip netns add "$tag-$h"
  ip -n "$tag-switch" link add "v-$h" type veth peer name eth0 netns "$tag-$h"
  ip -n "$tag-switch" link set "v-$h" master br0 up
  ip -n "$tag-$h" addr add "${address[$h]}/24" dev eth0
  ip -n "$tag-$h" link set eth0 up multicast on
  ip -n "$tag-$h" link set lo up
  ip -n "$tag-$h" route add 224.0.0.0/4 dev eth0
done

profile="$src/deploy/dds/$vendor-$kind.xml"
if [ "$vendor" = fastdds ] && [ "$kind" = unicast ]; then
  # Fast DDS 2.9 reads no environment in its XML: write the peers of this run into a copy.
  profile="$dir/fastdds-unicast.xml"
  peers=""
  for h in "${hosts[@]}"; do peers+="<locator><udpv4><address>${address[$h]}</address></udpv4></locator>"; done
  sed "s|<locator><udpv4><address>127.0.0.1</address></udpv4></locator>|$peers|" \
    "$src/deploy/dds/fastdds-unicast.xml" >"$profile"
fi
export YARD_DDS_PEER_1=${address[world]} YARD_DDS_PEER_2=${address[stations]}
export YARD_DDS_PEER_3=${address[agent0]} YARD_DDS_PEER_4=${address[agent1]}
common=(--transport "$vendor" --profile "$profile" --domain 3)
run=(--yard small --demand 60 --policy orchestrated --seed 9)
"$build/yardsim/yardsim" run "${run[@]}" --trace "$dir/in.jsonl" --json >/dev/null
ip netns exec "$tag-stations" "$build/station/yard-station" --yard small --all "${common[@]}" >"$dir/stations.log" 2>&1 &
ip netns exec "$tag-agent0" "$build/agent/yard-agent" --yard small --host 0/2 "${common[@]}" >"$dir/agent0.log" 2>&1 &
ip netns exec "$tag-agent1" "$build/agent/yard-agent" --yard small --host 1/2 "${common[@]}" >"$dir/agent1.log" 2>&1 &
status=0
ip netns exec "$tag-world" "$build/yardsim/yardsim" run "${run[@]}" "${common[@]}" --external 3 --start-timeout 60 \
  --trace "$dir/hosts.jsonl" --json >"$dir/summary.json" 2>"$dir/world.log" || status=$?
if ((status != 0)); then
  tail -n 5 "$dir"/*.log >&2
  exit 1
fi
# Every host ends by itself once the run is over; one still there 60 s after the world fails.
for ((waited = 0; waited < 60; waited++)); do
  [ -z "$(jobs -rp)" ] && break
  sleep 1
done
if [ -n "$(jobs -rp)" ]; then
  echo "a host has not exited 60 s after the world" >&2
  tail -n 5 "$dir"/*.log >&2
  exit 1
fi
wait
cmp "$dir/in.jsonl" "$dir/hosts.jsonl"
echo "$vendor $kind profile across 4 namespace hosts: identical trace ($(wc -l <"$dir/hosts.jsonl") lines)"
