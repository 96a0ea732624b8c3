"""The JSON-lines protocol through real processes, over stdio and TCP loopback."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import cv2
import pytest

from itr_engine import Scene
from itr_engine.perception import generate_scene
from itr_engine.prompts import Prompt
from itr_engine.serve.client import Client, ProtocolError
from itr_engine.simulate import truthful_answer

from ..helpers import ROOT, SCENES, SERVE, TcpServer, stop_all

FIG6 = json.loads((SCENES / "figure6.json").read_text())


def _finish(client: Client, reply: dict, scene: Scene, target: int) -> dict:  # type: ignore[type-arg]
    obj = scene.by_id(target)
    while not reply["finished"]:
        text = truthful_answer(Prompt.from_dict(reply["prompt"]), obj, scene)
        reply = client.request("answer", session=reply["session"], text=text)
    return reply


def test_stdio_dialogue_to_the_end(tmp_path: Path) -> None:
    with Client.spawn([*SERVE, "--stdio", "--store", str(tmp_path / "s.db")]) as client:
        assert client.request("ping")["pong"] is True
        reply = client.request("start", scene=FIG6, flow="thesis")
        assert reply["prompt"]["kind"] == "shape"
        for text in ("square", "purple", "yes", "yes"):
            reply = client.request("answer", session=reply["session"], text=text)
        assert reply["finished"] and reply["result"]["outcome"] == "identified"
        assert reply["result"]["object"]["id"] == 0 and reply["result"]["questions"] == 3


def test_tcp_every_op(tcp_server: TcpServer, tmp_path: Path) -> None:
    image = tmp_path / "scene.png"
    g = generate_scene(3, n=5)
    cv2.imwrite(str(image), g.image)
    with tcp_server.client() as client:
        assert "adaptive" in client.request("flows")["flows"]
        found = client.request("perceive", image=str(image))["scene"]
        assert len(found["objects"]) == 5
        workload = client.request("workload", scene=FIG6)["workload"]
        assert len(workload["objects"]) == 6 and "scene_clutter" in workload
        reply = client.request("start", image=str(image), flow="adaptive")
        sid = reply["session"]
        assert client.request("prompt", session=sid)["prompt"] == reply["prompt"]
        snap = client.request("snapshot", session=sid)["snapshot"]
        copy = client.request("resume", snapshot=snap, flow="adaptive")
        assert copy["session"] != sid and copy["prompt"] == reply["prompt"]
        scene = Scene.from_dict(found)
        done = _finish(client, reply, scene, scene.ids[2])
        assert done["result"]["object"]["id"] == scene.ids[2]
        assert client.request("close", session=copy["session"])["closed"]
        with pytest.raises(ProtocolError, match="unknown_session"):
            client.request("prompt", session=copy["session"])


@pytest.mark.parametrize("transport", ["stdio", "tcp"])
def test_bad_requests_get_error_replies_and_the_server_goes_on(transport: str, tmp_path: Path) -> None:
    server = None
    if transport == "stdio":
        client = Client.spawn([*SERVE, "--stdio", "--store", str(tmp_path / "s.db")])
    else:
        server = TcpServer(str(tmp_path / "s.db")).start()
        client = server.client()
    try:
        cases = {
            "{not json": "bad_json",
            "[1, 2, 3]": "bad_request",
            '"just a string"': "bad_request",
            '{"op": "fly", "id": 1}': "unknown_op",
            '{"id": 2}': "unknown_op",
            '{"op": "answer", "id": 3, "session": "nope", "text": "red"}': "unknown_session",
            '{"op": "answer", "id": 4, "text": "red"}': "bad_request",
            '{"op": "answer", "id": 5, "session": 7, "text": "red"}': "bad_request",
            '{"op": "start", "id": 6}': "bad_request",
            '{"op": "start", "id": 7, "scene": {"width": 10}}': "bad_scene",
            '{"op": "start", "id": 8, "image": "/no/such.png"}': "bad_image",
            '{"op": "start", "id": 9, "scene": {"width": 10, "height": 10, "objects": []}, "flow": "nope"}':
                "unknown_flow",
            '{"op": "start", "id": 10, "camera": "zero"}': "bad_request",
            '{"op": "resume", "id": 11, "snapshot": {"format": 99}}': "bad_snapshot",
            "[" * 50 + "]" * 50: "too_deep",
            '{"op": "ping", "id": 12, "x": ' + "[" * 100000 + "]" * 100000 + "}": "too_deep",
            '{"op": "ping", "id": 13, "pad": "' + "x" * (1 << 20) + '"}': "too_large",
            "\xff\xfe garbage \x00": "bad_json",
        }
        for line, code in cases.items():
            reply = client.send_raw(line)
            assert reply.get("error", {}).get("code") == code, (line[:60], reply)
        assert client.request("ping")["pong"] is True
        reply = client.request("start", scene=FIG6, flow="thesis")
        assert reply["prompt"]["kind"] == "shape"
        assert client.request("answer", session=reply["session"], text="")["prompt"]["reprompt"] is True
    finally:
        client.close()
        if server is not None:
            server.stop()


def test_sigkill_mid_dialogue_then_resume_with_nothing_lost(tmp_path: Path) -> None:
    store = str(tmp_path / "sessions.db")
    first = TcpServer(store).start()
    sessions = []
    with first.client() as client:
        for _ in range(3):
            reply = client.request("start", scene=FIG6, flow="thesis")
            reply = client.request("answer", session=reply["session"], text="square")
            sessions.append(reply)
    first.kill()
    second = TcpServer(store).start()
    try:
        with second.client() as client:
            for reply in sessions:
                again = client.request("prompt", session=reply["session"])
                assert again["prompt"] == reply["prompt"]  # where it was
                assert again["prompt"]["candidates"] == [0, 1, 2, 3]
                for text in ("purple", "yes", "yes"):
                    again = client.request("answer", session=reply["session"], text=text)
                assert again["result"]["outcome"] == "identified" and again["result"]["questions"] == 3
    finally:
        second.stop()


def test_a_changed_flow_is_refused_or_restarted_as_the_flow_declares(tcp_server: TcpServer) -> None:
    with tcp_server.client() as client:
        for flow, expect in (("thesis", "refuse"), ("adaptive", "restart")):
            reply = client.request("start", scene=FIG6, flow=flow)
            client.request("answer", session=reply["session"], text="purple" if flow == "adaptive" else "square")
            snap = client.request("snapshot", session=reply["session"])["snapshot"]
            snap["digest"] = "0" * 16  # as if the flow file had been edited since
            if expect == "refuse":
                with pytest.raises(ProtocolError, match=r"flow_changed.*has changed"):
                    client.request("resume", snapshot=snap, flow=flow)
            else:
                again = client.request("resume", snapshot=snap, flow=flow)
                assert "changed since" in " ".join(again["prompt"]["messages"])
                assert again["prompt"]["candidates"] == [0, 1, 2, 3, 4, 5]


def test_two_servers_share_a_redis_store(redis_url: str) -> None:
    a, b = TcpServer(redis_url).start(), TcpServer(redis_url).start()
    try:
        with a.client() as ca, b.client() as cb:
            reply = ca.request("start", scene=FIG6, flow="thesis")
            ca.request("answer", session=reply["session"], text="square")
            reply = cb.request("answer", session=reply["session"], text="purple")  # the other process
            assert reply["prompt"]["candidates"] == [0, 1]
            for text in ("yes", "yes"):
                reply = cb.request("answer", session=reply["session"], text=text)
            assert reply["result"]["outcome"] == "identified"
    finally:
        stop_all(a, b)


def test_start_on_a_video_takes_its_latest_frame(tcp_server: TcpServer, tmp_path: Path) -> None:
    clip = tmp_path / "robot.avi"
    writer = cv2.VideoWriter(str(clip), cv2.VideoWriter_fourcc(*"MJPG"), 5, (640, 480))
    for seed, n in ((1, 3), (2, 6)):
        writer.write(generate_scene(seed, n=n).image)
    writer.release()
    with tcp_server.client() as client:
        reply = client.request("start", video=str(clip), flow="adaptive")
        assert len(reply["prompt"]["candidates"]) == 6  # the last frame, not the first


def test_a_client_in_another_language(tcp_server: TcpServer) -> None:
    node = shutil.which("node")
    if node is None:
        pytest.skip("node is not installed")
    done = subprocess.run([node, str(ROOT / "examples" / "client.js"), str(tcp_server.port),
                           str(SCENES / "figure6.json")], capture_output=True, text=True, timeout=60, check=False)
    assert done.returncode == 0, done.stderr
    assert "identified after 3 questions" in done.stdout


def test_serve_refuses_a_bad_address() -> None:
    done = subprocess.run([*SERVE, "--tcp", "127.0.0.1:notaport"], capture_output=True, text=True, timeout=30,
                          check=False)
    assert done.returncode == 1 and "--tcp wants [HOST:]PORT" in done.stderr and "Traceback" not in done.stderr
    done = subprocess.run([sys.executable, "-m", "itr_engine.cli", "serve", "--stdio", "--store", "/no/such/dir/x.db"],
                          capture_output=True, text=True, timeout=30, check=False, input="")
    assert done.returncode == 1 and "cannot open the session store" in done.stderr


def test_bench_serve_small() -> None:
    from itr_engine.bench.serve import bench_serve

    report = bench_serve(12)
    assert report["outcomes"] == {"identified": 12}
    assert report["requests"] >= 24 and report["latency_ms"]["p99"] >= report["latency_ms"]["p50"] > 0


@pytest.mark.parametrize("transport", ["stdio", "tcp"])
def test_a_negative_camera_index_is_refused_before_opencv_sees_it(transport: str, tmp_path: Path) -> None:
    """cv2.VideoCapture(-1) segfaults: one request line used to kill the server (exit 139)."""
    server = None
    if transport == "stdio":
        client = Client.spawn([*SERVE, "--stdio", "--store", "memory"])
    else:
        server = TcpServer("memory").start()
        client = server.client()
    try:
        for camera in (-1, -99, 64, 10**30):
            reply = client.send_raw(json.dumps({"op": "start", "id": 1, "camera": camera}))
            assert reply["error"]["code"] == "bad_image" and "camera index is 0 to 63" in reply["error"]["message"]
        assert client.request("ping")["pong"] is True
    finally:
        client.close()
        if server is not None:
            assert server.proc is not None and server.proc.poll() is None
            server.stop()


def _not_json(constant: str) -> None:
    raise AssertionError(f"{constant} in a reply")


def test_replies_are_strict_json(tmp_path: Path) -> None:
    with Client.spawn([*SERVE, "--stdio", "--store", "memory"]) as client:
        for line, code in (('{"op": "ping", "id": NaN}', "bad_json"), ('{"op": "ping", "id": [Infinity]}', "bad_json"),
                           ('{"op": "ping", "id": 1e999}', "bad_request")):
            client._writer.write(line + "\n")
            client._writer.flush()
            raw = client._reader.readline()
            reply = json.loads(raw, parse_constant=_not_json)  # a bare NaN or Infinity would raise
            assert reply["error"]["code"] == code
        assert client.request("ping")["pong"] is True


def test_a_client_names_flows_and_never_reaches_a_file(tmp_path: Path) -> None:
    """A flow path used to load any YAML-parsable file and echo its lines in errors
    ("unknown key 'root:*:...'"); now flows are names from the server's folders."""
    secret = tmp_path / "secret.yaml"
    secret.write_text("SECRET_LINE: x:0:0\n")
    mine = tmp_path / "flows"
    mine.mkdir()
    thesis = (ROOT / "itr_engine" / "dialogs" / "thesis.yaml").read_text()
    (mine / "mine.yaml").write_text(thesis.replace("flow: thesis", "flow: mine"))
    with Client.spawn([*SERVE, "--stdio", "--store", "memory", "--flows", str(mine), "--flow", "mine"]) as client:
        assert client.request("flows")["flows"] == ["mine"]
        for name in (str(secret), "../secret", "/etc/passwd", "thesis", "mine.yaml", "x" * 5000):
            for op in ("start", "workload"):
                reply = client.send_raw(json.dumps({"op": op, "id": 1, "flow": name, "scene": FIG6}))
                assert reply["error"]["code"] == "unknown_flow", reply
                assert "SECRET_LINE" not in reply["error"]["message"] and "known: mine" in reply["error"]["message"]
        reply = client.request("start", scene=FIG6)
        assert reply["prompt"]["kind"] == "shape"
        snap = client.request("snapshot", session=reply["session"])["snapshot"]
        refused = client.send_raw(json.dumps({"op": "resume", "id": 2, "snapshot": snap, "flow": str(secret)}))
        assert refused["error"]["code"] == "unknown_flow"


def test_a_subflow_stays_inside_its_flows_folder(tmp_path: Path) -> None:
    from itr_engine import FlowError
    from itr_engine.flow.load import load_flow

    (tmp_path / "outside.yaml").write_text("SECRET_LINE: x\n")
    inner = tmp_path / "flows"
    inner.mkdir()
    text = (ROOT / "itr_engine" / "dialogs" / "menu.yaml").read_text()
    for ref in ("../outside.yaml", str(tmp_path / "outside.yaml"), "../../../../etc/passwd"):
        (inner / "m.yaml").write_text(text.replace("find: thesis.yaml", f"find: {ref}"))
        with pytest.raises(FlowError, match="outside this flow's folder") as caught:
            load_flow(inner / "m.yaml")
        assert "SECRET_LINE" not in str(caught.value)


def test_images_only_from_the_servers_folders_or_inline(tmp_path: Path) -> None:
    """A client could perceive any image the server could read, and tell missing, directory and
    not-an-image apart; now one answer for every path outside --images, and inline images."""
    import base64

    allowed, other = tmp_path / "allowed", tmp_path / "other"
    allowed.mkdir()
    other.mkdir()
    g = generate_scene(3, n=4)
    for folder in (allowed, other):
        cv2.imwrite(str(folder / "scene.png"), g.image)
    (other / "notes.png").write_text("not an image")
    with Client.spawn([*SERVE, "--stdio", "--store", "memory", "--images", str(allowed)]) as client:
        assert len(client.request("perceive", image=str(allowed / "scene.png"))["scene"]["objects"]) == 4
        answers = set()
        for path in (other / "scene.png", other / "notes.png", other, other / "missing.png", "/etc/passwd",
                     allowed / ".." / "other" / "scene.png", "/dev/zero"):
            reply = client.send_raw(json.dumps({"op": "perceive", "id": 1, "image": str(path)}))
            answers.add((reply["error"]["code"], reply["error"]["message"]))
        assert len(answers) == 1 and next(iter(answers))[0] == "bad_image", answers
        data = base64.b64encode((allowed / "scene.png").read_bytes()).decode()
        reply = client.request("start", image_data=data, flow="adaptive")
        assert len(reply["prompt"]["candidates"]) == 4
        bad = client.send_raw(json.dumps({"op": "perceive", "id": 2, "image_data": "not base64!"}))
        assert bad["error"]["code"] == "bad_request"


def test_a_fifo_is_refused_not_read(tmp_path: Path) -> None:
    import os

    from itr_engine import ImageError
    from itr_engine.perception import load_frame

    fifo = tmp_path / "pipe.png"
    os.mkfifo(fifo)
    with pytest.raises(ImageError, match="not a regular file"):
        load_frame(fifo)  # used to block for ever, waiting for a writer


def test_a_white_reference_over_the_protocol(tmp_path: Path) -> None:
    """``white: [x, y]`` with an image: the light's colour taken from something white there;
    outside the image is bad_image, anything but two integers bad_request; the server goes on."""
    import base64

    from itr_engine.perception.generate import Block, Style, render

    blocks = [Block("square", "white", (100, 100), (70, 70)), Block("circle", "grey", (300, 120), (80, 80)),
              Block("rectangle", "pink", (480, 300), (120, 60)), Block("square", "blue", (200, 350), (70, 70))]
    g = render(blocks, Style(table="oak", illuminant=(1.0, 0.67, 0.40)), seed=3)
    _, png = cv2.imencode(".png", g.image)
    data = base64.b64encode(png.tobytes()).decode()
    with Client.spawn([*SERVE, "--stdio", "--store", "memory"]) as client:
        seen = client.request("perceive", image_data=data, white=[100, 100])["scene"]["objects"]
        assert sorted(o["color"] for o in seen) == ["blue", "grey", "pink", "white"]
        for white, code in (([5000, 1], "bad_image"), (["a", 1], "bad_request"), ([1, 2, 3], "bad_request"),
                            ([True, 1], "bad_request"), ("100,100", "bad_request")):
            reply = client.send_raw(json.dumps({"op": "perceive", "id": 3, "image_data": data, "white": white}))
            assert reply["error"]["code"] == code, (white, reply)
        assert client.request("ping") is not None
