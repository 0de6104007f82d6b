"""The sheet: views laid out with their annotations, scale and sheet size chosen."""
