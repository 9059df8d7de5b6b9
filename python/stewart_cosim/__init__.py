"""Drives the project's FMUs with fmpy: the paper's experiment and its report."""
