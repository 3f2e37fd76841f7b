"""The printable error plots: m_B, m_C of a single-heading update (the seed's Fig. 1), and a fit's residuals."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from compass_gui.core.accuracy import InstrumentErrors, UpdateErrors, update_errors
from compass_gui.core.angles import format_heading
from compass_gui.core.coefficients import ExactCoefficients
from compass_gui.core.i18n import format_text, translate
from compass_gui.core.swing import SwingFit
from compass_gui.report.page import Page, decimal_ticks, fit_size, print_style, wrap_mm

__all__ = ["error_axes", "error_figure", "residual_axes", "residual_figure"]

_HEADINGS = np.arange(0.0, 360.5, 2.0)


def _heading_axis(axes: Axes) -> None:
    axes.set_xlim(0, 360)
    axes.set_xticks(range(0, 361, 45))
    axes.set_xticklabels([f"{h % 360:03d}" for h in range(0, 361, 45)])
    axes.set_xlabel(translate("Figures", "Compass heading (°)"))
    axes.grid(True, linewidth=0.3, color="0.6")
    decimal_ticks(axes)


def error_axes(
    axes: Axes,
    errors: InstrumentErrors,
    coefficients: ExactCoefficients | None = None,
    simulated: UpdateErrors | None = None,
) -> UpdateErrors:
    """m_B, m_C against the update's compass heading; the Monte Carlo points over them; best and worst marked."""
    analytic = update_errors(_HEADINGS, errors, coefficients=coefficients)
    axes.plot(
        analytic.compass_deg,
        analytic.m_B_deg,
        color="black",
        linewidth=1.4,
        label=translate("Figures", "m_B (eq. 16)"),
    )
    axes.plot(
        analytic.compass_deg,
        analytic.m_C_deg,
        color="black",
        linewidth=1.4,
        linestyle="--",
        label=translate("Figures", "m_C (eq. 16)"),
    )
    if simulated is not None:
        axes.plot(
            simulated.compass_deg,
            simulated.m_B_deg,
            "o",
            color="black",
            markersize=3.5,
            label=translate("Figures", "m_B, Monte Carlo"),
        )
        axes.plot(
            simulated.compass_deg,
            simulated.m_C_deg,
            "s",
            color="black",
            markersize=3.5,
            markerfacecolor="white",
            label=translate("Figures", "m_C, Monte Carlo"),
        )
    best, worst = analytic.best_heading(), analytic.worst_heading()
    axes.axvline(best, color="0.35", linewidth=1.0, linestyle=":")
    axes.axvline(worst, color="0.35", linewidth=1.0, linestyle="-.")
    top = float(max(analytic.m_B_deg.max(), analytic.m_C_deg.max())) * 1.45
    axes.text(
        best,
        top * 0.03,
        " " + format_text(translate("Figures", "best {heading}"), heading=format_heading(best, 0)),
        fontsize=7,
        va="bottom",
        parse_math=False,
    )
    axes.text(
        worst,
        top * 0.03,
        " "
        + format_text(translate("Figures", "worst {heading}"), heading=format_heading(worst, 0)),
        fontsize=7,
        va="bottom",
        parse_math=False,
    )
    axes.set_ylim(0.0, top)
    axes.set_ylabel(translate("Figures", "Error of B and C (°)"))
    _heading_axis(axes)
    axes.legend(loc="upper center", fontsize=7, frameon=False, ncols=4)
    return analytic


def error_figure(
    errors: InstrumentErrors,
    coefficients: ExactCoefficients | None = None,
    simulated: UpdateErrors | None = None,
    *,
    title: str = "",
    paper: str = "A4",
) -> Figure:
    """A printable page: the errors of a single-heading update against compass heading."""
    with print_style():
        page = Page(paper)
        margin = 15.0
        width = page.width - 2 * margin
        heading = title or translate("Figures", "Accuracy of a single-heading update of B and C")
        page.text(margin, 20, heading, size=fit_size([heading], width, 13, "bold"), weight="bold")
        page.text(
            margin,
            28,
            format_text(
                "m_δ = {deviation:g}°, m_Hk/H_k = {force:g} %, m_H/H = {shore:g} %, m_λ/λ = {lam:g} %",
                deviation=errors.deviation_deg,
                force=100 * errors.force_rel,
                shore=100 * errors.shore_rel,
                lam=100 * errors.lambda_rel,
            ),
            size=9,
        )
        axes = page.axes(margin + 12, 36, page.width - 2 * margin - 14, 120)
        analytic = error_axes(axes, errors, coefficients, simulated)
        y = 172.0
        lines = [
            format_text(
                translate("Figures", "M_δ = √(m_B² + m_C²) = {M:.2f}° (eq. 18)."),
                M=float(analytic.M_deg.max()),
            ),
            format_text(
                translate(
                    "Figures",
                    "Best compass heading for an update with these instruments: {best}; "
                    "worst: {worst}.",
                ),
                best=format_heading(analytic.best_heading(), 0),
                worst=format_heading(analytic.worst_heading(), 0),
            ),
            translate(
                "Figures",
                "On north and south B rests on the deflector (H_k, H, λ), C on the deviation; "
                "on east and west the other way round.",
            ),
        ]
        if simulated is not None:
            at = update_errors(simulated.compass_deg, errors, coefficients=coefficients)
            gap = float(
                max(
                    np.max(np.abs(simulated.m_B_deg - at.m_B_deg)),
                    np.max(np.abs(simulated.m_C_deg - at.m_C_deg)),
                )
            )
            lines.append(
                format_text(
                    translate(
                        "Figures",
                        "The Monte Carlo check (eq. 8 solved for every trial) agrees with eq. (16) "
                        "within {gap:.3f}°.",
                    ),
                    gap=gap,
                )
            )
        for line in lines:
            for part in wrap_mm(line, page.width - margin - 8.0, 9):  # to 8 mm from the edge
                page.text(margin, y, part, size=9)
                y += 4.6
            y += 1.4
        return page.figure


def residual_axes(axes: Axes, fit: SwingFit) -> None:
    """Residuals of a swing against compass heading with ±σ and ±3σ bands; suspect readings ringed."""
    compass = np.array([r.compass_deg for r in fit.residuals])
    residual = np.array([r.residual_deg for r in fit.residuals])
    sigma = fit.sigma_deg
    if sigma is not None and sigma > 0:
        axes.axhspan(
            -sigma, sigma, color="0.85", linewidth=0, label="±σ"
        )  # symbols: never translated
        for sign in (1, -1):
            axes.axhline(
                sign * 3 * sigma,
                color="0.4",
                linewidth=0.8,
                linestyle="--",
                label="±3σ" if sign == 1 else None,
            )
    axes.axhline(0.0, color="black", linewidth=0.6)
    axes.vlines(compass, 0.0, residual, color="black", linewidth=1.0)
    axes.plot(
        compass,
        residual,
        "o",
        color="black",
        markersize=3.5,
        label=translate("Figures", "residual"),
    )
    suspects = [r for r in fit.residuals if r.suspect]
    if suspects:
        axes.plot(
            [r.compass_deg for r in suspects],
            [r.residual_deg for r in suspects],
            "o",
            markersize=10,
            markerfacecolor="none",
            markeredgecolor="black",
            label=translate("Figures", "suspect"),
        )
    limit = max(float(np.max(np.abs(residual))) * 1.3, 3.2 * sigma if sigma else 0.0, 0.2)
    axes.set_ylim(-limit, limit)
    axes.set_ylabel(translate("Figures", "Observed − fitted (°)"))
    _heading_axis(axes)
    axes.legend(loc="upper right", fontsize=7, frameon=False, ncols=4)


def residual_figure(fit: SwingFit, *, title: str = "", paper: str = "A4") -> Figure:
    """A printable page: the residuals of a swing (``title``: "Residuals of the swing", translated)."""
    with print_style():
        page = Page(paper)
        heading = title or translate("Figures", "Residuals of the swing")
        page.text(
            15, 20, heading, size=fit_size([heading], page.width - 30, 13, "bold"), weight="bold"
        )
        sigma = (
            format_text(
                translate("Figures", "σ = {sigma:.2f}° (%n degrees of freedom)", None, fit.dof),
                sigma=fit.sigma_deg,
            )
            if fit.sigma_deg is not None
            else translate("Figures", "no redundancy")
        )
        page.text(15, 28, sigma, size=9)
        residual_axes(page.axes(27, 36, page.width - 44, 110), fit)
        return page.figure
