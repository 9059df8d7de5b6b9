"""A generic fixed-step co-simulation core: an SSP 1.0 reader and an FMI 2.0 / 3.0
Co-Simulation master on fmpy. It imports nothing of the rest of the package (the
Stewart platform's systems, experiments and study build on it)."""
