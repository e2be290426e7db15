#!/usr/bin/env python3
"""Opens a page of yard-view in headless Chromium and reads back what it drew, through the
DevTools protocol (a WebSocket, spoken here with the standard library alone): waits until the
page's window.yardView.drawn is at tick T or later (or, with --exact, at T), then writes
{"drawn": ..., "tick_text": ...} as JSON. A live page follows the event stream, which never
ends, so Chromium's --dump-dom cannot be used on it.

  page_probe.py URL OUT T [--exact] [--seconds S]
"""
import base64
import json
import os
import re
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import time
import urllib.parse
import urllib.request


class WebSocket:
    def __init__(self, url):
        parts = urllib.parse.urlparse(url)
        self.sock = socket.create_connection((parts.hostname, parts.port), timeout=30)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall((f"GET {parts.path} HTTP/1.1\r\nHost: {parts.netloc}\r\nUpgrade: websocket\r\n"
                           f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n").encode())
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(4096)
            if not chunk:
                raise RuntimeError("DevTools closed the connection during the handshake")
            head += chunk
        if b" 101 " not in head.split(b"\r\n")[0]:
            raise RuntimeError("DevTools refused the WebSocket: " + head.split(b"\r\n")[0].decode())
        self.buffer = head.split(b"\r\n\r\n", 1)[1]

    def send(self, text):
        data = text.encode()
        mask = os.urandom(4)
        header = bytes([0x81])
        if len(data) < 126:
            header += bytes([0x80 | len(data)])
        elif len(data) < 65536:
            header += bytes([0x80 | 126]) + struct.pack(">H", len(data))
        else:
            header += bytes([0x80 | 127]) + struct.pack(">Q", len(data))
        self.sock.sendall(header + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))

    def _read(self, n):
        while len(self.buffer) < n:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise RuntimeError("DevTools closed the connection")
            self.buffer += chunk
        out, self.buffer = self.buffer[:n], self.buffer[n:]
        return out

    def receive(self):
        message = b""
        while True:
            first, second = self._read(2)
            length = second & 0x7F
            if length == 126:
                length = struct.unpack(">H", self._read(2))[0]
            elif length == 127:
                length = struct.unpack(">Q", self._read(8))[0]
            message += self._read(length)
            if first & 0x80:
                return message.decode()


class Page:
    def __init__(self, ws):
        self.ws, self.next_id = ws, 0

    def evaluate(self, expression):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": "Runtime.evaluate",
                                 "params": {"expression": expression, "returnByValue": True}}))
        while True:
            reply = json.loads(self.ws.receive())
            if reply.get("id") == self.next_id:
                return reply["result"]["result"].get("value")


def page_target(port, deadline):
    while time.time() < deadline:
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=5) as reply:
                pages = [t for t in json.load(reply) if t["type"] == "page"]
            if pages:
                return pages[0]["webSocketDebuggerUrl"]
        except OSError:
            pass
        time.sleep(0.1)
    raise RuntimeError("Chromium showed no page")


def main():
    url, out, tick = sys.argv[1], sys.argv[2], int(sys.argv[3])
    exact = "--exact" in sys.argv
    seconds = float(sys.argv[sys.argv.index("--seconds") + 1]) if "--seconds" in sys.argv else 60.0
    profile = tempfile.mkdtemp(prefix="page-probe-")
    browser = subprocess.Popen(["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--remote-debugging-port=0",
                                f"--user-data-dir={profile}", "--window-size=1400,800", url],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + seconds
    try:
        port = None
        while port is None and time.time() < deadline:
            line = browser.stderr.readline()
            if not line:
                raise RuntimeError("Chromium exited before its DevTools listened")
            found = re.search(r"DevTools listening on ws://127\.0\.0\.1:(\d+)/", line)
            port = found and found.group(1)
        page = Page(WebSocket(page_target(port, deadline)))
        # One expression, so that a playing page cannot move on between what it drew and what it shows.
        probe = ("({drawn: window.yardView && window.yardView.drawn, tick_text: document.getElementById('tick').textContent,"
                 " error: document.getElementById('error').hidden ? '' : document.getElementById('error').textContent})")
        seen = None
        while time.time() < deadline:
            seen = page.evaluate(probe)
            if seen is None:  # the document is not there yet
                time.sleep(0.1)
                continue
            if seen.get("error"):
                sys.exit("page-probe: the page shows an error: " + seen["error"])
            drawn = seen.get("drawn")
            if drawn and (drawn["t"] == tick if exact else drawn["t"] >= tick):
                break
            time.sleep(0.1)
        else:
            last = (seen or {}).get('drawn') or {}
            sys.exit(f"page-probe: after {seconds} s the page drew tick {last.get('t')}, not {tick}")
        with open(out, "w") as f:
            json.dump({"drawn": seen["drawn"], "tick_text": seen["tick_text"]}, f)
        print(f"page-probe: the page drew tick {seen['drawn']['t']}")
    finally:
        browser.kill()
        browser.wait()
        shutil.rmtree(profile, ignore_errors=True)


main()
