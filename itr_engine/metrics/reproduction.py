"""``itr reproduce``: the thesis' numbers recomputed from Appendix B, with what matches and what does not."""

from __future__ import annotations

from collections import defaultdict
from typing import Any

from .categories import thesis_categories
from .survey_tables import thesis_survey
from .tables import appendix_b, noq_category, tables, upper_category, workload_category
from .workload import clutter_of, ease, variability, workload

__all__ = ["exact_v", "reproduce"]


def exact_v(printed: float) -> float:
    """V as the thesis computed it: Appendix B prints 1/(s h) rounded (0.01563 for 1/64), which
    the exponential of Eq. 5 amplifies; a printed value within 0.1 % of 1/n is taken as 1/n. Four
    rows print 0.33 for a third, and their E, C and W were computed from 0.33, so they stay."""
    n = round(1 / printed)
    return 1.0 / n if abs(printed * n - 1) < 1e-3 else printed


def _recomputed(row: dict[str, Any]) -> dict[str, float]:
    """E, C and W of one Appendix B row, from its V and α (Equations 2, 4, 5)."""
    e = ease(exact_v(row["V"]), row["alpha"])
    c = clutter_of(e)
    return {"E": e, "C": c, "W": workload(c)}


def _columns() -> dict[str, Any]:
    worst: dict[str, float] = {"E": 0.0, "C": 0.0, "W": 0.0}
    off = []
    for r in appendix_b():
        for key, value in _recomputed(r).items():
            rel = abs(value - r[key]) / abs(r[key])
            worst[key] = max(worst[key], rel)
            if rel > 1e-3:
                off.append({"image": r["image"], "object": r["object"], "column": key, "printed": r[key],
                            "recomputed": value})
    return {"rows": len(appendix_b()), "worst_relative_error": worst, "off_by_more_than_0.1%": off,
            "reproduced": not off}


def _table12() -> dict[str, Any]:
    total: dict[int, int] = defaultdict(int)
    same: dict[int, int] = defaultdict(int)
    pairs = [(noq_category(r["noq"]), workload_category(_recomputed(r)["W"])) for r in appendix_b()]
    for k, w_cat in pairs:
        total[k] += 1
        same[k] += w_cat == k
    ours = {k: round(100 * same[k] / total[k], 2) for k in sorted(total)}
    merged = round(100 * (same[3] + same[4]) / (total[3] + total[4]), 2)
    # the thesis merges categories 3 and 4 of both measures: an object matches when both are in {3, 4}
    both = sum(1 for k, w_cat in pairs if k in (3, 4) and w_cat in (3, 4))
    printed = {int(k): float(v) for k, v in tables()["table12_percent_match"].items()}
    printed_merged = float(tables()["combined_3_4_percent_match"])
    merged_match = round(100 * both / (total[3] + total[4]), 2)
    return {"objects_per_noq_category": dict(sorted(total.items())), "percent_match": ours, "printed": printed,
            "reproduced": all(abs(ours[k] - printed[k]) < 0.01 for k in printed),
            "combined_3_4": {"percent_match": merged_match, "sum_of_separate_matches": merged,
                             "printed": printed_merged, "reproduced": abs(merged_match - printed_merged) < 0.01}}


def _worked_examples() -> list[dict[str, Any]]:
    out = []
    for ex in tables()["worked_examples"]:
        v = variability(ex["s"], ex["h"])
        e = ease(v, ex["alpha"])
        c = clutter_of(e)
        w = workload(c)
        got = {"V": v, "E": e, "C": c, "W": w}
        ok = all(abs(got[k] - ex[k]) <= 0.006 * abs(ex[k]) + 5e-5 for k in got)
        out.append({"name": ex["name"], "s": ex["s"], "h": ex["h"], "alpha": ex["alpha"],
                    "recomputed": {k: round(x, 6) for k, x in got.items()},
                    "printed": {k: ex[k] for k in got}, "reproduced": ok})
    return out


_TABLE14 = {  # printed: image -> (FC category, averaged object clutter category, scene clutter category)
    25: (5, 1, 1), 36: (4, 1, 2), 38: (5, 1, 1), 39: (5, 1, 2), 40: (3, 1, 2), 74: (2, 1, 2), 76: (3, 1, 2),
    77: (1, 1, 1), 78: (4, 1, 1), 79: (3, 2, 1), 80: (5, 2, 1), 82: (2, 2, 1), 83: (3, 1, 1), 84: (3, 1, 1),
    85: (3, 3, 1), 86: (3, 4, 1), 87: (3, 4, 1), 88: (3, 4, 1), 89: (4, 4, 1), 90: (4, 4, 1), 91: (4, 4, 2),
    92: (3, 4, 3), 93: (3, 5, 4), 94: (3, 5, 4), 95: (3, 4, 3), 98: (5, 4, 2), 99: (2, 4, 5),
}


def _table14() -> dict[str, Any]:
    by_image: dict[int, list[dict[str, Any]]] = defaultdict(list)
    for r in appendix_b():
        by_image[r["image"]].append(r)
    rows: list[dict[str, Any]] = []
    for image, objs in sorted(by_image.items()):
        es = [_recomputed(r)["E"] for r in objs]
        averaged = sum(clutter_of(e) for e in es) / len(es)
        scene = clutter_of(sum(es))
        fc_cat, avg_cat, scene_cat = _TABLE14[image]
        ours_avg = upper_category(averaged, "averaged_object_clutter_upper")
        ours_scene = upper_category(scene, "scene_clutter_upper")
        rows.append({"image": image, "objects": len(objs), "averaged_object_clutter": round(averaged, 4),
                     "scene_clutter": round(scene, 5), "category": {"averaged": ours_avg, "scene": ours_scene},
                     "printed": {"averaged": avg_cat, "scene": scene_cat, "fc": fc_cat},
                     "above_table13_maximum": averaged > thesis_categories().averaged_object_clutter_upper[-1]})
    avg_ok = sum(r["category"]["averaged"] == r["printed"]["averaged"] for r in rows)
    scene_ok = sum(r["category"]["scene"] == r["printed"]["scene"] for r in rows)
    return {"images": rows, "averaged_categories_matching": avg_ok, "scene_categories_matching": scene_ok,
            "reproduced": avg_ok == len(rows) and scene_ok == len(rows),
            "why_not": ("Table 14 does not follow from Appendix B with Equations 3-4 as printed: "
                        f"{sum(r['above_table13_maximum'] for r in rows)} of {len(rows)} images have an averaged "
                        "object clutter above Table 13's maximum (3.0672), which cannot be if Table 13 was made by "
                        "dividing the maximum by 5; the thesis' Table 14 was computed from other values.")}


def reproduce() -> dict[str, Any]:
    """Every reproducible number, recomputed, with the printed value beside it."""
    return {**thesis_survey(), "appendix_b_columns": _columns(), "table12": _table12(),
            "worked_examples": _worked_examples(), "table14": _table14()}
