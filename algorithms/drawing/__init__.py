"""The drawing's data: curves, views, sheet, and the view frames."""
