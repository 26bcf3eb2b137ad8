#!/usr/bin/env bash
# Whole-process times of single commands (process start, case read, model set-up, the query,
# and for the pictures the renderer module's load): the median and minimum of N runs, wall
# clock, written as JSON with the machine's load average.
#   bench/process_start.sh BUILD_DIR [N] [OUT_JSON]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
rt="$1/bin/ringtwist"
n="${2:-21}"
out_json="${3:-}"
case="$root/cases/top_ring_barrel.toml"
second="$root/cases/second_ring_taper_bevel.toml"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

declare -a names cmds
add() { names+=("$1"); cmds+=("$2"); }
add "help" "$rt --help"
add "position top ring" "$rt position $case --force 66.85 --moment 0.1495"
add "position second ring" "$rt position $second --force 66.85 --moment 0.1495"
add "position top ring --png" "$rt position $case --force 66.85 --moment 0.1495 --png $tmp/png"

json="{\"machine\": \"$(nproc) CPU, $(uname -m), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)\","
json+=" \"load_average_1min\": $(cut -d' ' -f1 /proc/loadavg), \"runs\": $n, \"commands\": ["
for i in "${!names[@]}"; do
  times=()
  for ((k = 0; k < n; k++)); do
    t0=$(date +%s%N)
    ${cmds[$i]} >/dev/null
    t1=$(date +%s%N)
    times+=($(((t1 - t0) / 1000)))
  done
  sorted=($(printf '%s\n' "${times[@]}" | sort -n))
  median=${sorted[$((n / 2))]}
  min=${sorted[0]}
  printf '%-26s median %6.1f ms   min %6.1f ms\n' "${names[$i]}" "$(echo "$median/1000" | bc -l)" \
    "$(echo "$min/1000" | bc -l)"
  [ "$i" -gt 0 ] && json+=", "
  json+="{\"name\": \"${names[$i]}\", \"median_ms\": $(echo "scale=1; $median/1000" | bc),"
  json+=" \"min_ms\": $(echo "scale=1; $min/1000" | bc)}"
done
json+="]}"
if [ -n "$out_json" ]; then echo "$json" > "$out_json"; fi
