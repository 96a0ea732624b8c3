"""``itr web`` in a real browser: Debian's headless Chromium through selenium, the page served
by a real ``itr web`` process whose app is the screen of a real ``itr serve``. The page draws
the app on a canvas, so what it shows is read from the bytes the page received over its
websocket (Chrome's performance log) and from the server's session; a screenshot of each
size is saved (``ITR_SCREENSHOTS=DIR`` keeps them)."""

from __future__ import annotations

import base64
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import urllib.error
import urllib.request
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from ..helpers import Robot

WEB = [sys.executable, "-m", "itr_engine.cli", "web"]
PHONE, DESKTOP = (400, 640), (1280, 800)  # window sizes: 55x23 cells (the compact layout), and 142x31


def _need_chromium() -> None:
    pytest.importorskip("selenium", reason="selenium is not installed (make setup installs it)")
    if shutil.which("chromium") is None or shutil.which("chromedriver") is None:
        if os.environ.get("CI"):
            pytest.fail("chromium and chromium-driver are not installed; make services installs them (Debian)")
        pytest.skip("Debian's chromium and chromium-driver are not installed (make services installs them)")


class Web:
    """An ``itr web`` process on a free loopback port."""

    def __init__(self, *args: str) -> None:
        self.proc = subprocess.Popen([*WEB, "--port", "0", *args], stdout=subprocess.DEVNULL,
                                     stderr=subprocess.PIPE, text=True)
        assert self.proc.stderr is not None
        line = ""
        while "serving" not in line:
            line = self.proc.stderr.readline()
            assert line, "itr web ended before it served"
        found = re.search(r"(http://127\.0\.0\.1:\d+)(/\S*)", line)
        assert found, line
        self.base, self.path = found.group(1), found.group(2)

    def stop(self) -> None:
        self.proc.terminate()
        self.proc.wait(timeout=30)
        assert self.proc.stderr is not None
        self.proc.stderr.close()


@pytest.fixture
def web(robot: Robot) -> Iterator[Web]:
    served = Web("--connect", robot.url)
    yield served
    served.stop()


class Page:
    """A headless Chromium window on the page, with its network log."""

    def __init__(self, url: str, size: tuple[int, int]) -> None:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service

        options = webdriver.ChromeOptions()
        for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                    f"--window-size={size[0]},{size[1]}"):
            options.add_argument(arg)
        options.set_capability("goog:loggingPrefs", {"performance": "ALL"})
        self.driver = webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=options)
        self.driver.set_page_load_timeout(30)
        self.events: list[dict[str, Any]] = []
        self.screen = ""  # what the page was sent to draw, as text
        self.driver.get(url)

    def _read(self) -> None:
        for entry in self.driver.get_log("performance"):
            event = json.loads(entry["message"])["message"]
            self.events.append(event)
            if event["method"] == "Network.webSocketFrameReceived":
                frame = event["params"]["response"]
                data = frame["payloadData"]
                raw = base64.b64decode(data) if frame.get("opcode") == 2 else data.encode()
                self.screen += re.sub(r"\x1b\[[0-9;?]*[A-Za-z]", "", raw.decode("utf-8", "replace"))

    def until_shown(self, text: str, seconds: float = 60.0) -> None:
        """Wait until the page has been sent ``text`` to draw (a bounded wait, not a timing)."""
        from selenium.webdriver.support.wait import WebDriverWait

        def shown(_: Any) -> bool:
            self._read()
            return text in self.screen

        WebDriverWait(self.driver, seconds, poll_frequency=0.1).until(shown, f"the page never showed {text!r}")

    def type(self, text: str) -> None:
        from selenium.webdriver.common.by import By

        self.driver.find_element(By.CSS_SELECTOR, ".xterm-helper-textarea").send_keys(text)

    def hosts(self) -> set[str]:
        """Every host the page sent a request to (documents, scripts, fonts, websockets)."""
        self._read()
        urls = [e["params"]["request"]["url"] for e in self.events if e["method"] == "Network.requestWillBeSent"]
        urls += [e["params"]["url"] for e in self.events if e["method"] == "Network.webSocketCreated"]
        return {re.sub(r"^(\w+://[^/:]+).*", r"\1", u) for u in urls if not u.startswith("data:")}

    def close(self) -> None:
        self.driver.quit()


def _keep(page: Page, tmp_path: Path, name: str) -> Path:
    path = tmp_path / name
    assert page.driver.save_screenshot(str(path))
    keep = os.environ.get("ITR_SCREENSHOTS")
    if keep:
        Path(keep).mkdir(parents=True, exist_ok=True)
        shutil.copy(path, Path(keep) / name)
    return path


@pytest.mark.parametrize("size", [PHONE, DESKTOP], ids=["phone", "desktop"])
def test_a_whole_dialogue_typed_in_the_browser_finds_the_object(robot: Robot, web: Web, size: tuple[int, int],
                                                                tmp_path: Path) -> None:
    _need_chromium()
    page = Page(web.base + web.path, size)
    try:
        page.until_shown("What colour is it?")
        _keep(page, tmp_path, f"web-{size[0]}x{size[1]}-first.png")
        for answer, then in (("gren", "Which one is it?"), ("2", "Is this it"), ("yes", "Found it")):
            page.type(answer + "\n")
            page.until_shown(then)
            if answer == "gren":
                _keep(page, tmp_path, f"web-{size[0]}x{size[1]}-choose.png")
        shot = _keep(page, tmp_path, f"web-{size[0]}x{size[1]}-found.png")
        assert shot.stat().st_size > 5000
        hosts = page.hosts()
    finally:
        page.close()
    assert hosts == {"http://127.0.0.1", "ws://127.0.0.1"}  # nothing from outside the machine
    with robot.client() as client:  # the dialogue the page played is the server's session
        sid = client.request("sessions", limit=1)["sessions"][0]["session"]
        view = client.request("view", session=sid, frame=False)
    assert view["result"]["outcome"] == "identified" and view["turn"] == 3
    assert view["history"][-1]["text"].startswith("Found it: the green rectangle at top right")


def test_a_token_guards_the_page_and_its_websocket(robot: Robot, tmp_path: Path) -> None:
    token = tmp_path / "web-token"
    token.write_text("s3cret-Token\n")
    served = Web("--web-token-file", str(token), "--connect", robot.url)
    try:
        assert served.path == "/?token=s3cret-Token"  # the URL printed carries it
        for path, status in (("/", 401), ("/?token=wrong", 401), ("/ws/-", 403), ("/ws/wrong", 403),
                             ("/?token=s3cret-Token", 200)):
            try:
                with urllib.request.urlopen(served.base + path, timeout=10) as reply:
                    got, body = reply.status, reply.read().decode()
            except urllib.error.HTTPError as exc:
                got, body = exc.code, exc.read().decode()
            assert got == status, path
            if path.startswith("/?") or path == "/":
                assert ("data-session-websocket-url" in body) == (status == 200)
                assert ('name="token"' in body) == (status == 401)
                assert "https://" not in body and "http://" not in body.replace("http://www.w3.org", "")
    finally:
        served.stop()


def test_the_tui_options_are_checked_before_anything_is_served() -> None:
    for args, words in ((["--bogus"], "unrecognized arguments: --bogus"),
                        (["--connect", "nowhere"], "give tcp://HOST:PORT or unix:PATH")):
        done = subprocess.run([*WEB, "--port", "0", *args], capture_output=True, text=True, timeout=60)
        assert done.returncode == 2 and words in done.stderr and "serving" not in done.stderr


def test_beyond_loopback_a_token_is_made_unless_refused() -> None:
    from itr_tui.web import _parser, _token

    p = _parser()
    assert _token(p.parse_args([]), p) is None  # loopback: none needed
    made = _token(p.parse_args(["--host", "0.0.0.0"]), p)
    assert made is not None and len(made) >= 20 and made != _token(p.parse_args(["--host", "0.0.0.0"]), p)
    assert _token(p.parse_args(["--host", "0.0.0.0", "--no-token"]), p) is None


def _children(pid: int) -> list[int]:
    """The processes whose parent is ``pid`` (from /proc)."""
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rpartition(")")[2].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            out.append(int(stat.parent.name))
    return out


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()[0] != "Z"
    except OSError:
        return False


def _page_app(served: Web) -> tuple[int, Any]:
    """Open the page's websocket (no browser: the bytes only) until its app has drawn; the app's pid."""
    import socket

    host, port = served.base.removeprefix("http://").split(":")
    sock = socket.create_connection((host, int(port)), timeout=30)
    sock.sendall(f"GET /ws/-?width=80&height=24 HTTP/1.1\r\nHost: {host}:{port}\r\nUpgrade: websocket\r\n"
                 "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                 "Sec-WebSocket-Version: 13\r\n\r\n".encode())
    got = b""
    while len(got) < 8000:  # the app is up and has drawn its screen (waiting for the robot's dialogue)
        chunk = sock.recv(65536)
        assert chunk, got[:300]
        got += chunk
    apps = [c for sh in _children(served.proc.pid) for c in [sh, *_children(sh)]]
    tui = [p for p in apps if "tui" in Path(f"/proc/{p}/cmdline").read_text().split("\0")
           and "python" in Path(f"/proc/{p}/cmdline").read_text().split("\0")[0]]
    assert len(tui) == 1, apps
    return tui[0], sock


def _ends(pid: int, seconds: float = 30.0) -> bool:
    import time

    deadline = time.monotonic() + seconds  # a bounded wait for the end, not a timing
    while _alive(pid) and time.monotonic() < deadline:
        time.sleep(0.1)
    return not _alive(pid)


@pytest.mark.parametrize("how", ["web-killed", "web-stopped", "sigterm"])
def test_the_page_app_ends_when_its_page_goes_and_on_sigterm(robot: Robot, how: str) -> None:
    served = Web("--connect", robot.url, "--session", "newest")  # no session: the app waits for one
    try:
        pid, sock = _page_app(served)
        if how == "web-killed":  # the page's itr web gone at once: its pipes hang up
            served.proc.kill()
            served.proc.wait(timeout=30)
            assert served.proc.stderr is not None
            served.proc.stderr.close()
        elif how == "web-stopped":  # itr web stopped (SIGTERM) with the page open: it ends, and so does the page
            served.proc.terminate()
            served.proc.wait(timeout=20)  # (not the 60 s aiohttp would wait for the page to go)
            assert served.proc.stderr is not None
            served.proc.stderr.close()
        else:
            os.kill(pid, signal.SIGTERM)
        ended = _ends(pid)
        if not ended:
            os.kill(pid, signal.SIGKILL)
        sock.close()
        assert ended, f"the page's itr tui ({how}) is still running"
    finally:
        if served.proc.poll() is None:
            served.stop()


def _handshake(served: Web, path: str, **headers: str) -> str:
    """The status line ``itr web`` answers a websocket handshake (or a page request) with."""
    import socket

    host, port = served.base.removeprefix("http://").split(":")
    fields = {"Host": f"{host}:{port}", **{k.replace("_", "-"): v for k, v in headers.items()}}
    if path.startswith("/ws/"):
        fields |= {"Upgrade": "websocket", "Connection": "Upgrade", "Sec-WebSocket-Version": "13",
                   "Sec-WebSocket-Key": "dGhlIHNhbXBsZSBub25jZQ=="}
    with socket.create_connection((host, int(port)), timeout=30) as sock:
        sock.sendall((f"GET {path} HTTP/1.1\r\n" + "".join(f"{k}: {v}\r\n" for k, v in fields.items())
                      + "\r\n").encode())
        return sock.recv(65536).decode("latin-1").split("\r\n")[0]


def test_only_the_servers_own_page_may_open_the_app(robot: Robot) -> None:
    served = Web("--connect", robot.url)
    port = served.base.rpartition(":")[2]
    try:
        for path, headers, status in (
                ("/ws/-", {"Origin": "http://evil.example"}, "403"),  # another site's page in the user's browser
                ("/ws/-", {"Origin": f"http://evil.example:{port}"}, "403"),
                ("/ws/-", {"Host": f"evil.example:{port}", "Origin": f"http://evil.example:{port}"}, "403"),
                ("/", {"Host": f"evil.example:{port}"}, "403"),  # a name resolved here (DNS rebinding)
                ("/ws/-", {"Origin": f"http://127.0.0.1:{port}"}, "101"),
                ("/ws/-", {"Host": f"localhost:{port}", "Origin": f"http://localhost:{port}"}, "101"),
                ("/", {"Host": f"localhost:{port}"}, "200"),
                ("/", {}, "200")):
            line = _handshake(served, path, **headers)
            assert line.split()[1] == status, (path, headers, line)
    finally:
        served.stop()
