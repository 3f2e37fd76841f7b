"""The printable error plots: m_B, m_C of a single-heading update (the seed's Fig. 1), and a fit's residuals."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from compass_gui.core.accuracy import InstrumentErrors, UpdateErrors, update_errors
from compass_gui.core.angles import format_heading
from compass_gui.core.coefficients import ExactCoefficients
from compass_gui.core.swing import SwingFit
from compass_gui.report.page import Page, print_style

__all__ = ["error_axes", "error_figure", "residual_axes", "residual_figure"]

_HEADINGS = np.arange(0.0, 360.5, 2.0)


def _heading_axis(axes: Axes) -> None:
    axes.set_xlim(0, 360)
    axes.set_xticks(range(0, 361, 45))
    axes.set_xticklabels([f"{h % 360:03d}" for h in range(0, 361, 45)])
    axes.set_xlabel("Compass heading (°)")
    axes.grid(True, linewidth=0.3, color="0.6")


def error_axes(
    axes: Axes,
    errors: InstrumentErrors,
    coefficients: ExactCoefficients | None = None,
    simulated: UpdateErrors | None = None,
) -> UpdateErrors:
    """m_B, m_C against the update's compass heading; the Monte Carlo points over them; best and worst marked."""
    analytic = update_errors(_HEADINGS, errors, coefficients=coefficients)
    axes.plot(
        analytic.compass_deg, analytic.m_B_deg, color="black", linewidth=1.4, label="m_B (eq. 16)"
    )
    axes.plot(
        analytic.compass_deg,
        analytic.m_C_deg,
        color="black",
        linewidth=1.4,
        linestyle="--",
        label="m_C (eq. 16)",
    )
    if simulated is not None:
        axes.plot(
            simulated.compass_deg,
            simulated.m_B_deg,
            "o",
            color="black",
            markersize=3.5,
            label="m_B, Monte Carlo",
        )
        axes.plot(
            simulated.compass_deg,
            simulated.m_C_deg,
            "s",
            color="black",
            markersize=3.5,
            markerfacecolor="white",
            label="m_C, Monte Carlo",
        )
    best, worst = analytic.best_heading(), analytic.worst_heading()
    axes.axvline(best, color="0.35", linewidth=1.0, linestyle=":")
    axes.axvline(worst, color="0.35", linewidth=1.0, linestyle="-.")
    top = float(max(analytic.m_B_deg.max(), analytic.m_C_deg.max())) * 1.45
    axes.text(
        best,
        top * 0.03,
        f" best {format_heading(best, 0)}",
        fontsize=7,
        va="bottom",
        parse_math=False,
    )
    axes.text(
        worst,
        top * 0.03,
        f" worst {format_heading(worst, 0)}",
        fontsize=7,
        va="bottom",
        parse_math=False,
    )
    axes.set_ylim(0.0, top)
    axes.set_ylabel("Error of B and C (°)")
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
        page.text(
            margin,
            20,
            title or "Accuracy of a single-heading update of B and C",
            size=13,
            weight="bold",
        )
        page.text(
            margin,
            28,
            f"m_δ = {errors.deviation_deg:g}°, m_Hk/H_k = {100 * errors.force_rel:g} %, m_H/H = {100 * errors.shore_rel:g} %, m_λ/λ = {100 * errors.lambda_rel:g} %",
            size=9,
        )
        axes = page.axes(margin + 12, 36, page.width - 2 * margin - 14, 120)
        analytic = error_axes(axes, errors, coefficients, simulated)
        y = 172
        lines = [
            f"M_δ = √(m_B² + m_C²) = {float(analytic.M_deg.max()):.2f}° (eq. 18).",
            f"Best compass heading for an update with these instruments: {format_heading(analytic.best_heading(), 0)}; worst: {format_heading(analytic.worst_heading(), 0)}.",
            "On north and south B rests on the deflector (H_k, H, λ), C on the deviation; on east and west the other way round.",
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
                f"The Monte Carlo check (eq. 8 solved for every trial) agrees with eq. (16) within {gap:.3f}°."
            )
        for line in lines:
            page.text(margin, y, line, size=9)
            y += 6
        return page.figure


def residual_axes(axes: Axes, fit: SwingFit) -> None:
    """Residuals of a swing against compass heading with ±σ and ±3σ bands; suspect readings ringed."""
    compass = np.array([r.compass_deg for r in fit.residuals])
    residual = np.array([r.residual_deg for r in fit.residuals])
    sigma = fit.sigma_deg
    if sigma is not None and sigma > 0:
        axes.axhspan(-sigma, sigma, color="0.85", linewidth=0, label="±σ")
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
    axes.plot(compass, residual, "o", color="black", markersize=3.5, label="residual")
    suspects = [r for r in fit.residuals if r.suspect]
    if suspects:
        axes.plot(
            [r.compass_deg for r in suspects],
            [r.residual_deg for r in suspects],
            "o",
            markersize=10,
            markerfacecolor="none",
            markeredgecolor="black",
            label="suspect",
        )
    limit = max(float(np.max(np.abs(residual))) * 1.3, 3.2 * sigma if sigma else 0.0, 0.2)
    axes.set_ylim(-limit, limit)
    axes.set_ylabel("Observed − fitted (°)")
    _heading_axis(axes)
    axes.legend(loc="upper right", fontsize=7, frameon=False, ncols=4)


def residual_figure(
    fit: SwingFit, *, title: str = "Residuals of the swing", paper: str = "A4"
) -> Figure:
    with print_style():
        page = Page(paper)
        page.text(15, 20, title, size=13, weight="bold")
        sigma = (
            f"σ = {fit.sigma_deg:.2f}° ({fit.dof} degrees of freedom)"
            if fit.sigma_deg is not None
            else "no redundancy"
        )
        page.text(15, 28, sigma, size=9)
        residual_axes(page.axes(27, 36, page.width - 44, 110), fit)
        return page.figure
