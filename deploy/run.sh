#!/usr/bin/env bash
# The main job: builds ethoarena, then runs the full Strange Situation Test distributed on this
# machine — arena (Bullet world, offscreen camera), dog brain, owner/stranger/toy cyberdevices and
# observer as separate processes on one Cyclone DDS domain ($ETHOARENA_DOMAIN when set, else a
# private one) over loopback (deploy/cyclonedds/loopback.xml, the default of every ethoarena process
# when CYCLONEDDS_URI is not set) — and prints the observer's report and where the frames and
# files are.
#   deploy/run.sh              lock-step: as fast as the slowest component (≈ 10 s), deterministic
#   deploy/run.sh --realtime   wall-clock speed (14 minutes), for people watching the frames
# Extra arguments go to `ethoarena sst run` (e.g. --seed 7 --profile scenes/sst/profiles/anxious.profile,
# -v for every launcher event). The components are those of deploy/launch/sst.yaml, started by the
# launcher of `ethoarena launch`; exit code 0 ok, 1 a component failed, 70 no report (logs in out/…/logs).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ETHOARENA_BUILD_DIR:-$root/build}"
"$root/deploy/setup.sh"

out="${ETHOARENA_OUT:-$root/out/sst}"
echo "run: Strange Situation Test, distributed (report in $out)"
exec "$build/bin/ethoarena" sst run --out "$out" "$@"
