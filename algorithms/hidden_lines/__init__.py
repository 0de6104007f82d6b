"""The hidden-line core (thesis 8.2), Algorithm F (8.3) and the agreement with other projections."""
