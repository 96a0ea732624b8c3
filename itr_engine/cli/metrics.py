"""The ``itr workload``, ``itr clutter``, ``itr reproduce`` and ``itr bench clutter`` commands."""

from __future__ import annotations

import argparse
import csv
import json
import os
import time
from pathlib import Path
from typing import Any, TextIO

from ..defaults import DEFAULT_DIALOG, DEFAULT_PERCEPTION
from ..errors import ImageError, ItrError
from ..files import IMAGE_SUFFIXES
from ..progress import progress

__all__ = ["IMAGE_SUFFIXES", "add_commands", "cmd_clutter", "cmd_reproduce", "cmd_workload"]



def add_commands(sub: Any) -> None:
    w = sub.add_parser("workload", help="how hard each object is to single out (thesis Equations 1-5)",
                       description="Per object: s, h, alpha, V, E, C, W and the W category (Table 10); the "
                       "scene's clutter and averaged object clutter with their categories (Table 13).")
    w.add_argument("scene", metavar="IMAGE|SCENE.json")
    w.add_argument("--backend", default=DEFAULT_PERCEPTION, help="perception backend for an image")
    w.add_argument("--json", action="store_true", help="one JSON document")
    w.add_argument("--dialog", default=DEFAULT_DIALOG, metavar="FLOW", help="the flow whose questions are "
                   f"predicted for each object (default: {DEFAULT_DIALOG}; 'thesis' for the thesis order)")
    w.add_argument("--attributes", metavar="A,B", help="the attributes V is computed over, e.g. category,color "
                   "(default: those the --dialog flow asks about in this scene; shape,color for the thesis' blocks, "
                   "the thesis' V = 1/(s h)); V = 1 / the product of how many objects share each value")
    w.add_argument("--categories", metavar="FILE", help="a categories file (itr calibrate writes one) for the "
                   "levels, instead of the thesis' Tables 10 and 13")
    w.set_defaults(func=lambda args, io: cmd_workload(args, io.out))

    c = sub.add_parser("clutter", help="Feature Congestion clutter of an image or a folder",
                       description="Feature Congestion (Rosenholtz et al. 2007), agreeing with visual-clutter "
                       "1.0.7. A folder is measured image by image into --csv, in parallel with --jobs.")
    c.add_argument("image", metavar="IMAGE|DIR")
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


def cmd_workload(args: argparse.Namespace, out: TextIO) -> int:
    from ..descriptions import describe
    from ..engine import Engine
    from ..metrics import load_categories, scene_workload
    from ..metrics.predict import flow_attributes, predict_questions
    from ..metrics.workload import THESIS_ATTRIBUTES
    from ..sources import read_scene, source_of

    categories = load_categories(args.categories)
    scene = read_scene(source_of(args.scene), backend=args.backend)
    engine = Engine.from_yaml(args.dialog)
    asked = _attributes(args) or flow_attributes(engine.flow.spec, scene)
    attributes = None if asked == THESIS_ATTRIBUTES else asked  # None: the thesis' own table
    report = scene_workload(scene, attributes or THESIS_ATTRIBUTES, categories=categories)
    if args.categories:
        report["categories"] = categories.source
    predicted = predict_questions(engine, scene)
    report["predicted_with"] = args.dialog
    for o in report["objects"]:
        o["predicted_questions"] = predicted[o["id"]]
    if args.json:
        print(json.dumps(report), file=out)
        return 0
    if attributes is None:
        print(f"{'id':>3} {'shape':<10}{'colour':<8}{'s':>3}{'h':>3}{'a':>3}{'V':>9}{'E':>10}{'C':>9}{'W':>11}"
              f"{'asks':>6}  category (W)", file=out)
    else:
        print(f"{'id':>3} {'object':<24}" + "".join(f"{a[:8]:>9}" for a in attributes)
              + f"{'a':>3}{'V':>9}{'E':>10}{'C':>9}{'W':>11}{'asks':>6}  category (W)", file=out)
    for o in report["objects"]:
        cat = o["category"]
        if attributes is None:
            head = f"{o['id']:>3} {o['shape']:<10}{o['color']:<8}{o['s']:>3}{o['h']:>3}"
        else:
            words = describe(scene.by_id(o["id"]), scene).removeprefix("the ").split(" at ")[0]
            head = f"{o['id']:>3} {words[:23]:<24}" + "".join(f"{o['shared'][a]:>9}" for a in attributes)
        print(f"{head}{o['alpha']:>3}{o['V']:>9.4f}{o['E']:>10.6f}{o['C']:>9.4f}{o['W']:>11.4f}"
              f"{o['predicted_questions']:>6}  {cat['level']} {cat['words']} ({cat['sentence']})", file=out)
    print(f"asks: the questions {args.dialog} asks for that object, found by running it with truthful answers; "
          f"category (W): the workload level by {categories.source} (Table 10 unless --categories), with the "
          "questions expected of such objects (Table 11: the thesis' own method, shape, colour, halving)", file=out)
    for key, label in (("scene_clutter", "scene clutter (Eq. 3)"), ("averaged_object_clutter",
                                                                     "averaged object clutter")):
        if key in report:
            v = report[key]
            print(f"{label}: {v['value']:.4f}, category {v['category']['level']} {v['category']['words']}", file=out)
    return 0


def _measure(path: str, unit_gain: bool) -> dict[str, Any]:
    from ..metrics.congestion import FeatureCongestion

    t0 = time.perf_counter()
    result = FeatureCongestion(unit_gain=unit_gain).measure(None, path)
    return {"image": path, **result, "seconds": round(time.perf_counter() - t0, 3)}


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
    from ..metrics.categories import load_categories

    return load_categories(args.categories)


def cmd_clutter(args: argparse.Namespace, out: TextIO, err: TextIO) -> int:
    src = Path(args.image)
    categories = _categories(args)
    if not src.is_dir():
        from ..metrics.scale import clutter_scale

        result = _measure(str(src), args.unit_gain)

        result["scale"] = clutter_scale(result["feature_congestion"])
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
    from .calibration import print_survey_tables

    print_survey_tables(r, out)
    t14 = r["table14"]
    n = len(t14["images"])
    print(f"Table 14: averaged object clutter category matches {t14['averaged_categories_matching']}/{n}, "
          f"scene clutter category {t14['scene_categories_matching']}/{n}: NOT reproduced", file=out)
    print(f"  {t14['why_not']}", file=out)
    return 0
