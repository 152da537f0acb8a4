#!/usr/bin/env bash
# The main job: builds ethoarena, then runs the full Strange Situation Test distributed on this
# machine — arena (Bullet world, offscreen camera), dog brain, owner/stranger/toy cyberdevices and
# observer as separate processes on one Cyclone DDS domain ($ETHOARENA_DOMAIN when set, else a
# private one) over loopback (deploy/cyclonedds/loopback.xml, the default of every ethoarena process
# when CYCLONEDDS_URI is not set) — and prints the observer's report and where the frames and
# files are.
#   deploy/run.sh              lock-step: as fast as the slowest component (≈ 10 s), deterministic
#   deploy/run.sh --realtime   wall-clock speed (14 minutes), for people watching the frames
#   deploy/run.sh --console [HOST:PORT]   real time with the operator console (docs/console.md,
#                              default 127.0.0.1:8080); prints the URL to open
# Extra arguments go to `ethoarena sst run` (e.g. --seed 7 --profile scenes/sst/profiles/anxious.profile,
# -v for every launcher event). The components are those of deploy/launch/sst.yaml, started by the
# launcher of `ethoarena launch`; exit code 0 ok, 1 a component failed, 70 no report (logs in out/…/logs).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ETHOARENA_BUILD_DIR:-$root/build}"
"$root/deploy/setup.sh"

out="${ETHOARENA_OUT:-$root/out/sst}"
args=()
console=""
realtime=0
while [ $# -gt 0 ]; do
  case "$1" in
    --console)
      if [ $# -gt 1 ] && [[ "$2" == *:* ]]; then console="$2"; shift; else console="127.0.0.1:8080"; fi
      args+=(--console "$console") ;;
    --realtime) realtime=1; args+=("$1") ;;
    *) args+=("$1") ;;
  esac
  shift
done
if [ -n "$console" ] && [ "$realtime" = 0 ]; then args+=(--realtime); fi  # the console's controls need real time
echo "run: Strange Situation Test, distributed (report in $out)"
if [ -n "$console" ]; then echo "run: operator console at http://$console/ (open it in a browser)"; fi
exec "$build/bin/ethoarena" sst run --out "$out" "${args[@]}"
