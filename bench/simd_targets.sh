#!/usr/bin/env bash
# The lanes on each SIMD target against the scalar trainer, as `swarmnav run` times them: the
# compute seconds of one algorithm (timing.json), `--threads 1`, the choices run one right after
# the other, REPEATS times, pinned to one core; prints each choice's minimum and median.
#   bench/simd_targets.sh [WORLD] [ALGO] [RUNS] [REPEATS] [CHOICES...]
#   bench/simd_targets.sh worlds/case-1a.json q 1000 5 avx2 off
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${SWARMNAV_BIN:-$root/build/src/cli/swarmnav}"
world="${1:-$root/worlds/case-1a.json}" algo="${2:-q}" runs="${3:-1000}" repeats="${4:-5}"
shift $(($# < 4 ? $# : 4))
choices=(best avx512 avx2 sse4 portable off)
if (($# > 0)); then choices=("$@"); fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for ((k = 0; k < repeats; ++k)); do
  for c in "${choices[@]}"; do
    rm -rf "$out/$c"
    taskset -c "${SWARMNAV_CORE:-0}" "$bin" run --world "$world" --algo "$algo" --runs "$runs" --threads 1 \
      --simd "$c" --out "$out/$c" --quiet
    python3 -c 'import json,sys; print(sys.argv[2], json.load(open(sys.argv[1]))["algorithms"][sys.argv[3]]["seconds"])' \
      "$out/$c/timing.json" "$c" "$algo" >>"$out/times"
  done
done
python3 - "$out/times" <<'PY'
import statistics, sys
times = {}
for line in open(sys.argv[1]):
    c, s = line.split()
    times.setdefault(c, []).append(float(s))
for c, t in times.items():
    print(f"{c:9s} min {min(t):.3f} s  median {statistics.median(t):.3f} s  ({len(t)} runs)")
PY
