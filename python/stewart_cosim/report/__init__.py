"""The main report: its tables and CSV files (tables), its figures (figures) and the
Trajectory demo."""
