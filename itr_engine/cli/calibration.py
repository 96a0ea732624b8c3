"""The ``itr calibrate`` and ``itr survey`` commands, and Tables 7-9 as ``itr reproduce`` prints them."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any, TextIO

from ..defaults import DEFAULT_DIALOG, DEFAULT_PERCEPTION
from ..errors import CategoriesError

__all__ = ["add_commands", "cmd_calibrate", "print_survey_tables"]


def add_commands(sub: Any) -> None:
    c = sub.add_parser("calibrate", help="clutter categories from people's ratings (the thesis' Tables 7-9)",
                       description="The thesis' calibration: per image the mean and deviation of its ratings; per "
                       "level the images people agree on most; their Feature Congestion values give the level's "
                       "range (Table 8); overlaps resolved as the thesis did (Table 9). Writes a categories file "
                       "for --categories. With the questions of an 'itr survey --questions', the workload levels "
                       "too (Tables 10-11). docs/calibration.md has the method.")
    c.add_argument("ratings", metavar="RATINGS.csv", help="as itr survey writes it: image, rater, rating, time")
    src = c.add_mutually_exclusive_group(required=True)
    src.add_argument("--fc", metavar="FC.csv", help="Feature Congestion per image, as itr clutter DIR --csv writes")
    src.add_argument("--images", metavar="DIR", help="the rated images: their Feature Congestion is measured")
    c.add_argument("--out", metavar="CATEGORIES.yaml", default="categories.yaml",
                   help="the categories file to write (default categories.yaml)")
    c.add_argument("--dialog", default=DEFAULT_DIALOG, metavar="FLOW", help="with questions: the flow whose "
                   "attributes the workload is computed over (the survey's)")
    c.add_argument("--backend", default=DEFAULT_PERCEPTION, help="perception backend for the workload's scenes")
    c.add_argument("--json", action="store_true", help="one JSON document")
    c.set_defaults(func=lambda args, io: cmd_calibrate(args, io.out))

    s = sub.add_parser("survey", help="rate scenes 1-5 for clutter (the thesis' survey, Figure 10), in the terminal",
                       description="One scene at a time with its picture; answer 1-5 (Table 6's words), b back, "
                       "s skip, q quit. Each answer is appended to --out (image, rater, rating, time); run it again "
                       "to go on where you stopped. --questions then plays the identification dialogue for "
                       "objects you pick and records the questions each took (the thesis' NOQ).")
    s.add_argument("images", metavar="IMAGES_OR_DIR", nargs="+")
    s.add_argument("--rater", required=True, metavar="NAME")
    s.add_argument("--out", required=True, metavar="RATINGS.csv")
    s.add_argument("--questions", action="store_true", help="after each rating, find objects by dialogue and "
                   "record the questions each took")
    s.add_argument("--dialog", default=DEFAULT_DIALOG, metavar="FLOW", help="the flow --questions plays")
    s.add_argument("--backend", default=DEFAULT_PERCEPTION, help="perception backend")
    s.set_defaults(func=lambda args, io: cmd_survey(args, io.err))


def _workloads(survey: Any, folder: Path, dialog: str, backend: str) -> dict[tuple[str, int], float]:
    """W of each object the survey has questions for, its scene read from ``folder``."""
    from .. import Engine, read_scene
    from ..metrics import flow_workload

    engine = Engine.from_yaml(dialog)
    out: dict[tuple[str, int], float] = {}
    for image in sorted({k[0] for k in survey.questions}):
        scene = read_scene(str(folder / image), backend=backend)
        ws = {o.id: o.W for o in flow_workload(scene, engine).objects}
        out.update({(image, obj): ws[obj] for (img, obj) in survey.questions if img == image and obj in ws})
    return out


def cmd_calibrate(args: argparse.Namespace, out: TextIO) -> int:
    from ..metrics import calibrate, read_fc, read_survey

    survey = read_survey(args.ratings)
    if args.fc:
        fc = read_fc(args.fc)
    else:
        from .. import image_files
        from ..metrics import FeatureCongestion

        folder = Path(args.images)
        if not folder.is_dir():
            raise CategoriesError("--images names a folder of the rated images", file=str(folder))
        fc = {p.name: float(FeatureCongestion().measure(None, str(p))["feature_congestion"])
              for p in image_files(folder) if p.name in survey.ratings}
    workloads = {}
    if survey.questions:
        if not args.images:
            raise CategoriesError("the survey has questions: give --images DIR too, for the objects' workloads",
                                  file=args.ratings)
        workloads = _workloads(survey, Path(args.images), args.dialog, args.backend)
    cal = calibrate(survey.images(), fc, objects=survey.objects(), workloads=workloads, source=args.out)
    try:
        Path(args.out).write_text("# written by itr calibrate; docs/calibration.md describes it\n"
                                  + cal.categories.to_yaml(), encoding="utf-8")
    except OSError as exc:
        raise CategoriesError(f"cannot write it: {exc.strerror or exc}", file=args.out) from exc
    if args.json:
        print(json.dumps({"categories": cal.categories.to_data(), "table8": cal.ranges, "table9": cal.final,
                          "unmatched": cal.unmatched, "workload": cal.workload.to_dict() if cal.workload else {}},
                         default=list), file=out)
        return 0
    print(f"Table 7: {len(cal.images)} images rated ({len(cal.unmatched)} with no Feature Congestion value"
          f"{': ' + ', '.join(cal.unmatched) if cal.unmatched else ''})", file=out)
    print(f"  {'image':<24}{'ratings':>8}{'mean':>7}{'sd':>7}{'level':>6}", file=out)
    for k, a in sorted(cal.images.items()):
        print(f"  {k[:23]:<24}{len(a.values):>8}{a.mean:>7.2f}{a.sd:>7.3f}{a.level:>6}", file=out)
    print("Table 8: Feature Congestion range of each level, from the images of that level people agree on most",
          file=out)
    for level, (lo, hi) in cal.ranges.items():
        how = "no image of this level (docs/calibration.md)" if level in cal.filled else ", ".join(cal.chosen[level])
        print(f"  {level} {cal.categories.category(level).words:<22}{lo:.4f} - {hi:.4f}   ({how})", file=out)
    print("Table 9: each image's level (the mean of the levels whose range holds its value, rounded half up)",
          file=out)
    for k, level in cal.final.items():
        print(f"  {k[:23]:<24}{cal.fc[k]:>8.4f}{level:>3}  (rated {cal.images[k].level})", file=out)
    if cal.workload:
        w = cal.workload
        print(f"Workload (Tables 10-11) from the questions of {w.objects} objects:", file=out)
        for level, (lo, hi) in w.final.items():
            note = " (empty: its median W is not above the level below's)" if level in w.empty else ""
            print(f"  {level}  W {lo:.4f} - {hi:.4f}   (median W {w.medians[level]:.4f} of "
                  f"{len(w.chosen.get(level, []))} objects){note}", file=out)
        print("  objects whose W is of their questions' level (Table 12): " + ", ".join(
            f"level {k} {v:.0f} %" for k, v in w.percent_match.items()), file=out)
    print(f"categories written to {args.out} (use it with --categories {args.out})", file=out)
    return 0


def cmd_survey(args: argparse.Namespace, err: TextIO) -> int:
    try:
        from itr_tui.survey import run_survey  # the terminal app's package (Textual, the tui extra)
    except ModuleNotFoundError as exc:
        if exc.name not in ("textual", "rich", "itr_tui"):
            raise
        print("itr survey: the survey needs Textual, which is not installed here: pip install 'itr_engine[tui]'",
              file=err)
        return 1
    status: int = run_survey(args.images, rater=args.rater, out=args.out, questions=args.questions, dialog=args.dialog,
                      backend=args.backend, err=err)
    return status


def _mark(ok: bool) -> str:
    return "REPRODUCED" if ok else "NOT reproduced"


def print_survey_tables(r: dict[str, Any], out: TextIO) -> None:
    """Tables 7-9 of ``itr reproduce``: each cell reproduced or not, and why not."""
    t7 = r["table7"]
    print(f"Table 7 (means and deviations of the ratings, {t7['cells']} cells): {_mark(t7['reproduced'])}"
          f" ({t7['note']})", file=out)
    for cell in t7["off"]:
        print(f"  image {cell['image']} {cell['column']}: ours {cell['ours']}, printed {cell['printed']}", file=out)
    t8 = r["table8"]
    print(f"Table 8 (Feature Congestion ranges by least deviation): {t8['cells_reproduced']}/{t8['cells']} cells "
          f"{_mark(t8['reproduced'])}", file=out)
    for row in t8["levels"]:
        lo, hi = row["cells"]
        print(f"  {row['level']}: {lo['ours']:.4f} - {hi['ours']:.4f} (printed {lo['printed']:.4f} - "
              f"{hi['printed']:.4f}; images {', '.join(row['images'])})", file=out)
        for cell in row["cells"]:
            if not cell["reproduced"]:
                print(f"     {cell['end']} end NOT reproduced: {cell['why_not']}", file=out)
    t9 = r["table9"]
    n = len(t9["images"])
    print(f"Table 9 (each image one level): {t9['from_table8_matching']}/{n} from the printed Table 8 by {t9['rule']}:"
          f" {_mark(t9['reproduced'])}; {t9['from_our_table8_matching']}/{n} from our Table 8", file=out)
    for row in t9["images"]:
        if row["from_table8"] != row["printed"]:
            print(f"  image {row['image']}: ours {row['from_table8']}, printed {row['printed']}", file=out)
    t10 = r["table10_from_questions"]
    bounds = ", ".join(f"{hi:.4g}" for _, hi in list(t10["ours"].values())[:-1])
    print(f"Table 10 from Appendix B's questions (itr calibrate's workload levels): upper bounds {bounds} "
          "(printed 1.6239, 2.8292, 5.8124, 17.81): not the thesis' method", file=out)
    print(f"  {t10['why_not']}; objects whose W is of their questions' level: " + ", ".join(
        f"{k} {v:.0f} % (Table 12: {t10['printed_percent_match'][k]:.0f} %)" for k, v in t10["percent_match"].items()),
        file=out)
