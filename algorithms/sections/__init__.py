"""The sections stage: what Algorithms D and E decide, cut by the kernel, drawn and hatched."""
