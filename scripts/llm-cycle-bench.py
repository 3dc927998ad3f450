#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Planning-cycle time of `ssr` with a slow LLM, sync vs async (docs/llm-backend.md, issue 15).

Starts a loopback OpenAI-compatible server (http.server) that answers every relevance request
after --delay seconds with a valid score for each label it was asked about (parse requests are
answered at once with "none", so parsing falls back to the knowledge base and costs no delay),
runs `ssrzson eval --planners ssr` on the same generated episodes once per --llm-mode, and prints
per mode: the per-cycle planning time (mean over episodes of each episode's p95, and the max over
all cycles), the part of it spent waiting on the LLM, and how many LLM answers the planner used.

  /usr/bin/python3 scripts/llm-cycle-bench.py --ssrzson build/release/ssrzson --episodes 4
"""
import argparse
import http.server
import json
import os
import re
import subprocess
import sys
import tempfile
import threading
import time


class SlowLlm(http.server.BaseHTTPRequestHandler):
    delay_s = 2.0
    requests = 0

    def do_POST(self):
        body = json.loads(self.rfile.read(int(self.headers.get("Content-Length", 0))) or b"{}")
        user = body.get("messages", [{}, {}])[-1].get("content", "")
        found = re.search(r"^Detected objects: (.*)$", user, re.M)
        if found:
            type(self).requests += 1
            time.sleep(self.delay_s)
            labels = re.findall(r'"([^"]*)"', found.group(1))
            content = json.dumps({"scores": [{"label": l, "score": 0.5, "reason": "slow test server"} for l in labels]})
        else:
            content = json.dumps({"category": "none"})
        reply = json.dumps({"choices": [{"index": 0, "message": {"role": "assistant", "content": content}}]}).encode()
        self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(reply)))
        self.end_headers()
        try:
            self.wfile.write(reply)
        except (BrokenPipeError, ConnectionResetError):
            pass  # the client gave up (its deadline, or the reasoner shutting down)

    def log_message(self, *args):
        pass


def run(cmd):
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit("error: %s: exit %d: %s" % (" ".join(cmd), done.returncode, done.stderr.strip()[-400:]))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ssrzson", default="build/release/ssrzson")
    ap.add_argument("--episodes", type=int, default=4, help="episodes (one generated medium house each)")
    ap.add_argument("--delay", type=float, default=2.0, help="seconds the server takes per relevance request")
    ap.add_argument("--max-steps", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--keep", help="also copy each mode's episodes.jsonl to KEEP.<mode>.jsonl")
    args = ap.parse_args()
    if args.episodes < 1 or args.delay < 0 or args.max_steps < 1:
        sys.exit("error: arguments: --episodes and --max-steps must be >= 1, --delay >= 0")
    SlowLlm.delay_s = args.delay
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), SlowLlm)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    url = "http://127.0.0.1:%d/v1" % server.server_address[1]
    with tempfile.TemporaryDirectory() as tmp:
        episodes = os.path.join(tmp, "episodes.jsonl")
        run([args.ssrzson, "episodes", "--scenes", os.path.join(tmp, "scenes"), "--generate", str(args.episodes),
             "--size", "medium", "--per-scene", "1", "--seed", str(args.seed), "--out", episodes])
        print("| --llm-mode | episodes | Plan ms (p95) | Plan ms (max) | LLM wait ms (p95) | LLM wait ms (max) "
              "| LLM requests | LLM answers used | SR (%) | wall s |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        for mode in ("sync", "async"):
            out = os.path.join(tmp, mode)
            before = SlowLlm.requests
            start = time.monotonic()
            run([args.ssrzson, "eval", "--episodes", episodes, "--scenes-dir", os.path.join(tmp, "scenes"),
                 "--planners", "ssr", "--jobs", "1", "--max-steps", str(args.max_steps), "--out", out,
                 "--backend", "openai", "--llm-url", url, "--llm-mode", mode])
            wall = time.monotonic() - start
            rows = [json.loads(l) for l in open(os.path.join(out, "episodes.jsonl"))]
            if args.keep:
                with open("%s.%s.jsonl" % (args.keep, mode), "w") as f:
                    f.writelines(json.dumps(r) + "\n" for r in rows)
            n = len(rows)
            p95 = sum(r["planning_ms"]["p95"] for r in rows) / n
            worst = max(r["planning_ms"]["max"] for r in rows)
            wait95 = sum(r["llm_wait_ms"]["p95"] for r in rows) / n
            wait_max = max(r["llm_wait_ms"]["max"] for r in rows)
            used = sum(r["counters"].get("llm_answers_used", 0) for r in rows)
            sr = 100.0 * sum(r["success"] for r in rows) / n
            print("| %s | %d | %.2f | %.1f | %.2f | %.1f | %d | %s | %.1f | %.1f |" % (
                mode, n, p95, worst, wait95, wait_max, SlowLlm.requests - before,
                used if mode == "async" else "all (waited)", sr, wall))
    server.shutdown()


if __name__ == "__main__":
    main()
