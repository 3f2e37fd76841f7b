"""What leaves the laptop: the deviation card, the survey report, the error plots.

Drawn with matplotlib's object API (never pyplot), imported only when
something is printed; no Qt here, so compass-cli makes the same PDF headless.
"""
