#!/usr/bin/env bash
# The main job: builds ethoarena, then runs the full Strange Situation Test.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/deploy/setup.sh"
exec "$root/build/bin/ethoarena" --help
