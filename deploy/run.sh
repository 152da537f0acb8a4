#!/usr/bin/env bash
# The main job: builds ethoarena, then runs the demo that exists so far — the ping/pong component pair
# on the loopback DDS config — and prints its latency result. (A later issue switches this to the full
# Strange Situation Test.)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ETHOARENA_BUILD_DIR:-$root/build}"
"$root/deploy/setup.sh"

export CYCLONEDDS_URI="file://$root/deploy/cyclonedds/loopback.xml"
export ETHOARENA_DOMAIN="${ETHOARENA_DOMAIN:-42}"
bin="$build/bin"
echo "run: ping/pong demo on domain $ETHOARENA_DOMAIN (loopback)"
"$bin/ethoarena-pong" --run-for 60 2>/dev/null &
pong=$!
trap 'kill "$pong" 2>/dev/null || true' EXIT
status=0
"$bin/ethoarena-ping" --rate 20 --param count=100 --run-for 50 2>/dev/null || status=$?
kill -TERM "$pong" 2>/dev/null || true
wait "$pong" || true
exit "$status"
