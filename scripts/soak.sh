#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Soak test (not in CI; docs/hardening.md): a long `eval` against a loopback LLM server that only
# misbehaves (scripts/soak_llm_server.py: garbage, HTTP 500, slow, drip-feed, down, in turn),
# killed with SIGKILL and resumed three times. Passes when every (episode, planner) result is in
# the output exactly once, every resume and the last run exit 0, and the eval's RSS stays flat.
#
# Usage: scripts/soak.sh [WORKDIR]   (default build/soak; its houses and episodes are generated
# once and kept, everything else is removed first)
# Environment: SSRZSON (binary, default build/release/ssrzson), SOAK_EPISODES (default 2000, the
# first of 2 x SOAK_HOUSES (50) x SOAK_PER_SCENE (21) generated: a house may yield fewer starts),
# SOAK_PLANNERS (default semantic_frontier: it parses every instruction and asks for relevance),
# SOAK_MAX_STEPS (150), SOAK_JOBS (2), SOAK_KILLS_AT (result counts at which to kill -9,
# default "100 250 400": the last run then covers most of the episodes, for the RSS trend).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$(realpath "${SSRZSON:-build/release/ssrzson}")
work=${1:-build/soak}
wanted=${SOAK_EPISODES:-2000}
houses=${SOAK_HOUSES:-50}
per_scene=${SOAK_PER_SCENE:-21}
planners=${SOAK_PLANNERS:-semantic_frontier}
max_steps=${SOAK_MAX_STEPS:-150}
jobs=${SOAK_JOBS:-2}
kills_at=${SOAK_KILLS_AT:-100 250 400}
mkdir -p "$work"
work=$(realpath "$work")
rm -rf "$work/out" "$work/port" "$work/server_stats.json" "$work"/eval_*.log "$work/rss.tsv"
out=$work/out
results=$out/episodes.jsonl
rss_log=$work/rss.tsv

server_pid=
eval_pid=
sampler_pid=
cleanup() {
  for pid in $sampler_pid $eval_pid $server_pid; do kill "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT

for size in small medium; do
  [ -s "$work/$size.jsonl" ] && continue
  echo "== soak: generating ${houses} $size houses, ${per_scene} episodes each"
  seed=$([ "$size" = small ] && echo 7000 || echo 8000)
  "$bin" episodes --generate "$houses" --size "$size" --seed "$seed" --scenes "$work/houses_$size" \
    --per-scene "$per_scene" --out "$work/$size.jsonl.tmp" >"$work/episodes_$size.log" 2>&1
  mv "$work/$size.jsonl.tmp" "$work/$size.jsonl"
done
# Alternating small and medium houses, so every part of the run has both sizes (sed, not head:
# head would close the pipe early and pipefail would end the script).
paste -d '\n' "$work/small.jsonl" "$work/medium.jsonl" | grep -v '^$' | sed -n "1,${wanted}p" >"$work/episodes.jsonl"
episodes=$(wc -l <"$work/episodes.jsonl")
if [ "$episodes" -lt "$wanted" ]; then
  echo "error: soak.sh: generated only $episodes of $wanted episodes (raise SOAK_PER_SCENE)" >&2
  exit 2
fi
n_planners=$(tr ',' '\n' <<<"$planners" | wc -l)
expected=$((episodes * n_planners))
echo "== soak: $episodes episodes x $n_planners planner(s) = $expected results expected"

/usr/bin/python3 scripts/soak_llm_server.py "$work/port" "$work/server_stats.json" 10 3 &
server_pid=$!
for _ in $(seq 50); do [ -s "$work/port" ] && break; sleep 0.1; done
port=$(cat "$work/port")
echo "== soak: LLM server on 127.0.0.1:$port (pid $server_pid)"

eval_cmd=("$bin" eval --episodes "$work/episodes.jsonl" --planners "$planners" --out "$out"
  --jobs "$jobs" --max-steps "$max_steps" --backend openai --llm-url "http://127.0.0.1:$port/v1"
  --llm-timeout 2)

count() { [ -f "$results" ] && wc -l <"$results" || echo 0; }

# Samples the eval's RSS every 2 s: seconds since the soak began, run number, pid, RSS kB, results.
start=$SECONDS
sample_rss() {
  local run=$1 pid=$2
  while kill -0 "$pid" 2>/dev/null; do
    local rss
    rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
    [ -n "$rss" ] && printf '%d\t%d\t%d\t%d\t%d\n' $((SECONDS - start)) "$run" "$pid" "$rss" "$(count)" >>"$rss_log"
    sleep 2
  done
}
printf 'seconds\trun\tpid\trss_kb\tresults\n' >"$rss_log"

run=0
for at in $kills_at; do
  run=$((run + 1))
  "${eval_cmd[@]}" >"$work/eval_$run.log" 2>&1 &
  eval_pid=$!
  sample_rss "$run" "$eval_pid" &
  sampler_pid=$!
  while [ "$(count)" -lt "$at" ] && kill -0 "$eval_pid" 2>/dev/null; do sleep 0.5; done
  if ! kill -0 "$eval_pid" 2>/dev/null; then
    echo "soak: FAILED: run $run ended before $at results (see $work/eval_$run.log)"
    exit 1
  fi
  kill -9 "$eval_pid"
  wait "$eval_pid" 2>/dev/null || true
  wait "$sampler_pid" 2>/dev/null || true
  echo "== soak: run $run killed with SIGKILL at $(count) results"
done

run=$((run + 1))
"${eval_cmd[@]}" >"$work/eval_$run.log" 2>&1 &
eval_pid=$!
sample_rss "$run" "$eval_pid" &
sampler_pid=$!
status=0
wait "$eval_pid" || status=$?
eval_pid=
wait "$sampler_pid" 2>/dev/null || true
sampler_pid=
echo "== soak: run $run (the last resume) exited $status after $((SECONDS - start)) s"

fail=0
[ "$status" -eq 0 ] || { echo "soak: FAILED: the last run exited $status"; fail=1; }
got=$(count)
unique=$(/usr/bin/python3 -c '
import json, sys
keys = set()
for line in open(sys.argv[1]):
    r = json.loads(line)
    keys.add((r["episode_id"], r["planner"]))
print(len(keys))' "$results")
echo "soak: results: $got lines, $unique distinct (episode, planner), $expected expected"
[ "$got" -eq "$expected" ] && [ "$unique" -eq "$expected" ] || { echo "soak: FAILED: results lost or doubled"; fail=1; }
echo "soak: LLM requests served per phase: $(cat "$work/server_stats.json")"

# RSS of the last run (the longest): first, middle and last sample, and the peak.
rss_status=0
/usr/bin/python3 - "$rss_log" "$run" <<'EOF' || rss_status=$?
import sys
rows = [l.split("\t") for l in open(sys.argv[1]).read().splitlines()[1:]]
last = [r for r in rows if r[1] == sys.argv[2]]
for run in sorted({r[1] for r in rows}, key=int):
    s = [r for r in rows if r[1] == run]
    mb = [int(r[3]) / 1024 for r in s]
    print(f"soak: run {run}: {len(s)} samples, RSS start {mb[0]:.1f} MB, middle {mb[len(mb) // 2]:.1f} MB, "
          f"end {mb[-1]:.1f} MB, peak {max(mb):.1f} MB, results {s[0][4]} -> {s[-1][4]}")
if len(last) >= 10:
    mb = [int(r[3]) / 1024 for r in last]
    print(f"soak: last run RSS at 10 % / 50 % / 100 % of its samples: {mb[len(mb) // 10]:.1f} / "
          f"{mb[len(mb) // 2]:.1f} / {mb[-1]:.1f} MB")
    # Flat: the second half of the last run grows by less than 10 % over its first sample there.
    half = mb[len(mb) // 2:]
    growth = (half[-1] - half[0]) / half[0]
    print(f"soak: last run RSS growth over its second half: {100 * growth:+.1f} %")
    sys.exit(0 if growth < 0.10 else 3)
EOF
[ "$rss_status" -eq 0 ] || { echo "soak: FAILED: RSS grows"; fail=1; }
[ "$fail" -eq 0 ] && echo "soak: passed" || echo "soak: FAILED"
exit $fail
