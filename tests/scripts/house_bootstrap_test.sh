#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# scripts/house-bootstrap.py on a hand-made results file: house h1's two episodes differ by +0.2 SPL,
# house h2's by 0, so the mean is +0.100 and every resample lies in [0, 0.2]; bad input exits 2.
set -euo pipefail
script="$1/scripts/house-bootstrap.py"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for e in h1-00:0.6:0.4 h1-01:0.5:0.3 h2-00:0.2:0.2 h2-01:0.0:0.0; do
  IFS=: read -r id a b <<<"$e"
  echo "{\"planner\":\"a\",\"episode_id\":\"$id\",\"spl\":$a}" >>"$work/r.jsonl"
  echo "{\"planner\":\"b\",\"episode_id\":\"$id\",\"spl\":$b}" >>"$work/r.jsonl"
done
out=$(/usr/bin/python3 "$script" "$work/r.jsonl" a:b --resamples 200)
echo "$out"
grep -q '^a - b: dSPL +0.100; houses \[+0.[0-9]*, +0.[0-9]*\]; episodes \[+0.[0-9]*, +0.[0-9]*\] (4 episodes, 2 houses)$' <<<"$out"
for bad in "a:c" "ab" ; do
  if /usr/bin/python3 "$script" "$work/r.jsonl" "$bad" 2>"$work/err"; then echo "accepted $bad"; exit 1; fi
  grep -q '^error: ' "$work/err"
done
echo '{"planner":"a"' >"$work/broken.jsonl"
if /usr/bin/python3 "$script" "$work/broken.jsonl" a:b 2>"$work/err"; then echo "accepted a broken file"; exit 1; fi
grep -q 'broken.jsonl: line 1: not a result line' "$work/err"
echo "house-bootstrap: ok"
