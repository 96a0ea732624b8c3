"""A survey file as ``itr survey`` keeps it: one CSV row per answer, appended at once (nothing is
lost at a quit or a crash), so a survey goes on where it stopped. ``itr calibrate`` reads it
(:func:`~itr_engine.metrics.calibration.read_survey`: the last answer per image and rater counts)."""

from __future__ import annotations

import csv
import io
import time
from pathlib import Path

from ..errors import CategoriesError
from ..files import read_text_capped
from .calibration import RATING_FIELDS, read_survey

__all__ = ["SurveyFile"]


class SurveyFile:
    """The rows of one rater in a survey file: what they rated, and appending their answers."""

    def __init__(self, path: str | Path, rater: str) -> None:
        if not rater.strip() or any(c in rater for c in ",\n\r\""):
            raise CategoriesError("a rater's name is a word or two, without commas or quotes", file=str(path))
        self.path, self.rater = Path(path), rater.strip()
        if not self.path.parent.is_dir():
            raise CategoriesError("its folder does not exist", file=str(path))
        self.ratings: dict[str, int] = {}  # image file name -> this rater's last rating
        self.questions: dict[tuple[str, int], int] = {}
        if self.path.exists() and self.path.stat().st_size > 0:
            survey = read_survey(self.path) if self._has_ratings() else None
            if survey is not None:
                self.ratings = {k: v[self.rater] for k, v in survey.ratings.items() if self.rater in v}
                self.questions = {k: v[self.rater] for k, v in survey.questions.items() if self.rater in v}

    def _has_ratings(self) -> bool:
        """A file with a header only (or questions only) is a survey not yet answered."""
        lines = read_text_capped(self.path, lambda why: CategoriesError(why, file=str(self.path))).splitlines()
        head = lines[0] if lines else ""
        if [c.strip() for c in head.split(",")][:2] != ["image", "rater"]:
            raise CategoriesError(f"not a survey file (its first line is {head[:50]!r}); give --out a new file or "
                                  "one itr survey wrote", file=str(self.path), line=1)
        return any(row.get("rating") for row in csv.DictReader(lines))

    def _append(self, row: dict[str, object]) -> None:
        new = not self.path.exists() or self.path.stat().st_size == 0
        out = io.StringIO()
        writer = csv.DictWriter(out, fieldnames=RATING_FIELDS, lineterminator="\n")
        if new:
            writer.writeheader()
        writer.writerow({"rater": self.rater, "time": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), **row})
        try:
            with self.path.open("a", encoding="utf-8", newline="") as fh:
                fh.write(out.getvalue())
        except OSError as exc:
            raise CategoriesError(f"cannot write the answer: {exc.strerror or exc}", file=str(self.path)) from exc

    def rate(self, image: str, rating: int) -> None:
        if rating not in (1, 2, 3, 4, 5):
            raise ValueError(f"a rating is 1-5, not {rating}")
        self._append({"image": image, "rating": rating})
        self.ratings[image] = rating

    def record_questions(self, image: str, object_id: int, questions: int) -> None:
        self._append({"image": image, "object": object_id, "questions": questions})
        self.questions[(image, object_id)] = questions
