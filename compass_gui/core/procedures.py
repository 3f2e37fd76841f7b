"""The procedures' fixed steps: the preparation checklist and Airy's sequence.

Domain knowledge, shared by the flows that guide a survey and the report that
records it.
"""

from __future__ import annotations

from dataclasses import dataclass

from compass_gui.core.i18n import QT_TRANSLATE_NOOP, translate

__all__ = ["AIRY_SEQUENCE", "CHECKLIST", "AiryStep", "checklist_text"]

# (key, text): the texts are shown with checklist_text (translated, context "Procedures")
CHECKLIST = (
    (
        "binnacle",
        QT_TRANSLATE_NOOP(
            "Procedures", "binnacle secure and the lubber line on the fore-and-aft line"
        ),
    ),
    ("flinders", QT_TRANSLATE_NOOP("Procedures", "Flinders bar set (length recorded)")),
    ("spheres", QT_TRANSLATE_NOOP("Procedures", "spheres set and free of permanent magnetism")),
    ("heeling", QT_TRANSLATE_NOOP("Procedures", "heeling magnet set")),
    ("keel", QT_TRANSLATE_NOOP("Procedures", "ship upright, on an even keel")),
    (
        "iron",
        QT_TRANSLATE_NOOP(
            "Procedures", "no moving iron near the compass (cranes, derricks, boats, cargo)"
        ),
    ),
)


def checklist_text(key: str) -> str:
    """The checklist's item ``key`` in the installed language."""
    return translate("Procedures", dict(CHECKLIST)[key])


@dataclass(frozen=True)
class AiryStep:
    """One heading of Airy's sequence: which corrector, and all or half of the deviation."""

    magnetic_deg: float
    coefficient: str  # the corrector's coefficient: "B", "C" or "D"
    fraction: float  # 1: remove all of the deviation; 0.5: remove half

    @property
    def name(self) -> str:
        return {0: "N", 45: "NE", 90: "E", 135: "SE", 180: "S", 225: "SW", 270: "W", 315: "NW"}[
            int(self.magnetic_deg)
        ]


AIRY_SEQUENCE = (
    AiryStep(0.0, "C", 1.0),
    AiryStep(90.0, "B", 1.0),
    AiryStep(180.0, "C", 0.5),
    AiryStep(270.0, "B", 0.5),
    AiryStep(45.0, "D", 1.0),
    AiryStep(135.0, "D", 0.5),
)
