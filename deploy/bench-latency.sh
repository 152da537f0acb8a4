#!/usr/bin/env bash
# One-way latency (round trip / 2) component-to-component (ethoarena-ping ↔ ethoarena-pong) next to raw
# Cyclone DDS (`ddsperf ping` ↔ `ddsperf pong`), same machine, same run, same rate and sample size
# (20 bytes: ping's seq + timestamp + empty payload ≙ ddsperf KS "size 20"), loopback config.
#   deploy/bench-latency.sh [build-dir]     (default: build/, or $ETHOARENA_BUILD_DIR)
# Prints median and p99 for 20 Hz and back-to-back, and the ratio ours/ddsperf (target ≤ 1.5).
# ddsperf prints one-way latency (it halves the round trip itself) as percentiles per second; for it we
# take the median over those seconds of its 50% and 99% columns.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${1:-${ETHOARENA_BUILD_DIR:-$root/build}}/bin"
domain="${ETHOARENA_BENCH_DOMAIN:-46}"
rate_samples="${BENCH_RATE_SAMPLES:-200}"
b2b_samples="${BENCH_B2B_SAMPLES:-20000}"
export CYCLONEDDS_URI="file://$root/deploy/cyclonedds/loopback.xml"
export ETHOARENA_DOMAIN="$domain"
command -v ddsperf >/dev/null || { echo "bench: ddsperf not found (apt install cyclonedds-tools)" >&2; exit 1; }
[[ -x "$bin/ethoarena-ping" && -x "$bin/ethoarena-pong" ]] || { echo "bench: build first ($bin)" >&2; exit 1; }

pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT

ours() {  # args: extra ping args…  → prints "median p99"
  "$bin/ethoarena-pong" 2>/dev/null & local pong=$!
  pids+=("$pong")
  local json
  json="$("$bin/ethoarena-ping" --param json=true --run-for 120 "$@" 2>/dev/null)"
  kill "$pong"; wait "$pong" 2>/dev/null || true
  echo "$json" | sed -E 's/.*"median_us":([0-9.]+),"p99_us":([0-9.]+).*/\1 \2/'
}

raw() {  # args: ddsperf ping spec…  → prints "median p99" (one-way, µs)
  ddsperf -i "$domain" pong >/dev/null 2>&1 & local pong=$!
  pids+=("$pong")
  local out
  out="$(ddsperf -i "$domain" -D "$1" ping "${@:2}" 2>&1)"
  kill "$pong"; wait "$pong" 2>/dev/null || true
  echo "$out" | awk '/ size [0-9]+ mean / {
      for (i = 1; i <= NF; i++) { if ($i == "50%") m[n] = $(i+1); if ($i == "99%") p[n] = $(i+1) }
      n++ }
    function med(a, k,   i, j, t, b) { for (i = 1; i < k; i++) b[i] = a[i] + 0
      for (i = 1; i < k; i++) for (j = i + 1; j < k; j++) if (b[j] < b[i]) { t = b[i]; b[i] = b[j]; b[j] = t }
      return b[int(k / 2)] }
    END { if (n < 2) { print "nan nan"; exit } printf "%.1f %.1f\n", med(m, n), med(p, n) }'
}

ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "n/a" }'; }

echo "bench: $(nproc) cores, $(uname -r), domain $domain, loopback" >&2
read -r o20_med o20_p99 < <(ours --rate 20 --param count="$rate_samples" --param warmup=5)
read -r r20_med r20_p99 < <(raw $((rate_samples / 20 + 2)) 20Hz size 20)
read -r ob_med ob_p99 < <(ours --param back_to_back=true --param count="$b2b_samples" --param warmup=1000)
read -r rb_med rb_p99 < <(raw 6 size 20)

printf '%-14s %-22s %10s %10s\n' "mode" "what" "median_us" "p99_us"
printf '%-14s %-22s %10s %10s\n' "20 Hz" "ethoarena ping/pong" "$o20_med" "$o20_p99"
printf '%-14s %-22s %10s %10s\n' "20 Hz" "ddsperf ping/pong" "$r20_med" "$r20_p99"
printf '%-14s %-22s %10s %10s\n' "back-to-back" "ethoarena ping/pong" "$ob_med" "$ob_p99"
printf '%-14s %-22s %10s %10s\n' "back-to-back" "ddsperf ping/pong" "$rb_med" "$rb_p99"
echo "ratio ours/ddsperf (median): 20 Hz $(ratio "$o20_med" "$r20_med"), back-to-back $(ratio "$ob_med" "$rb_med")"
