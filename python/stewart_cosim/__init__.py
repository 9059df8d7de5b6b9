"""The fmpy master of the hydraulic Stewart platform FMUs: the paper's experiment, the
uncertainty study, the tuning and the report.

The package is in layers along the data's way; a module imports only from its own layer
or from the layers before it (tests/python/package/test_layers.py walks the imports and fails on
an upward import or a cycle):

1. ``cosim``: a generic co-simulation core (SSP reader, FMI master), nothing of this project;
2. ``system``: the project's systems (paths, the controllers' interface and registry, a
   user's controllers, the SSP writer, the one-FMU loops);
3. ``experiments``: the paper's protocol and sweep, metrics, health verdict, slam run;
4. ``study``: the uncertainty study, the tuning and the Dask cluster;
5. ``view``: the 3D view;
6. ``report``: the main report's tables and figures;
7. the command line: ``cli`` (``__main__`` calls ``cli.main``) and the entry points kept
   at their old module paths (``bench_study``, ``bench_libraries``, ``loop_fmu``).
"""

# The layers, lowest first: each a tuple of the modules (or subpackages) it holds.
LAYERS = (
    ("cosim",),
    ("system",),
    ("experiments",),
    ("study",),
    ("view",),
    ("report",),
    ("cli", "__main__", "bench_study", "bench_libraries", "loop_fmu"),
)
