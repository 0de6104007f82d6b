"""Features recognised on the neutral model, once, for view selection, sections and
dimensioning: sets of parallel surfaces (``parallel_surfaces``), bores (``bores``),
ribs (``ribs``), and holes with their ends, threads and patterns (``holes``,
``hole_patterns``)."""
