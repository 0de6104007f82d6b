"""What is drawn on the views besides their lines: centre lines, arrows, cutting planes."""
