"""Features recognised on the neutral model, once, for view selection, sections and
dimensioning: sets of parallel surfaces (``parallel_surfaces``), bores (``bores``) and
ribs (``ribs``)."""
