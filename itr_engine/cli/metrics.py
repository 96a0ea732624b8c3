"""The ``itr workload``, ``itr clutter``, ``itr reproduce`` and ``itr bench clutter`` commands."""

from __future__ import annotations

import argparse
import csv
import json
import os
import time
from pathlib import Path
from typing import Any, TextIO

from .. import IMAGE_SUFFIXES
from ..defaults import DEFAULT_DIALOG, DEFAULT_PERCEPTION
from ..errors import ImageError, ItrError
from ..progress import progress
from .calibration import print_survey_tables

__all__ = ["IMAGE_SUFFIXES", "add_commands", "cmd_clutter", "cmd_reproduce", "cmd_workload"]



def add_commands(sub: Any) -> None:
    w = sub.add_parser("workload", help="how hard each object is to single out (thesis Equations 1-5)",
                       description="Per object: s, h, alpha, V, E, C, W and the W category (Table 10); the "
                       "scene's clutter and averaged object clutter with their categories (Table 13).")
    w.add_argument("scene", metavar="IMAGE|SCENE.json")
    w.add_argument("--backend", help=f"perception backend for an image (default {DEFAULT_PERCEPTION}; a scene file "
                   "is read as it is)")
    w.add_argument("--json", action="store_true", help="one JSON document")
    w.add_argument("--dialog", default=DEFAULT_DIALOG, metavar="FLOW", help="the flow whose questions are "
                   f"predicted for each object (default: {DEFAULT_DIALOG}; 'thesis' for the thesis order)")
    w.add_argument("--attributes", metavar="A,B", help="the attributes V is computed over, e.g. category,color "
                   "(default: those the --dialog flow asks about in this scene; shape,color for the thesis' blocks, "
                   "the thesis' V = 1/(s h)); V = 1 / the product of how many objects share each value")
    w.add_argument("--categories", metavar="FILE", help="a categories file (itr calibrate writes one) for the "
                   "levels, instead of the thesis' Tables 10 and 13")
    w.set_defaults(func=lambda args, io: cmd_workload(args, io.out, io.err))

    c = sub.add_parser("clutter", help="Feature Congestion clutter of an image, a scene JSON or a folder",
                       description="Feature Congestion (Rosenholtz et al. 2007), agreeing with visual-clutter "
                       "1.0.7. A scene JSON is drawn from its objects first, as itr tui shows it. A folder is "
                       "measured image by image into --csv, in parallel with --jobs.")
    c.add_argument("image", metavar="IMAGE|SCENE.json|DIR")
    c.add_argument("--json", action="store_true", help="one JSON document")
    c.add_argument("--unit-gain", action="store_true", help="MATLAB-faithful pyramid (no gain of 2 per level)")
    c.add_argument("--csv", metavar="OUT.csv", help="with a folder: write one row per image here")
    c.add_argument("--jobs", type=int, help="with a folder: processes to use (default: one per core)")
    c.add_argument("--categories", metavar="FILE", help="a categories file (itr calibrate writes one) for the "
                   "level of the value (the thesis' own: --categories itr_engine/data/categories.yaml)")
    c.set_defaults(func=lambda args, io: cmd_clutter(args, io.out, io.err))

    r = sub.add_parser("reproduce", help="the thesis' tables recomputed from Appendix B",
                       description="Recompute Table 7's means and deviations, Tables 8 and 9 from its ratings "
                       "and Feature Congestion values, Appendix B's E, C and W columns, Table 12 and the 16.92 % "
                       "figure, the worked examples and Table 14, and say which reproduce and which do not.")
    r.add_argument("--json", action="store_true", help="one JSON document")
    r.set_defaults(func=lambda args, io: cmd_reproduce(args, io.out))


def _attributes(args: argparse.Namespace) -> tuple[str, ...] | None:
    """The attributes asked for with --attributes (None: the thesis' shape and colour)."""
    if args.attributes is None:
        return None
    names = tuple(a.strip().lower() for a in args.attributes.split(",") if a.strip())
    if not names or any(not a.replace("_", "a").isalnum() for a in names) or len(set(names)) != len(names):
        args.usage("--attributes is a comma-separated list of attribute names, each once (e.g. category,color)")
    return names


def cmd_workload(args: argparse.Namespace, out: TextIO, err: TextIO) -> int:
    from .. import Engine, describe
    from ..metrics import (
        THESIS_ATTRIBUTES,
        category,
        flow_workload,
        format_w,
        load_categories,
        predict_questions,
        workload_report,
    )

    categories = load_categories(args.categories)
    from .perception import scene_argument

    scene = scene_argument(args.scene, args.backend, err)
    engine = Engine.from_yaml(args.dialog)
    chosen = _attributes(args)
    report = flow_workload(scene, engine, categories=categories) if chosen is None else \
        workload_report(scene, chosen, categories=categories)
    predicted = predict_questions(engine, scene)
    if args.json:
        data = report.to_dict()
        data["predicted_with"] = args.dialog
        if args.categories:
            data["categories"] = categories.source
        for o in data["objects"]:
            o["predicted_questions"] = predicted[o["id"]]
        print(json.dumps(data), file=out)
        return 0
    thesis = report.attributes == THESIS_ATTRIBUTES
    head = ["id", "shape", "colour", "s", "h"] if thesis else ["id", "object", *report.attributes]
    rows = [[*head, "a", "V", "E", "C", "W", "asks", f"{category(1).single_out} (W)"]]
    for o in report.objects:
        what = [o.shape, o.color, str(o.s), str(o.h)] if thesis else \
            [describe(scene.by_id(o.id), scene).removeprefix("the ").split(" at ")[0],
             *(str(o.shared[a]) for a in report.attributes)]
        cat = o.category
        rows.append([str(o.id), *what, str(o.alpha), f"{o.V:.4f}", f"{o.E:.6f}", f"{o.C:.4f}", format_w(o.W),
                     str(predicted[o.id]), f"{cat.level} {cat.object} ({cat.questions} questions with the thesis' "
                     "method)"])
    words = {1, 2} if thesis else {1}  # left-aligned: words; numbers to the right
    for line in _columns(rows, left=words | {len(rows[0]) - 1}):
        print(line, file=out)
    print(f"asks: the questions {args.dialog} asks for that object, found by running it with truthful answers; "
          f"to single out (W): the workload category by {categories.source} (Table 10 unless --categories), "
          "with the questions the thesis' own method (shape, colour, halving) needed for such objects (Table 11); "
          "W = e^C, written 1.0×10⁵ for 100000", file=out)
    for label, clutter in (("scene clutter (Eq. 3)", report.scene_clutter),
                           ("averaged object clutter", report.averaged_object_clutter)):
        if clutter is not None:
            print(f"{label}: {clutter.value:.4f}, category {clutter.category.level} {clutter.category.words}",
                  file=out)
    return 0


def _columns(rows: list[list[str]], *, left: set[int]) -> list[str]:
    """``rows`` as lines of columns as wide as their widest cell, two spaces apart (so no two
    columns ever run together); the columns in ``left`` are aligned left, the others right."""
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    return ["  ".join(cell.ljust(w) if i in left else cell.rjust(w) for i, (cell, w) in enumerate(zip(row, widths,
                                                                                                      strict=True)))
            .rstrip() for row in rows]


def _measure(path: str, unit_gain: bool) -> dict[str, Any]:
    """An image file's Feature Congestion; a scene JSON's, on the scene drawn as ``itr tui`` draws it."""
    from .. import is_scene_file
    from ..metrics import FeatureCongestion

    t0 = time.perf_counter()
    image: Any = path
    if is_scene_file(path):
        from .. import Scene
        from ..perception import render_scene

        image = render_scene(Scene.load(path))
    result = FeatureCongestion(unit_gain=unit_gain).measure(None, image)
    return {"image": path, **result, "seconds": round(time.perf_counter() - t0, 3)}


def _digest(path: Path) -> str | None:
    """The SHA-256 of an image file (None for a scene JSON, drawn, never a reference image)."""
    import hashlib

    from .. import is_scene_file

    return None if is_scene_file(str(path)) else hashlib.sha256(path.read_bytes()).hexdigest()


def _one_thread() -> None:
    """In a worker process: OpenCV on one thread, since the processes already use every core."""
    import cv2

    cv2.setNumThreads(1)


def _measure_file(path: str, unit_gain: bool) -> dict[str, Any]:
    """One row of a folder's CSV: an unreadable file becomes a row with its error, not a stop."""
    try:
        return _measure(path, unit_gain)
    except ItrError as exc:
        return {"image": path, "error": str(exc)}


def _categories(args: argparse.Namespace) -> Any:
    """The categories ``--categories`` names, read before any measuring (a bad file costs nothing);
    None without it: ``itr clutter IMAGE`` then says no level, and imports no PyYAML (60 ms of a
    command a person waits for)."""
    if args.categories is None:
        return None
    from ..metrics import load_categories

    return load_categories(args.categories)


def cmd_clutter(args: argparse.Namespace, out: TextIO, err: TextIO) -> int:
    src = Path(args.image)
    categories = _categories(args)
    if not src.is_dir():
        from ..metrics import clutter_scale

        result = _measure(str(src), args.unit_gain)

        result["scale"] = clutter_scale(result["feature_congestion"], digest=_digest(src))
        level = categories.category(categories.fc_category(result["feature_congestion"])) if categories else None
        if level is not None:
            result["category"] = {**level.to_dict(), "by": categories.source}
        if args.json:
            print(json.dumps(result), file=out)
        else:
            print(f"{src}: Feature Congestion {result['feature_congestion']:.4f} (colour {result['color']:.3f}, "
                  f"contrast {result['contrast']:.3f}, orientation {result['orientation']:.3f}; "
                  f"{result['seconds']} s)", file=out)
            print(f"  higher is more cluttered: {result['scale']['sentence']}", file=out)
            if level is not None:
                print(f"  level {level.level} {level.words} (by {categories.source}, Tables 8-9's rule)", file=out)
            if "downsampled" in result:
                (w, h), (w2, h2) = result["downsampled"]["from"], result["downsampled"]["to"]
                print(f"  the {w}x{h} image was downsampled to {w2}x{h2} first (Feature Congestion is "
                      "computed on at most 4 megapixels)", file=out)
        return 0
    files = sorted(str(p) for p in src.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)
    if not files:
        raise ImageError(f"no images ({', '.join(IMAGE_SUFFIXES)}) in the folder", source=str(src))
    if not args.csv:
        raise ItrError(f"{src} is a folder: give --csv OUT.csv to write one row per image")
    from concurrent.futures import ProcessPoolExecutor

    cores = os.cpu_count() or 1
    jobs = max(1, min(args.jobs or cores, cores, len(files)))
    t0 = time.perf_counter()
    rows: list[dict[str, Any]] = []
    if jobs == 1:
        results: Any = (_measure_file(f, args.unit_gain) for f in files)
        rows = list(progress(results, len(files), "clutter", stream=err))
    else:
        import multiprocessing

        # spawned, not forked: a fork copies OpenCV's running thread pool, and a child that
        # touches it can hang
        context = multiprocessing.get_context("spawn")
        with ProcessPoolExecutor(jobs, mp_context=context, initializer=_one_thread) as pool:
            results = pool.map(_measure_file, files, [args.unit_gain] * len(files))
            rows = list(progress(results, len(files), "clutter", stream=err))
    for r in rows:
        if "feature_congestion" in r and categories is not None:
            r["level"] = categories.fc_category(r["feature_congestion"])
    fields = ["image", "feature_congestion", *(["level"] if categories else []), "color", "contrast", "orientation",
              "seconds", "error"]
    with Path(args.csv).open("w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=fields, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    bad = [r for r in rows if "error" in r]
    for r in bad:
        print(f"skipped {r['error']}", file=err)
    seconds = time.perf_counter() - t0
    print(f"{len(rows) - len(bad)} images measured, {len(bad)} unreadable, in {seconds:.1f} s with {jobs} "
          f"process{'es' if jobs > 1 else ''} ({len(rows) / seconds:.1f} images/s): {args.csv}", file=out)
    return 0


def cmd_reproduce(args: argparse.Namespace, out: TextIO) -> int:
    from ..metrics import reproduce

    r = reproduce()
    if args.json:
        print(json.dumps(r), file=out)
        return 0
    cols = r["appendix_b_columns"]
    worst = ", ".join(f"{k} {100 * v:.3f} %" for k, v in cols["worst_relative_error"].items())
    print(f"Appendix B, E/C/W of {cols['rows']} objects: {'REPRODUCED' if cols['reproduced'] else 'NOT reproduced'} "
          f"(worst relative error {worst})", file=out)
    t12 = r["table12"]
    print(f"Table 12 (NOQ category k with W category k): {'REPRODUCED' if t12['reproduced'] else 'NOT reproduced'}",
          file=out)
    for k, v in t12["percent_match"].items():
        print(f"  category {k}: {v:6.2f} %  (printed {t12['printed'][int(k)]:.2f} %, "
              f"{t12['objects_per_noq_category'][k]} objects)", file=out)
    c34 = t12["combined_3_4"]
    print(f"  categories 3 and 4 merged: {c34['percent_match']:.2f} % (printed {c34['printed']:.2f} %) "
          f"{'REPRODUCED' if c34['reproduced'] else 'NOT reproduced'}", file=out)
    print("Worked examples (Equations 6-13, Tables 2-5):", file=out)
    for ex in r["worked_examples"]:
        got = ex["recomputed"]
        print(f"  {ex['name']}: V {got['V']:.5f} E {got['E']:.6f} C {got['C']:.4f} W {got['W']:.4f} "
              f"(printed W {ex['printed']['W']}) {'REPRODUCED' if ex['reproduced'] else 'NOT reproduced'}", file=out)

    print_survey_tables(r, out)
    t14 = r["table14"]
    n = len(t14["images"])
    print(f"Table 14: averaged object clutter category matches {t14['averaged_categories_matching']}/{n}, "
          f"scene clutter category {t14['scene_categories_matching']}/{n}: NOT reproduced", file=out)
    print(f"  {t14['why_not']}", file=out)
    return 0
