#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""A misbehaving OpenAI-compatible LLM server on the loopback, for scripts/soak.sh.

It never answers well. Time is cut into phases of PHASE seconds that cycle through
  garbage  200 with a body that is not a usable answer (prose, broken JSON, 1 MiB of '[', ...)
  500      HTTP 500
  slow     waits SLOW seconds (longer than the client's --llm-timeout), then answers
  drip     sends the headers, then one byte of the body every 0.2 s
  down     the listening socket is closed: connections are refused
Usage: soak_llm_server.py PORT_FILE STATS_FILE [PHASE [SLOW]]
The port it bound (on 127.0.0.1, chosen by the OS) is written to PORT_FILE; the requests served
per phase are rewritten to STATS_FILE (JSON) after every request. Stops on SIGTERM.
"""
import json
import os
import signal
import socket
import sys
import threading
import time

MODES = ["garbage", "500", "slow", "drip", "down"]
GARBAGE = [
    b"I think the answer is probably a chair, but I am not sure.",
    b'{"choices": [{"message": {"content": "{\\"category\\": "}}]',
    b'{"choices": [{"message": {"content": "' + b"[" * (1 << 20) + b'"}}]}',
    b'{"choices": [{"message": {"content": "{\\"scores\\": {\\"chair\\": \\"high\\"}}"}}]}',
    b'{"choices": []}',
    b"\xff\xfe\x00 not utf-8 \xc3\x28",
    b'{"choices": [{"message": {"content": "' + b"{" * 100000 + b'"}}]}',
]


class Server:
    def __init__(self, phase_s, slow_s, stats_file):
        self.phase_s = phase_s
        self.slow_s = slow_s
        self.stats_file = stats_file
        self.start = time.monotonic()
        self.lock = threading.Lock()
        self.counts = {m: 0 for m in MODES}
        self.garbage_index = 0
        self.port = 0

    def mode(self):
        return MODES[int((time.monotonic() - self.start) / self.phase_s) % len(MODES)]

    def count(self, mode):
        with self.lock:
            self.counts[mode] += 1
            with open(self.stats_file + ".tmp", "w") as f:
                json.dump(self.counts, f)
            os.replace(self.stats_file + ".tmp", self.stats_file)

    def next_garbage(self):
        with self.lock:
            body = GARBAGE[self.garbage_index % len(GARBAGE)]
            self.garbage_index += 1
        return body

    def handle(self, conn):
        try:
            conn.settimeout(30)
            data = b""
            while b"\r\n\r\n" not in data:
                chunk = conn.recv(65536)
                if not chunk:
                    return
                data += chunk
            head, _, body = data.partition(b"\r\n\r\n")
            length = 0
            for line in head.split(b"\r\n")[1:]:
                name, _, value = line.partition(b":")
                if name.strip().lower() == b"content-length":
                    length = int(value.strip())
            while len(body) < length:
                chunk = conn.recv(65536)
                if not chunk:
                    return
                body += chunk
            mode = self.mode()
            if mode == "down":  # the listener is closing; refuse this one too
                return
            self.count(mode)
            if mode == "500":
                self.reply(conn, b"500 Internal Server Error", b'{"error": "internal"}')
            elif mode == "garbage":
                self.reply(conn, b"200 OK", self.next_garbage())
            elif mode == "slow":
                time.sleep(self.slow_s)
                self.reply(conn, b"200 OK", GARBAGE[0])
            elif mode == "drip":
                payload = GARBAGE[3]
                conn.sendall(b"HTTP/1.1 200 OK\r\nContent-Type: application/json\r\nContent-Length: "
                             + str(len(payload)).encode() + b"\r\nConnection: close\r\n\r\n")
                for i in range(len(payload)):
                    conn.sendall(payload[i:i + 1])
                    time.sleep(0.2)
        except OSError:
            pass  # the client gave up (its timeout): expected
        finally:
            conn.close()

    @staticmethod
    def reply(conn, status, body):
        conn.sendall(b"HTTP/1.1 " + status + b"\r\nContent-Type: application/json\r\nContent-Length: "
                     + str(len(body)).encode() + b"\r\nConnection: close\r\n\r\n" + body)

    def listen(self):
        s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        s.bind(("127.0.0.1", self.port))
        self.port = s.getsockname()[1]
        s.listen(64)
        s.settimeout(0.2)
        return s

    def serve(self, port_file):
        listener = self.listen()
        with open(port_file, "w") as f:
            f.write(str(self.port))
        while True:
            if self.mode() == "down":
                if listener is not None:
                    listener.close()
                    listener = None
                time.sleep(0.1)
                continue
            if listener is None:
                listener = self.listen()
            try:
                conn, _ = listener.accept()
            except socket.timeout:
                continue
            threading.Thread(target=self.handle, args=(conn,), daemon=True).start()


def main():
    if len(sys.argv) < 3:
        sys.stderr.write("usage: soak_llm_server.py PORT_FILE STATS_FILE [PHASE_S [SLOW_S]]\n")
        sys.exit(2)
    phase = float(sys.argv[3]) if len(sys.argv) > 3 else 10.0
    slow = float(sys.argv[4]) if len(sys.argv) > 4 else 3.0
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    Server(phase, slow, sys.argv[2]).serve(sys.argv[1])


if __name__ == "__main__":
    main()
