"""Writers: SVG, DXF, the report, the cross-check overlay."""
