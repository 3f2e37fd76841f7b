"""The Qt application: main window, views, wizard pages, palettes, plots. No mathematics, no SQL."""
