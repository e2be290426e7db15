#!/bin/sh
# Runs a command in a private network namespace whose only interface is loopback (up, with
# multicast on), so that no DDS packet leaves it and parallel tests never meet.
exec unshare -n sh -c 'ip link set lo up && ip link set lo multicast on && exec "$@"' netns-run "$@"
