"""The commands as a new user meets them: a flow's name wherever a flow is taken, the version,
the help, the same options across commands, and tables that stay readable."""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from itr_engine import __version__

from .helpers import ROOT, SCENES, run

FC = ROOT / "tests" / "data" / "fc_reference"


@pytest.mark.parametrize("name", ["thesis", "adaptive.yaml", "kitchen"])
def test_a_packaged_flows_name_works_wherever_a_flow_is_taken(name: str) -> None:
    code, out, err = run("validate", name)
    assert code == 0 and ": ok (flow" in out, err
    code, out, err = run("graph", name)
    assert code == 0 and out.startswith("stateDiagram-v2"), err
    code, _, err = run("validate", "no_such_flow")
    assert code == 1 and "no packaged flow of that name (packaged: adaptive, kitchen, menu, thesis)" in err


def test_graph_labels_have_one_space_between_words() -> None:
    code, out, _ = run("graph", "thesis")
    assert code == 0 and "(final, identified)" in out
    assert not [line for line in out.splitlines() if "  " in line.strip()]


def test_version_and_help() -> None:
    done = subprocess.run([sys.executable, "-m", "itr_engine.cli", "--version"], capture_output=True, text=True,
                          timeout=60)
    assert done.returncode == 0 and done.stdout.strip() == f"itr {__version__}"
    done = subprocess.run([sys.executable, "-m", "itr_engine.cli", "--help"], capture_output=True, text=True,
                          timeout=60)
    assert "through the thesis dialogue" not in done.stdout  # the default flow is adaptive
    assert "--dialog thesis" in done.stdout and "--locale" in done.stdout


def test_chat_takes_a_perception_backend() -> None:
    code, out, _ = run("chat", str(SCENES / "figure23.jpg"), "--backend", "thesis", stdin="quit\n")
    assert code == 0 and "[abandoned" in out
    code, _, err = run("chat", str(SCENES / "figure23.jpg"), "--backend", "nope", stdin="quit\n")
    assert code == 1 and "nope" in err


def test_a_backend_named_with_a_scene_file_is_said_not_ignored() -> None:
    """``--backend`` with a scene JSON was once dropped in silence (the scene file is not perceived)."""
    scene = str(SCENES / "figure6.json")
    code, out, err = run("chat", scene, "--backend", "aruco", stdin="quit\n")
    assert code == 0 and "What colour is it?" in out
    assert err == f"note: --backend aruco is not used: {scene} is a scene file, read as it is (a backend perceives " \
                  "images)\n"
    code, _, err = run("chat", scene, stdin="quit\n")
    assert (code, err) == (0, "")  # no backend named, nothing to say
    code, _, err = run("workload", scene, "--backend", "blocks")
    assert code == 0 and "note: --backend blocks is not used" in err
    code, _, err = run("perceive", scene)  # perceive takes images only, and says so
    assert code == 1 and "not an image this tool reads" in err


def test_clutter_of_a_scene_json_is_that_of_the_scene_as_the_tui_draws_it() -> None:
    from itr_engine import Scene
    from itr_engine.metrics import feature_congestion
    from itr_engine.perception import render_scene

    code, out, err = run("clutter", str(SCENES / "figure6.json"), "--json")
    assert code == 0, err
    drawn = feature_congestion(render_scene(Scene.load(SCENES / "figure6.json")))
    assert json.loads(out)["feature_congestion"] == pytest.approx(drawn)


def test_a_reference_image_is_not_placed_beside_itself(tmp_path: Path) -> None:
    copy = tmp_path / "my_bricks.jpg"  # another name: it is the same image
    copy.write_bytes((FC / "lego_image_605.jpg").read_bytes())
    for image in (FC / "lego_image_605.jpg", copy):
        code, out, _ = run("clutter", str(image), "--json")
        scale = json.loads(out)["scale"]
        assert code == 0 and scale["itself"]["image"] == "lego_image_605.jpg"
        assert "lego_image_605.jpg" not in {scale["below"]["image"], scale["above"]["image"]}
        code, out, _ = run("clutter", str(image))
        assert "it is the reference image a few LEGO bricks" in out and out.count("a few LEGO bricks") == 1


def _fields(line: str) -> list[str]:
    return re.split(r"\s{2,}", line.strip())


def test_workload_columns_never_run_together(tmp_path: Path) -> None:
    """W = e^C: a kitchen's 100710 ran into C ("11.5200100709.9619"); a crowd of look-alike plates
    takes W to 10^43."""
    plates = [{"id": i, "category": "plate", "color": "white", "alpha": 4, "bbox": [10 * i, 10, 8, 8]}
              for i in range(9)]
    crowd = tmp_path / "plates.json"
    crowd.write_text(json.dumps({"width": 100, "height": 40, "objects": plates}))
    for scene, flow in ((SCENES / "kitchen_01.json", "kitchen"), (crowd, "kitchen"), (SCENES / "figure26.json",
                                                                                       "thesis")):
        code, out, _ = run("workload", str(scene), "--dialog", flow)
        lines = out.splitlines()
        header, rows = lines[0], [line for line in lines[1:] if re.match(r"\s*\d+\s", line)]
        assert code == 0 and rows and all(len(_fields(r)) == len(_fields(header)) for r in rows), out
        w = _fields(header).index("W")
        assert all(re.fullmatch(r"\d+(\.\d+)?|\d\.\d×10[⁰¹²³⁴⁵⁶⁷⁸⁹]+", _fields(r)[w]) for r in rows), out
    assert "1.0×10⁵" in run("workload", str(SCENES / "kitchen_01.json"), "--dialog", "kitchen")[1]


def test_every_command_says_what_it_does_in_its_help() -> None:
    """Each command's ``--help`` opens with a description line (``graph`` had none, found by a
    new-user pass)."""
    from itr_engine.cli.main import _parser

    parser = _parser()
    commands = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    bare = sorted(name for name, sub in commands.choices.items() if not (sub.description or "").strip())
    assert not bare, f"commands without a description: {bare}"


def test_bench_perception_on_photos_alone_says_so_not_a_backwards_seed_range(tmp_path: Path) -> None:
    labels = ROOT / "tests" / "data" / "fc_reference" / "lego_labels.yaml"
    code, out, _ = run("bench", "perception", "--scenes", "0", "--backend", "blocks", "--photos", str(labels))
    assert code == 0 and "seeds 10000-9999" not in out
    assert out.splitlines()[0] == "no generated scenes (--scenes 0): the labelled photos only"
