"""The navigator: vessels → compasses → card history."""

from __future__ import annotations

from dataclasses import dataclass

from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import QTreeWidget, QTreeWidgetItem, QWidget

from compass_gui.survey.workspace import VesselNode
from compass_gui.ui.text import plain_tooltip

__all__ = ["Navigator", "NavigatorItem"]

_ROLE = Qt.ItemDataRole.UserRole


@dataclass(frozen=True)
class NavigatorItem:
    """What a row of the navigator stands for."""

    kind: str  # "vessel", "compass" or "card"
    vessel_id: int
    compass_id: int | None = None
    card_id: int | None = None


class Navigator(QTreeWidget):
    """Emits :attr:`picked` with a :class:`NavigatorItem` when the user selects a row."""

    picked = Signal(object)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setHeaderHidden(True)
        self.setMinimumWidth(250)
        self.itemSelectionChanged.connect(self._selection_changed)

    def show_tree(self, tree: list[VesselNode], select: NavigatorItem | None = None) -> None:
        self.blockSignals(True)
        self.clear()
        kinds = {
            "full": self.tr("full compensation"),
            "update": self.tr("update on one heading"),
            "lambda": self.tr("λ"),
            "imported": self.tr("imported"),
        }
        positions = {
            "standard": self.tr("Standard compass"),
            "steering": self.tr("Steering compass"),
            "spare": self.tr("Spare compass"),
        }
        target = None
        for node in tree:
            vessel = node.vessel
            title = vessel.name + (self.tr(" (demo)") if vessel.demo else "")
            vessel_item = QTreeWidgetItem([title])
            vessel_item.setData(0, _ROLE, NavigatorItem("vessel", vessel.key))
            vessel_item.setToolTip(
                0,
                plain_tooltip(  # the call sign is as typed: never HTML
                    " · ".join(
                        x
                        for x in (f"IMO {vessel.imo}" if vessel.imo else "", vessel.call_sign)
                        if x
                    )
                ),
            )
            self.addTopLevelItem(vessel_item)
            for compass_node in node.compasses:
                compass = compass_node.compass
                label = positions[compass.position] + (
                    f" · {compass.serial}" if compass.serial else ""
                )
                compass_item = QTreeWidgetItem([label])
                compass_item.setData(0, _ROLE, NavigatorItem("compass", vessel.key, compass.key))
                vessel_item.addChild(compass_item)
                for number, card in reversed(list(enumerate(compass_node.cards, start=1))):
                    text = self.tr("Card {number} · {date} · {kind}").format(
                        number=number, date=card.issued.isoformat(), kind=kinds[card.kind]
                    )
                    card_item = QTreeWidgetItem([text])
                    card_item.setData(
                        0, _ROLE, NavigatorItem("card", vessel.key, compass.key, card.key)
                    )
                    compass_item.addChild(card_item)
            vessel_item.setExpanded(True)
            for i in range(vessel_item.childCount()):
                child = vessel_item.child(i)
                if child is not None:
                    child.setExpanded(True)
        if select is not None:
            target = self.item_for(select)
        if target is None and self.topLevelItemCount():
            target = self.topLevelItem(0)
        self.blockSignals(False)
        if target is not None:
            self.setCurrentItem(target)
        else:
            self.picked.emit(None)

    def items(self) -> list[tuple[QTreeWidgetItem, NavigatorItem]]:
        found: list[tuple[QTreeWidgetItem, NavigatorItem]] = []
        stack = [self.topLevelItem(i) for i in range(self.topLevelItemCount())]
        while stack:
            item = stack.pop(0)
            if item is None:
                continue
            found.append((item, item.data(0, _ROLE)))
            stack[0:0] = [item.child(i) for i in range(item.childCount())]
        return found

    def item_for(self, wanted: NavigatorItem) -> QTreeWidgetItem | None:
        for item, data in self.items():
            if data == wanted:
                return item
        # fall back to the closest: the compass, then the vessel
        for item, data in self.items():
            if (
                wanted.compass_id is not None
                and data.kind == "compass"
                and data.compass_id == wanted.compass_id
            ):
                return item
        for item, data in self.items():
            if data.kind == "vessel" and data.vessel_id == wanted.vessel_id:
                return item
        return None

    def current(self) -> NavigatorItem | None:
        item = self.currentItem()
        return item.data(0, _ROLE) if item is not None else None

    def _selection_changed(self) -> None:
        self.picked.emit(self.current())
