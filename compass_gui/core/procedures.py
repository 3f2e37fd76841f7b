"""The procedures' fixed steps: the preparation checklist and Airy's sequence.

Domain knowledge, shared by the flows that guide a survey and the report that
records it.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["AIRY_SEQUENCE", "CHECKLIST", "AiryStep"]

CHECKLIST = (
    ("binnacle", "binnacle secure and the lubber line on the fore-and-aft line"),
    ("flinders", "Flinders bar set (length recorded)"),
    ("spheres", "spheres set and free of permanent magnetism"),
    ("heeling", "heeling magnet set"),
    ("keel", "ship upright, on an even keel"),
    ("iron", "no moving iron near the compass (cranes, derricks, boats, cargo)"),
)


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
