"""Features recognised on the neutral model, read by view selection, sections and dimensioning."""
