"""The thesis's decisions: view selection (A, B, C), sections (D, E) and hatching (8.5)."""
