"""Tables 7-9 recomputed: the thesis' survey ratings and Feature Congestion values put through
its calibration (:mod:`.calibration`), each cell reproduced or not, and why not."""

from __future__ import annotations

from typing import Any

from .calibration import Agreement, Calibration, calibrate
from .categories import thesis_categories
from .tables import appendix_b, tables

__all__ = ["RATERS", "thesis_calibration", "thesis_survey"]

#: Table 7's raters; the thesis set Table 8 from all four (Average and δ of A, B, C, Singular):
#: with A, B and C alone, level 4's least deviation takes image 87 too (1.6288-1.7337, not Table 8's
#: 1.7099-1.7337), and level 5 has only image 25.
RATERS = ("singular", "A", "B", "C")


def thesis_ratings() -> dict[str, Agreement]:
    return {str(i): Agreement(tuple(float(r[k]) for k in RATERS)) for i, r in tables()["images"].items()}


def thesis_fc() -> dict[str, float]:
    return {str(i): float(r["fc"]) for i, r in tables()["images"].items()}


def thesis_calibration() -> Calibration:
    """``itr calibrate`` on Table 7's ratings and Table 9's Feature Congestion values."""
    return calibrate(thesis_ratings(), thesis_fc(), source="Tables 7 and 9")


def _table7() -> dict[str, Any]:
    rows: list[dict[str, Any]] = []
    off: list[dict[str, Any]] = []
    for i, r in tables()["images"].items():
        three, four = Agreement(tuple(float(r[k]) for k in ("A", "B", "C"))), Agreement(tuple(
            float(r[k]) for k in RATERS))
        ours = [three.level, round(three.sd, 3), four.level, round(four.sd, 3)]
        printed = [float(x) for x in tables()["table7_printed"][i]]
        rows.append({"image": i, "mean_abc": round(three.mean, 3), "sd_abc": ours[1], "mean_all": round(four.mean, 3),
                     "sd_all": ours[3], "printed": printed})
        names = ("Average(A,B,C)", "δ(A,B,C)", "Average(A,B,C,Singular)", "δ(A,B,C,Singular)")
        off += [{"image": i, "column": n, "ours": o, "printed": p} for n, o, p in zip(names, ours, printed,
                                                                                    strict=True) if abs(o - p) > 5e-4]
    return {"images": rows, "cells": 4 * len(rows), "off": off, "reproduced": not off,
            "note": "the averages are printed rounded half up (image 40: 2.5 printed 3; image 98: 4.5 printed 5)"}


def _why(level: int, bound: float, cal: Calibration) -> str:
    """Why the thesis' bound is not what its method gives: whose value it is, and where that image stands."""
    whose = [k for k, v in cal.fc.items() if abs(v - bound) < 5e-5]
    chosen = cal.chosen.get(level, [])
    least = min((cal.images[k].sd for k in chosen), default=0.0)
    said = []
    for k in whose:
        a = cal.images[k]
        if a.level != level:
            printed = tables()["table7_printed"].get(int(k), [0, 0, "?"])[2]
            said.append(f"{bound} is image {k}'s Feature Congestion, but image {k}'s mean rating {a.mean:.2f} "
                        f"rounds to level {a.level}, not {level} (Table 7 prints its average as {printed})")
        else:
            said.append(f"{bound} is image {k}'s Feature Congestion; image {k} is of level {level} but its "
                        f"deviation {a.sd:.3f} is above the level's least ({least:.3f}, image "
                        f"{', '.join(chosen)}): the thesis took every image of the level")
    return "; ".join(said) or f"no image has the Feature Congestion value {bound}"


def _table8(cal: Calibration) -> dict[str, Any]:
    printed = thesis_categories().feature_congestion
    rows: list[dict[str, Any]] = []
    for level, (lo, hi) in sorted(printed.items()):
        ours = cal.ranges[level]
        cells = []
        for end, p, o in (("low", lo, ours[0]), ("high", hi, ours[1])):
            ok = abs(p - o) < 5e-5
            cells.append({"end": end, "printed": p, "ours": o, "reproduced": ok, **({} if ok else {
                "why_not": _why(level, p, cal)})})
        rows.append({"level": level, "images": cal.chosen.get(level, []), "cells": cells})
    n = sum(c["reproduced"] for r in rows for c in r["cells"])
    return {"levels": rows, "cells_reproduced": n, "cells": 2 * len(rows), "reproduced": n == 2 * len(rows)}


def _table9(cal: Calibration) -> dict[str, Any]:
    printed = {str(i): int(r["fc_category"]) for i, r in tables()["images"].items()}
    thesis = thesis_categories()
    rows: list[dict[str, Any]] = []
    for k in sorted(printed, key=lambda k: cal.fc[k]):
        value = cal.fc[k]
        rows.append({"image": k, "fc": value, "printed": printed[k], "in_ranges": thesis.fc_levels(value),
                     "from_table8": thesis.fc_category(value), "from_our_table8": cal.final[k]})
    from8 = sum(r["from_table8"] == r["printed"] for r in rows)
    ours = sum(r["from_our_table8"] == r["printed"] for r in rows)
    return {"images": rows, "from_table8_matching": from8, "from_our_table8_matching": ours,
            "reproduced": from8 == len(rows),
            "rule": "the mean of the levels whose Table 8 range holds the value, rounded half up "
                    "(\"we averaged all the categories together\")"}


def _table10() -> dict[str, Any]:
    """The workload levels ``itr calibrate`` would make from Appendix B's 507 objects (one rater's
    NOQ and W as it prints them), beside Table 10, with Table 12's figure for both."""
    rows = appendix_b()
    objects = {(str(r["image"]), i): Agreement((float(r["noq"]),)) for i, r in enumerate(rows)}
    w = {(str(r["image"]), i): float(r["W"]) for i, r in enumerate(rows)}
    cal = calibrate(thesis_ratings(), thesis_fc(), objects=objects, workloads=w, source="Appendix B")
    ours = cal.workload
    assert ours is not None  # (every Appendix B object has its questions and its W)
    printed = thesis_categories().workload
    return {"ours": {k: list(v) for k, v in ours.final.items()}, "printed": {k: list(v) for k, v in printed.items()},
            "percent_match": ours.percent_match, "printed_percent_match": tables()["table12_percent_match"],
            "reproduced": False,
            "why_not": "Table 10 was not made from the questions: the thesis cut the sorted distinct workloads at "
                       "the knee of Figure 21's curve (6.82 to 17.81 as level 4, the part below in three); from "
                       "the 507 objects' questions, the survey's method gives other bounds, with the matches shown"}


def thesis_survey() -> dict[str, Any]:
    """Tables 7, 8 and 9, recomputed, with the printed values beside ours; and Table 10 as the
    survey's method would make it from Appendix B's questions."""
    cal = thesis_calibration()
    return {"table7": _table7(), "table8": _table8(cal), "table9": _table9(cal), "table10_from_questions": _table10()}
