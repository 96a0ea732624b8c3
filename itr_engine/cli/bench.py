"""``itr bench NAME``: one subparser per benchmark, each with only the options it uses (an
option a benchmark does not use is a usage error, not silently ignored)."""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable
from typing import Any, TextIO

from ..defaults import DEFAULT_DIALOG
from . import bench_servers

__all__ = ["add_commands"]

Run = Callable[[argparse.Namespace], dict[str, Any]]
Show = Callable[[dict[str, Any], argparse.Namespace, TextIO], int]

SEED_NOTE = "the tests use seeds below it"


def add_commands(sub: Any) -> None:
    bench = sub.add_parser("bench", help="benchmarks, printed as tables", description="Benchmarks, printed as "
                           "tables ('itr bench NAME --help' for each one's options).")
    which = bench.add_subparsers(dest="which", metavar="NAME", required=True)

    def add(name: str, help_text: str) -> argparse.ArgumentParser:
        p: argparse.ArgumentParser = which.add_parser(name, help=help_text, description=help_text[0].upper() +
                                                      help_text[1:] + ".")
        p.add_argument("--json", action="store_true", help="one JSON document on stdout")
        home = globals() if f"_run_{name}" in globals() else vars(bench_servers)
        run, show = home[f"_run_{name}"], home[f"_show_{name}"]
        p.set_defaults(func=lambda args, io: _bench(args, io.out, run, show))
        return p

    e = add("engine", "memory per live session and time per turn, a simulated person answering")
    e.add_argument("--sessions", type=int, default=10_000, help="live sessions (default 10000)")
    e.add_argument("--dialog", default="thesis", metavar="FLOW", help="the flow (default thesis)")

    p = add("perception", "every perception backend scored on generated scenes (and labelled photos)")
    p.add_argument("--scenes", type=int, default=100, help="scenes per set (default 100)")
    p.add_argument("--seed", type=int, default=10_000, help=f"first seed (default 10000; {SEED_NOTE})")
    p.add_argument("--backend", help="comma-separated backends (default: all installed)")
    p.add_argument("--draw", metavar="DIR", help="write pictures of the failures (and of every photo) to DIR")
    p.add_argument("--photos", metavar="LABELS.yaml", action="append", help="also score hand-labelled photos, per "
                   "photo and per colour, with dialogues on them (repeatable; e.g. "
                   "tests/data/fc_reference/lego_labels.yaml; --scenes 0 for the photos alone)")
    p.add_argument("--size", default="640x480", help="WIDTHxHEIGHT of the generated scenes (default 640x480)")

    c = add("clutter", "Feature Congestion time per image, against visual-clutter with --reference")
    c.add_argument("--scenes", type=int, default=100, help="images per size (default 100)")
    c.add_argument("--seed", type=int, default=10_000, help=f"first seed (default 10000; {SEED_NOTE})")
    c.add_argument("--reference", metavar="PYTHON", help="also time visual-clutter 1.0.7 in this interpreter (a "
                   "separate virtual environment; never install it in the project's)")

    d = add("dialogue", "questions of a fixed order, information gain and the exact optimum")
    d.add_argument("--world", choices=("blocks", "kitchen"), default="blocks",
                   help="blocks: the thesis' coloured blocks against thesis.yaml; kitchen: kitchen tables "
                   "(category, colour, material) against kitchen.yaml (default blocks)")
    d.add_argument("--scenes", type=int, default=100, help="scenes (default 100)")
    d.add_argument("--seed", type=int, default=20_000, help=f"first seed (default 20000; {SEED_NOTE})")
    d.add_argument("--noise", type=float, default=0.0, help="chance that each simulated answer is wrong (default 0)")
    d.add_argument("--plot", metavar="OUT.png", help="draw mean questions against objects")
    d.add_argument("--every-value", action="store_true", help="kitchen: make each colour and category of "
                   "data/kitchen.yaml appear, one a scene in turn (as many scenes as values at least)")

    lo = add("loop", "dialogues with perception in the loop: the robot has the perceived scene, the simulated "
             "person answers from the truth (thesis, adaptive without and with perception's alternatives)")
    lo.add_argument("--scenes", type=int, default=100, help="photo-like scenes per set (default 100)")
    lo.add_argument("--seed", type=int, default=10_000, help=f"first seed (default 10000; {SEED_NOTE})")
    lo.add_argument("--photos", metavar="LABELS.yaml", help="also the hand-labelled photos "
                    "(e.g. tests/data/fc_reference/lego_labels.yaml)")
    lo.add_argument("--backend", default="blocks", help="the perception backend (default blocks)")

    r = add("references", "the corpus of referring expressions (hand-written and generated, en/es/fr) through "
            "whole dialogues: success and answers per locale and construction")
    r.add_argument("--scenes", type=int, default=30, help="generated kitchen tables per locale (default 30)")
    r.add_argument("--seed", type=int, default=40_000, help=f"first seed (default 40000; {SEED_NOTE})")
    r.add_argument("--dialog", default=DEFAULT_DIALOG, metavar="FLOW", help=f"the flow (default {DEFAULT_DIALOG})")
    r.add_argument("--locale", action="append", help="only this locale (repeatable; default every one)")
    r.add_argument("--show", type=int, default=0, metavar="N",
                   help="print N expressions that took more answers than they should, with their dialogues")

    u = add("startup", "the wall time of whole commands, each against a bare Python start-up in the same run")
    u.add_argument("--runs", type=int, default=10, help="launches of each command (default 10)")

    f = add("fleet", "servers on one Redis, robots that reconnect, a chaos loop that stops servers")
    f.add_argument("--servers", type=int, default=3, help="itr serve --tcp processes (default 3)")
    f.add_argument("--robots", type=int, default=300, help="simulated robots, one dialogue each (default 300)")
    f.add_argument("--chaos", type=float, default=2.0, metavar="SECONDS", help="stop and restart a random "
                   "server every SECONDS, SIGKILL and SIGTERM in turn (default 2; 0: never)")
    f.add_argument("--think", type=float, default=1.0, metavar="SECONDS", help="a person's mean time per answer "
                   "(default 1)")
    f.add_argument("--redis", metavar="URL", help="a Redis to use (default: a redis-server of its own on loopback)")

    i = add("isolation", "ping and answer latency while other clients' requests are stuck (slow images, a locked "
            "store)")
    i.add_argument("--seconds", type=float, default=4.0, help="seconds each case is measured (default 4)")
    i.add_argument("--stuck", type=int, default=2, help="clients stuck at once (default 2)")

    m = add("memory", "a server's resident memory as sessions are started and abandoned")
    m.add_argument("--sessions", type=int, default=30_000, help="sessions started (default 30000)")

    add("ros", "answer -> next prompt and frame -> first prompt through an itr ros node on loopback").add_argument(
        "--dialogues", type=int, default=40, help="dialogues (default 40; 640x480, half with boxes)")
    s = add("serve", "concurrent sessions over TCP against a real server")
    s.add_argument("--sessions", type=int, default=200, help="concurrent TCP sessions (default 200)")
    s.add_argument("--store", help="the server's store (default: a temporary SQLite file)")
    s.add_argument("--dialog", default=DEFAULT_DIALOG, metavar="FLOW", help=f"the flow (default {DEFAULT_DIALOG})")
    s.add_argument("--objects", type=int, metavar="N", help="instead: answer latency on one N-object scene, cached "
                   "and uncached (two servers on one store, answered in turn), of all answers and of those "
                   "narrowing nothing (help, a word not understood, at the first question)")


def _bench(args: argparse.Namespace, out: TextIO, run: Run, show: Show) -> int:
    """Run one benchmark (``_run_NAME``); its report as one JSON document, or as ``_show_NAME`` prints it."""
    report = run(args)
    if args.json:
        print(json.dumps(report), file=out)
        return 0
    return show(report, args, out)


def _run_startup(args: argparse.Namespace) -> dict[str, Any]:
    from ..bench.startup import bench_startup

    return bench_startup(runs=args.runs)


def _show_startup(report: dict[str, Any], args: argparse.Namespace, out: TextIO) -> int:
    print(f"whole processes, median of {report['runs']} launches each (Python {report['python']}):", file=out)
    width = max(len(k) for k in report["commands"])
    for name, row in report["commands"].items():
        print(f"  {name:<{width}}  {row['median_s'] * 1000:7.0f} ms  (min {row['min_s'] * 1000:.0f})  "
              f"{row['x_python']:5.2f} x python", file=out)
    return 0


def _run_engine(args: argparse.Namespace) -> dict[str, Any]:
    from ..bench.engine import bench_engine

    return bench_engine(args.dialog, sessions=args.sessions)


def _show_engine(report: dict[str, Any], args: argparse.Namespace, out: TextIO) -> int:
    rows = [("flow", report["flow"]), ("live sessions", report["live_sessions"]),
            ("memory per session", f"{report['bytes_per_session'] / 1024:.1f} KiB"),
            ("turns", report["turns"]), ("time per turn (mean)", f"{report['us_per_turn_mean']} us"),
            ("time per turn (p50 / p99)", f"{report['us_per_turn_p50']} / {report['us_per_turn_p99']} us"),
            ("turns per second", report["turns_per_second"]), ("outcomes", report["outcomes"])]
    width = max(len(k) for k, _ in rows)
    for k, v in rows:
        print(f"{k:<{width}}  {v}", file=out)
    return 0


def _run_clutter(args: argparse.Namespace) -> dict[str, Any]:
    from ..bench.clutter import bench_clutter

    return bench_clutter(scenes=args.scenes, seed=args.seed, reference=args.reference)


def _show_clutter(report: dict[str, Any], args: argparse.Namespace, out: TextIO) -> int:
    recorded = report["recorded_reference_640x480_median_s"]
    print(f"Feature Congestion, {args.scenes} generated scenes per size (seeds from {args.seed}); "
          f"{report['timing']}", file=out)
    for size, row in report["sizes"].items():
        line = (f"  {size:>9}: median {row['median_s'] * 1000:.0f} ms (min {row['min_s'] * 1000:.0f}, "
                f"max {row['max_s'] * 1000:.0f})")
        if "speedup" in row:
            line += (f"; visual-clutter 1.0.7 median {row['reference_median_s']:.2f} s in the same run: "
                     f"{row['speedup']}x faster; values within {100 * row['worst_relative_difference']:.2f} %")
        print(line, file=out)
        whole = row["whole_process"]
        line = f"  {'':>9}  whole process 'itr clutter IMAGE --json': median {whole['ours_median_s'] * 1000:.0f} ms"
        if "speedup" in whole:
            line += (f"; the reference as a whole process {whole['reference_median_s']:.2f} s: "
                     f"{whole['speedup']}x faster")
        print(line + f" ({whole['images']} images)", file=out)
    if recorded and not args.reference:
        print(f"  visual-clutter 1.0.7 took a median {recorded:.2f} s per 640x480 image on a 2-core machine "
              f"(recorded with its values): {report['speedup_640x480_vs_recorded']}x faster; give --reference "
              "PYTHON (an interpreter with visual-clutter installed) to time it in this run", file=out)
    return 0


def _run_dialogue(args: argparse.Namespace) -> dict[str, Any]:
    from ..bench.dialogue import bench_dialogue, plot

    if args.every_value and args.world != "kitchen":
        args.usage("--every-value takes the colours and categories of data/kitchen.yaml: it goes with --world kitchen")
    report = bench_dialogue(scenes=args.scenes, seed=args.seed, noise=args.noise, world=args.world,
                            every_value=args.every_value)
    if args.plot:
        plot(report, args.plot)
    return report


def _show_dialogue(report: dict[str, Any], args: argparse.Namespace, out: TextIO) -> int:
    seed, fixed = args.seed, report["fixed_flow"]
    mq, ok = report["mean_questions"], report["success"]
    print(f"{report['world']}: {report['scenes']} scenes of 3-12 objects (seeds from {seed}), every object the "
          f"target once: {report['dialogues_per_flow']} dialogues per flow; wrong answers: {100 * args.noise:g} %",
          file=out)
    print(f"{'objects':>8}{fixed:>9}{'info gain':>11}{'+ choice':>10}{'optimum':>9}{'log2 N':>8}", file=out)
    for n, row in [*report["by_objects"].items(), ("all", mq)]:
        print(f"{n:>8}{row['fixed']:>9.3f}{row['adaptive_no_choice']:>11.3f}{row['adaptive']:>10.3f}"
              f"{row['optimum']:>9.3f}{row['log2']:>8.3f}", file=out)
    print(f"success: {fixed} {100 * ok['fixed']:.1f} %, information gain {100 * ok['adaptive_no_choice']:.1f} %, "
          f"with numbered choice {100 * ok['adaptive']:.1f} %", file=out)
    print(f"information gain vs optimum: {100 * report['information_gain_over_optimum']:+.2f} %; "
          f"{100 * report['fewer_than_fixed']:.1f} % fewer questions than {fixed}.yaml's fixed order "
          f"({100 * report['fewer_than_fixed_with_choice']:.1f} % with the numbered choice)", file=out)
    said, desc_ok = report["answers_per_dialogue"], report["success_describing"]
    print("answers per dialogue (the final yes included), one attribute at a time -> describing the object "
          "first:", file=out)
    for flow, label in (("fixed", f"{fixed}.yaml"), ("adaptive", "adaptive.yaml"),
                        ("adaptive_no_choice", "adaptive, no choice")):
        print(f"  {label:<20} {said['one_attribute'][flow]:.3f} -> {said['describes'][flow]:.3f}  "
              f"(success {100 * desc_ok[flow]:.1f} %)", file=out)
    if report["every_value"]:
        print(f"every value forced: the {len(report['every_value'])} colours and categories of data/kitchen.yaml, "
              "one a scene in turn", file=out)
    for f in report["failures"] if not args.noise else ():  # with wrong answers, some are expected to fail
        force = f", force={tuple(f['forced'])!r}" if f["forced"] else ""
        print(f"  failed: {f['flow']}, {f['person']}, {report['world']} scene({f['seed']}, {f['objects']}{force}) "
              f"target {f['target']}", file=out)
    if args.plot:
        print(f"plot: {args.plot}", file=out)
    return 0


def _run_loop(args: argparse.Namespace) -> dict[str, Any]:
    from ..bench.loop import bench_loop

    return bench_loop(scenes=args.scenes, seed=args.seed, photos=args.photos, backend=args.backend)


def _show_loop(report: dict[str, Any], args: argparse.Namespace, out: TextIO) -> int:
    print(f"perception ({report['backend']}) in the loop: {report['scenes']} photo-like scenes per set (seeds from "
          f"{report['seed']}); the person answers from the truth, the robot asks about what it perceived", file=out)
    print(f"{'set':<16}{'way of asking':<28}{'dialogues':>10}{'success':>9}{'questions':>11}", file=out)
    for name, rows in report["sets"].items():
        for way, row in rows.items():
            print(f"{name:<16}{way:<28}{row['dialogues']:>10}{100 * row['success']:>8.1f}%"
                  f"{row['mean_questions']:>11.3f}", file=out)
        gone = report["missed"][name]
        print(f"{'':<16}(objects perception missed, no dialogue can find: {gone['missed']} of {gone['objects']})",
              file=out)
    return 0


def _run_references(args: argparse.Namespace) -> dict[str, Any]:
    from .. import locales
    from ..bench.references import bench_references

    for locale in args.locale or ():
        if locale not in locales():
            args.usage(f"--locale {locale!r}: no such locale (known: {', '.join(locales())})")
    return bench_references(scenes=args.scenes, seed=args.seed, flow=args.dialog,
                            locales=tuple(args.locale or ()) or None, show=args.show)


def _show_references(report: dict[str, Any], args: argparse.Namespace, out: TextIO) -> int:
    print(f"{report['cases']} referring expressions through {report['flow']}.yaml: the person says the expression, "
          "then answers truthfully in its locale; answers to identification, the final yes included "
          f"(generated tables: {report['scenes']} per locale, seeds from {report['seed']})", file=out)
    print(f"{'':<13}{'cases':>7}{'success':>9}{'answers':>9}{'at best':>9}", file=out)
    for locale, data in report["by_locale"].items():
        print(f"[{locale}]", file=out)
        for label, row in [("all", data["all"]), ("hand-written", data["hand"]), ("generated", data["template"]),
                           *data["constructions"].items()]:
            if row["n"]:
                print(f"  {label:<11}{row['n']:>7}{100 * row['success']:>8.1f}%{row['answers']:>9.2f}"
                      f"{100 * row['at_best']:>8.1f}%", file=out)
    print("at best: identified in as few answers as can be (the expression and yes: 2; with a correction: 3)",
          file=out)
    for case in report["slow"]:
        print(f"\n{case['locale']} {case['source']} {case['construction']} ({case['scene']}, object {case['target']}): "
              f"{case['text']!r}, {case['answers']} answers", file=out)
        for line in case["transcript"]:
            print(f"    {line}", file=out)
    return 0


def _print_confusion(title: str, table: dict[str, dict[str, int]], out: TextIO) -> None:
    """A confusion matrix: a row per true label, a column per label found."""
    found = sorted({f for fs in table.values() for f in fs})
    if not found:
        return
    width = max(7, *(len(f) for f in found))
    print(f"  {title} (rows: truth, columns: found)", file=out)
    print("    " + " " * width + "".join(f"{f:>{width + 1}}" for f in found), file=out)
    for t, fs in table.items():
        print(f"    {t:<{width}}" + "".join(f"{fs.get(f, '.') if fs.get(f) else '.':>{width + 1}}" for f in found),
              file=out)


def _run_perception(args: argparse.Namespace) -> dict[str, Any]:
    from ..bench.perception import bench_perception
    from .perception import parse_size

    backends = args.backend.split(",") if args.backend else None
    width, height = parse_size(args.size)
    report = bench_perception(scenes=args.scenes, seed=args.seed, draw=args.draw, backends=backends,
                              width=width, height=height)
    if args.photos:
        from ..bench.photos import bench_photos

        report["photos"] = {labels: bench_photos(labels, backends=backends, draw=args.draw) for labels in args.photos}
    return report


def _show_perception(report: dict[str, Any], args: argparse.Namespace, out: TextIO) -> int:
    cols = ["precision", "recall", "shape_accuracy", "color_accuracy", "alpha_accuracy", "median_ms"]
    heads = ["precision", "recall", "shape", "colour", "alpha", "ms/image"]
    if report["scenes_per_set"]:
        print(f"{report['scenes_per_set']} generated {report['size'][0]}x{report['size'][1]} scenes per set, seeds "
              f"{report['first_seed']}-{report['first_seed'] + report['scenes_per_set'] - 1}; shape and colour on "
              "fully visible objects", file=out)
    else:
        print("no generated scenes (--scenes 0): the labelled photos only", file=out)
    for set_name, data in report["sets"].items():
        print(f"\n[{set_name}]", file=out)
        print(f"{'backend':<10}" + "".join(f"{h:>11}" for h in heads) + f"{'objects':>9}", file=out)
        for backend, row in data.items():
            if not isinstance(row, dict):
                continue
            print(f"{backend:<10}" + "".join(f"{row[c]:>11}" for c in cols) + f"{row['truth']:>9}", file=out)
        if "thesis_ms_per_blocks_ms" in data:
            print(f"thesis time / blocks time: {data['thesis_ms_per_blocks_ms']}", file=out)
        for backend, row in data.items():
            if isinstance(row, dict):
                for kind in ("shape_confusion", "color_confusion", "alpha_confusion"):
                    _print_confusion(f"{backend}, {kind.split('_')[0]}", row[kind], out)
    if report.get("photos"):
        from ..bench.photos import photo_lines

        for labels, backends in report["photos"].items():
            print("\n" + "\n".join(photo_lines(labels, backends)), file=out)
    if args.draw:
        print(f"\npictures of the failures: {args.draw}", file=out)
    return 0
