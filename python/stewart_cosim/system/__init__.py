"""The project's systems: where its files are (paths), the controllers' interface and
their registry, a user's own controller FMUs, the closed loop's SSP writer and the
one-FMU loops."""
