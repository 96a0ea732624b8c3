"""``itr bench fleet``: several ``itr serve --tcp`` processes on one Redis, robots that reconnect to
another server whenever theirs dies, and a chaos loop that stops and restarts servers: a crash
(SIGKILL) and a clean stop (SIGTERM, as a rolling restart does) in turn.

Each robot runs one dialogue to the end, numbering its answers (``turn``); a load balancer
moves it to a random server now and then; when a request
fails because its server died, it connects to another server and sends the same answer
again, which the store either applied already (the stored reply comes back) or not. At the
end every robot's stored transcript is compared with the answers the robot saw
acknowledged: an acknowledged answer missing is *lost*, an answer present twice is *applied
twice*; both must be 0.
"""

from __future__ import annotations

import itertools
import random
import shutil
import signal
import socket
import statistics
import subprocess
import tempfile
import threading
import time
from dataclasses import dataclass, field
from typing import Any

from ..errors import ItrError, ProtocolError
from ..prompts import Prompt
from ..serve.client import RESEND, Client
from ..simulate import truthful_answer
from ..testing import random_scene
from .processes import start_server, stop_server

__all__ = ["bench_fleet"]

MOVE = 0.3  # chance that a robot's next answer goes to another server (as behind a load balancer)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class Redis:
    """A redis-server of our own on loopback, in a temporary folder, no persistence."""

    def __init__(self) -> None:
        binary = shutil.which("redis-server")
        if binary is None:
            raise ItrError("the fleet benchmark needs redis-server (make test installs it; or give --redis URL)")
        self.dir = tempfile.TemporaryDirectory()
        self.port = _free_port()
        self.proc = subprocess.Popen([binary, "--port", str(self.port), "--bind", "127.0.0.1", "--save", "",
                                      "--appendonly", "no", "--dir", self.dir.name], stdout=subprocess.DEVNULL)
        for _ in range(200):
            try:
                with socket.create_connection(("127.0.0.1", self.port), timeout=0.2):
                    return
            except OSError:
                time.sleep(0.05)
        raise ItrError("redis-server did not start")

    @property
    def url(self) -> str:
        return f"redis://127.0.0.1:{self.port}/0"

    def stop(self) -> None:
        self.proc.terminate()
        self.proc.wait(timeout=10)
        self.dir.cleanup()


class Fleet:
    """``n`` servers on one store; ``ports()`` are those up now."""

    def __init__(self, n: int, store: str) -> None:
        self.store = store
        self.lock = threading.Lock()
        self.procs: list[subprocess.Popen[bytes] | None] = [None] * n
        self.port_of: list[int] = [0] * n
        self.kills = 0
        self.clean_stops = 0
        for i in range(n):
            self.start(i)

    def start(self, i: int) -> None:
        proc, port = start_server("--store", self.store)
        with self.lock:
            self.procs[i], self.port_of[i] = proc, port

    def kill(self, i: int, sig: int = signal.SIGKILL) -> None:
        """Stop server ``i`` with ``sig``: SIGKILL (a crash), or SIGTERM (a clean stop: what is in
        progress is answered, a new request gets ``stopping``)."""
        with self.lock:
            proc, self.procs[i], self.port_of[i] = self.procs[i], None, 0
        if proc is not None:
            proc.send_signal(sig)
            proc.wait(timeout=60)
            if sig == signal.SIGKILL:
                self.kills += 1
            else:
                self.clean_stops += 1

    def ports(self) -> list[int]:
        with self.lock:
            return [p for p in self.port_of if p]

    def stop(self) -> None:
        for i in range(len(self.procs)):
            with self.lock:
                proc = self.procs[i]
            if proc is not None:
                stop_server(proc)


@dataclass
class Robot:
    seed: int
    acknowledged: list[str] = field(default_factory=list)
    latencies: list[float] = field(default_factory=list)
    reconnects: int = 0
    repeated: int = 0
    session: str = ""
    outcome: str = ""


def _connect(fleet: Fleet, rng: random.Random, robot: Robot) -> Client:
    while True:
        ports = fleet.ports()
        if ports:
            try:
                return Client.connect(rng.choice(ports), timeout=30)
            except OSError:
                pass
        robot.reconnects += 1
        time.sleep(0.05)


def _robot(fleet: Fleet, robot: Robot, flow: str, think: float) -> None:
    rng = random.Random(robot.seed)
    scene = random_scene(robot.seed, 3 + robot.seed % 10)
    target = scene.objects[robot.seed % len(scene.objects)]
    client = _connect(fleet, rng, robot)
    reply: dict[str, Any] | None = None
    while reply is None:  # a start whose reply is lost is started again (an orphan, not a lost answer)
        try:
            reply = client.request("start", scene=scene.to_dict(), flow=flow)
        except (OSError, ProtocolError):
            client.close()
            client = _connect(fleet, rng, robot)
    robot.session = reply["session"]
    while not reply["finished"]:
        text = truthful_answer(Prompt.from_dict(reply["prompt"]), target, scene)
        time.sleep(think * rng.uniform(0.5, 1.5))  # the person thinks; servers may die meanwhile
        if rng.random() < MOVE:  # a load balancer sends this robot to another server
            client.close()
            client = _connect(fleet, rng, robot)
        turn = len(robot.acknowledged) + 1
        while True:
            t0 = time.perf_counter()
            try:
                reply = client.request("answer", session=robot.session, text=text, turn=turn)
                break
            except (OSError, ProtocolError) as exc:  # the server died (or the reply was lost): another one
                if isinstance(exc, ProtocolError) and exc.code not in RESEND:
                    raise
                client.close()
                client = _connect(fleet, rng, robot)
                robot.reconnects += 1
        robot.latencies.append(time.perf_counter() - t0)
        robot.repeated += bool(reply.get("repeated"))
        robot.acknowledged.append(text)
    robot.outcome = reply["result"]["outcome"]
    client.close()


def _chaos(fleet: Fleet, every: float, stop: threading.Event, seed: int) -> None:
    rng = random.Random(seed)
    for n in itertools.count():
        if stop.wait(every):
            return
        i = rng.randrange(len(fleet.procs))
        fleet.kill(i, signal.SIGKILL if n % 2 == 0 else signal.SIGTERM)
        fleet.start(i)


def _audit(fleet: Fleet, robots: list[Robot]) -> tuple[int, int]:
    """(acknowledged answers lost, answers applied twice), from the stored transcripts."""
    lost = twice = 0
    with Client.connect(fleet.ports()[0]) as client:
        for robot in robots:
            snapshot = client.request("snapshot", session=robot.session)["snapshot"]
            said = [t["text"] for t in snapshot["transcript"] if t["role"] == "person"]
            matched, rest = 0, iter(said)  # the acknowledged answers, in order, within what was stored
            for text in robot.acknowledged:
                if any(text == stored for stored in rest):
                    matched += 1
            lost += len(robot.acknowledged) - matched
            twice += len(said) - matched
    return lost, twice


def bench_fleet(*, servers: int = 3, robots: int = 300, chaos: float = 2.0, redis: str | None = None,
                flow: str = "thesis", seed: int = 50_000, think: float = 1.0) -> dict[str, Any]:
    """Run the fleet (see the module's docstring); ``chaos`` seconds between kills (0: none); each
    robot's person takes ``think`` seconds on average (half to one and a half) per answer."""
    own = None if redis else Redis()
    store = redis or (own.url if own else "")
    fleet = Fleet(servers, store)
    stop = threading.Event()
    chaos_thread = threading.Thread(target=_chaos, args=(fleet, chaos, stop, seed), daemon=True) if chaos else None
    team = [Robot(seed + i) for i in range(robots)]
    errors: list[BaseException] = []

    def run(robot: Robot) -> None:
        try:
            _robot(fleet, robot, flow, think)
        except BaseException as exc:  # reported in the result, not lost in a thread
            errors.append(exc)

    t0 = time.perf_counter()
    try:
        if chaos_thread:
            chaos_thread.start()
        threads = [threading.Thread(target=run, args=(r,)) for r in team]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        wall = time.perf_counter() - t0
        stop.set()
        if chaos_thread:
            chaos_thread.join()
        if errors:
            raise ItrError(f"{len(errors)} robots failed; the first: {type(errors[0]).__name__}: {errors[0]}")
        lost, twice = _audit(fleet, team)
    finally:
        stop.set()
        fleet.stop()
        if own:
            own.stop()
    latencies = sorted(x for r in team for x in r.latencies)
    n = len(latencies)
    return {"servers": servers, "robots": robots, "chaos_every_s": chaos, "kills": fleet.kills,
            "clean_stops": fleet.clean_stops,
            "seconds": round(wall, 2), "dialogues_finished": sum(1 for r in team if r.outcome),
            "identified": sum(1 for r in team if r.outcome == "identified"), "answers": n,
            "acknowledged_lost": lost, "applied_twice": twice,
            "resent_and_found_applied": sum(r.repeated for r in team), "think_s": think,
            "reconnects": sum(r.reconnects for r in team),
            "turn_latency_ms": {"p50": round(1000 * statistics.median(latencies), 2),
                                "p99": round(1000 * latencies[min(int(0.99 * n), n - 1)], 2)} if n else {}}
