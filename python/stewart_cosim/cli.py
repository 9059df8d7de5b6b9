"""The paper's experiment through fmpy: SSP systems, protocol, frequency sweep, report.

Default (no option): packs target/ssp/stewart_<CONTROLLER>.ssp for every controller (PDFC, AFLC, TFL:
the FMUs of modelDescription/ with the controllers' interface),
runs the paper's protocol (each of the six sinusoids alone, then all six at once) and the
frequency sweep (0.5–10 Hz, each DOF alone) for every controller through the fmpy
master (Gauss–Seidel, 1 ms), and writes OUT/report.md with its figures and CSV files.
Controllers whose FMU is not packaged yet are listed as waiting. It also records a
slam run (the plant alone, valves held open into the end stops: OUT/runs/plant_slam.csv) and
writes OUT/view.html, the 3D view that replays every recorded run. It ends with a small
uncertainty study (`--study-plants` drawn plants, stored in OUT/study/).

Subcommands (each with --help): `view RUN.csv [...]` (writes, with `--open` opens, the 3D
view of the runs given), `study` (the uncertainty study, or one case again with --rerun),
`tune` (robust tuning of the controllers' gains), `linearize` (the plant's state-space model
at an operating point, as .npz and .mat, and its modes). Every sweep runs on Dask: a LocalCluster
of --processes workers, or an existing cluster with --scheduler.

"""

from __future__ import annotations

import argparse
import os
import pathlib
import statistics
import sys
import time

from .cosim import master, ssp
from .cosim.errors import SimulationError, SSPError
from .cosim.master import Master
from .cosim.ssp import load_system
from .experiments import protocol
from .report import figures, tables
from .report.demo import trajectory_demo
from .study import cluster
from .system import controllers, user_controllers
from .system.paths import OUT_DIR, ROOT, RepositoryNotFound
from .system.ssp_writer import build_ssp


# Where the runtime section states the whole command's time, known only at the end.
TOTAL = "\u2063TOTAL\u2063"


def _args(argv):
    p = argparse.ArgumentParser(
        prog="stewart-cosim",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--controller", action="append", metavar="NAME",
                   help=f"controller to run: {', '.join(controllers.names())} or a --controller-fmu's name "
                        "(repeatable; default: the project's, the FMUs of modelDescription/ with the controllers' "
                        "interface, or only the --controller-fmu given)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="a parameter of the controllers run, checked against each FMU's declared range and "
                        "variability (repeatable)")
    user_controllers.add_options(p)
    p.add_argument("--dof", action="append", choices=list(protocol.DOFS) + ["all"], metavar="DOF",
                   help="test to run: surge, sway, heave, roll, pitch, yaw, or 'all' (the six at once); "
                        "repeatable; default: the six alone and all six at once. The sweep follows the DOFs chosen.")
    p.add_argument("--duration", type=float, default=protocol.PAPER_DURATION,
                   help=f"simulated time of each protocol run in s (default {protocol.PAPER_DURATION:g}: "
                        f"{protocol.RAMP_TIME:g} s fade-in, {protocol.SETTLE:g} s settling, then the analysis window of whole periods)")
    p.add_argument("--out", type=pathlib.Path, default=OUT_DIR, help="output folder (default: out/)")
    p.add_argument("--no-sweep", action="store_true", help="skip the frequency sweep")
    p.add_argument("--frequencies", type=lambda s: tuple(float(x) for x in s.split(",")),
                   default=protocol.SWEEP_FREQUENCIES, help="sweep frequencies in Hz, comma-separated "
                   f"(default {','.join(f'{f:g}' for f in protocol.SWEEP_FREQUENCIES)})")
    p.add_argument("--sweep-scale", type=float, default=1.0,
                   help="sweep amplitude relative to the paper's (which falls as 1/f above the paper's frequency)")
    p.add_argument("--processes", type=int, default=os.cpu_count() or 1,
                   help="workers of the local Dask cluster (default: cores; 1: the protocol and sweep run "
                        "in this process)")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                   help="send the runs to this existing Dask scheduler instead of a local cluster")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--study-plants", type=int, default=8,
                   help="plants of the uncertainty study at the end of the report (default 8; 0: none; "
                        "`study --help` for the full study)")
    args = p.parse_args(argv)
    args.user_controllers = user_controllers.apply_options(args)
    known = user_controllers.run_names()
    for c in args.controller or []:
        if c not in known:
            p.error(f"--controller {c}: no such controller (known: {', '.join(known)}; your own: --controller-fmu PATH)")
    return args


def _timing_section(ssps: dict) -> tuple[str, dict]:
    """Where a step's time goes, per controller (heave, 2 s, in this process):
    - the loop as run (median of 3);
    - the same loop with every FMI call replaced by a C no-op: the master's own cost;
    - the same loop with a clock around every FMI call: the share of each FMU;
    - the loop written with fmpy's FMU2Slave methods, for comparison."""
    from .cosim.benchmarks import fmpy_api_loop

    info = {}
    for ctrl in ssps:
        system = protocol.system_for(ctrl)
        if any(str(c.model.fmiVersion).startswith("3.") for c in system.components.values()):
            continue  # the split below is of FMI 2.0 calls
        run = protocol.single(ctrl, "heave", duration=2.0)
        params = {"trajectory": run.trajectory_parameters()}
        m = Master(system, 1e-3, record=protocol.RECORD, parameters=params)
        med = lambda f: statistics.median(f() for _ in range(3))  # noqa: E731
        plain = med(lambda: m.run(run.duration).loop_time / run.steps)
        null = med(lambda: m.run(run.duration, null_calls=True).loop_time / run.steps)
        timed = [m.run(run.duration, timing=True).timing for _ in range(3)]
        n = timed[0]["steps"]
        share = {c: statistics.median((t["io_s"][c] + t["step_s"][c]) / n for t in timed) for c in timed[0]["io_s"]}
        total_share = sum(share.values()) or 1.0
        fmus = max(plain - null, 0.0)
        api = fmpy_api_loop(system, run.duration, params)
        info[ctrl] = dict(per_step=plain, master=null, fmus=fmus, calls=timed[0]["calls_per_step"],
                          share={c: fmus * v / total_share for c, v in share.items()}, fmpy_api=api)
    if not info:
        return "", info
    us = 1e6
    calls = next(iter(info.values()))["calls"]
    lines = [
        f"The master makes {calls} FMI calls per step (3 getReal, 2 setReal, 3 doStep) through ctypes "
        "prototypes of the FMUs' own functions; fmpy loads and instantiates the FMUs, its per-call wrappers "
        "are not in the loop. *Master* = the same loop with every FMI call replaced by a C function that "
        "returns at once (Python loop + ctypes marshalling); *FMUs* = the rest, split by a clock around each "
        "call. *fmpy API loop* = the same stepping written with `FMU2Slave.getReal/setReal/doStep`.", "",
        "| controller | per step [µs] | master [µs] | FMUs [µs] | plant [µs] | controller [µs] | trajectory [µs] "
        "| fmpy API loop [µs] |",
        "|---|---|---|---|---|---|---|---|"]
    for ctrl, v in info.items():
        sh = v["share"]
        lines.append(f"| {ctrl} | {us * v['per_step']:.1f} | {us * v['master']:.1f} "
                     f"({100 * v['master'] / v['per_step']:.0f} %) | {us * v['fmus']:.1f} | "
                     f"{us * sh['platform']:.1f} | {us * sh['controller']:.1f} | {us * sh['trajectory']:.1f} | "
                     f"{us * v['fmpy_api']:.1f} |")
    if "AFLC" in info and "TFL" in info:
        a, t = info["AFLC"]["share"]["controller"], info["TFL"]["share"]["controller"]
        lines += ["", f"The paper's claim that AFLC runs faster than model-based control: the AFLC FMU takes "
                      f"{us * a:.1f} µs per step (set inputs, get u, doStep), the computed-force TFL {us * t:.1f} µs "
                      f"({t / a:.1f}×)."]
    return "\n".join(lines), info


def _view_section(out: pathlib.Path, run_csvs: list, worst_csvs: list = (), verdicts: dict | None = None) -> str:
    """Record the slam run and write view.html with it, every protocol run and the
    uncertainty study's worst cases."""
    from .experiments.slam import SLAM_COMMAND, SLAM_DURATION, slam
    from .view import write_page

    slam_csv = slam(out / "runs" / "plant_slam.csv")
    page = write_page(run_csvs + [slam_csv] + list(worst_csvs), out / "view.html", verdicts=verdicts)
    worst = (f" Third, the uncertainty study's worst case of each controller ({', '.join(f'`study/worst/{p.name}`' for p in worst_csvs)}; "
             "drawn with the nominal geometry, which the study does not vary)." if worst_csvs else "")
    return "\n".join([
        "## 3D view", "",
        f"`view.html` ({page.stat().st_size / 2**20:.2f} MiB, works offline) replays {len(run_csvs) + 1 + len(worst_csvs)} "
        f"runs. First, the {len(run_csvs)} protocol runs: pick a test and up to three controllers to overlay, "
        "magnify the error (the deck is drawn at reference + k·(pose − reference), the reference as a black outline), "
        "hover the plots for values. Second, `runs/plant_slam.csv`: the plant alone with its valves held at "
        f"{list(SLAM_COMMAND)} × u_max for {SLAM_DURATION:g} s, so that legs run into their end stops.{worst} "
        "`stewart-cosim view RUN.csv` writes the view of any recorded run."])


def main(argv=None) -> int:
    """The console script: one plain line instead of a traceback when the repository is
    not found (run it from the repository's top folder, or set STEWART_ROOT: paths.py)."""
    try:
        return run(argv)
    except RepositoryNotFound as e:
        print(f"stewart-cosim: {e}", file=sys.stderr)
        return 2


def run(argv=None) -> int:
    """The command: a subcommand, or the paper's experiment in the steps below."""
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["view"]:
        from .view import main as view_main

        return view_main(argv[1:])
    if argv[:1] == ["linearize"]:
        from .experiments.linear_plant import main as linearize_main

        return linearize_main(argv[1:])

    from .study.commands import dispatch

    code = dispatch(argv)
    if code is not None:
        return code
    args = _args(argv)
    out: pathlib.Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    wall0 = time.perf_counter()
    # The user's controllers are the run's; the project's join them only when named.
    chosen = args.controller or args.user_controllers or list(controllers.names())
    ctrl_params = _controller_parameters(args, chosen)
    tests = args.dof or (list(protocol.DOFS) + ["all"])
    _check_duration(args.duration, tests)

    sections = ["# The paper's experiment through fmpy", "", figures.header(argv), ""]
    ssps, waiting = _systems(chosen)
    _loop_fmus(ssps, out)
    sections += _settings_sections(args, waiting)
    if ssps:
        if not _systems_load(ssps):
            return 1
        csv_dir = out / "runs"
        csv_dir.mkdir(exist_ok=True)
        runs, sweep_runs = _protocol_runs(args, ssps, tests, ctrl_params)
        try:
            all_results = cluster.run_many(runs + sweep_runs, csv_dir=csv_dir, processes=args.processes,
                                           progress=not args.no_progress, scheduler=args.scheduler)
        except (SimulationError, SSPError) as e:  # a controller FMU that will not run: its message
            print(f"stewart-cosim: {e}", file=sys.stderr)
            return 1
        n_runs = len(runs) + len(sweep_runs)
        results = all_results[: len(runs)]
        rows = [row for r in results for row in r["rows"]]
        sweep_rows = [row for r in all_results[len(runs):] for row in r["rows"]]
        sim_time = time.perf_counter() - wall0
        figure = figures.Figures()
        sections += _protocol_sections(args, out, figure, results, rows, sweep_rows)
        sections += _linear_plant_sections(out, figure, tests)
        sections += _runtime_sections(args, ssps, all_results, n_runs, sim_time)
        study_md, worst = _study_sections(args, out, ssps, tests, ctrl_params)
        sections += study_md
        from .experiments.health import run_verdict

        verdicts = {r["name"]: run_verdict(r["rows"]) for r in results}
        sections += [_view_section(out, [csv_dir / f"{r['name']}.csv" for r in results], worst, verdicts), ""]
    sections.append(trajectory_demo(out, 4.0))
    report = out / "report.md"
    total = time.perf_counter() - wall0
    report.write_text(("\n".join(sections) + "\n").replace(TOTAL, f"took {total:.1f} s of wall time"))
    master.cleanup()
    ssp.cleanup()
    protocol.forget_systems()  # their unpacked folders are gone: a later run in this process reloads
    print(f"report: {report} ({time.perf_counter() - wall0:.1f} s)")
    return 0


def _controller_parameters(args, chosen: list) -> dict:
    """{controller: the --set values, checked against its FMU}."""
    if not args.set:
        return {}
    from .study.commands import checked_sets

    return {c: checked_sets(args.set, c) for c in chosen}


def _check_duration(duration: float, tests: list) -> None:
    """A run must hold the fade-in, the settling and one whole period of its slowest test."""
    slowest = min(protocol.PAPER[d][1] for d in (protocol.DOFS if "all" in tests else tests))
    need = protocol.RAMP_TIME + protocol.SETTLE + 1.0 / slowest
    if duration < need - 1e-9:
        raise SystemExit(f"--duration {duration:g} s is too short: the analysis needs {protocol.RAMP_TIME:g} s fade-in "
                         f"+ {protocol.SETTLE:g} s settling + one whole period of {slowest:g} Hz = {need:g} s")


def _systems(chosen: list) -> tuple[dict, list]:
    """The SSP file of each controller that can run, and a line for each that waits."""
    ssps, waiting = {}, []
    for ctrl in chosen:
        try:
            ssps[ctrl] = protocol.ssp_file(ctrl) if user_controllers.get(ctrl) is not None else build_ssp(ctrl)
        except FileNotFoundError as e:
            if user_controllers.get(ctrl) is not None:  # the user asked for this one: no report without it
                raise SystemExit(f"stewart-cosim: {ctrl} cannot run: {e} (run `bash scripts/setup.sh`)") from None
            waiting.append(f"- {ctrl}: {e} (run `bash scripts/setup.sh`)")
    return ssps, waiting


def _loop_fmus(ssps: dict, out: pathlib.Path) -> None:
    """The whole loop as one FMU per controller, for tools that import a single FMU (a
    user's: under OUT/fmu/, nothing written into target/)."""
    from .system.loop_fmu import build_loop_fmu
    loops = [build_loop_fmu(ctrl) for ctrl in ssps if user_controllers.get(ctrl) is None]
    for ctrl in [c for c in ssps if user_controllers.get(c) is not None]:
        try:
            loops.append(user_controllers.loop_fmu(ctrl, out / "fmu"))
        except (RuntimeError, FileNotFoundError) as e:
            print(f"stewart-cosim: no one-FMU loop of {ctrl}: {e}", file=sys.stderr)
    if loops:
        print(f"one-FMU loops: {', '.join(os.path.relpath(p, ROOT) for p in loops)}")


def _settings_sections(args, waiting: list) -> list:
    """The report's lines on the parameters set and the controllers that wait."""
    sections = []
    if args.set:
        sections += ["Controller parameters set (`--set`): " + ", ".join(f"`{k} = {v!r}`" for k, v in
                     user_controllers.parse_sets(args.set).items()) + ".", ""]
    if waiting:
        sections += ["## Waiting", "",
                     "The closed loop needs `StewartPlatform.fmu` and each controller's FMU in `target/fmu/`; "
                     "these are not packaged yet, so their runs are skipped:", ""] + waiting + [""]
    return sections


def _systems_load(ssps: dict) -> bool:
    """Every SSP loads (fail early, with the SSP's own message)."""
    for ctrl in ssps:
        try:
            load_system(ssps[ctrl])
        except SSPError as e:
            print(f"stewart-cosim: {ctrl}: {e}", file=sys.stderr)
            return False
    return True


def _protocol_runs(args, ssps: dict, tests: list, ctrl_params: dict) -> tuple[list, list]:
    """The protocol's runs and the sweep's, each with the --set parameters of its controller."""
    runs = []
    for ctrl in ssps:
        runs += [protocol.single(ctrl, d, duration=args.duration) for d in tests if d != "all"]
        if "all" in tests:
            runs.append(protocol.all_six(ctrl, duration=args.duration))
    sweep_dofs = [d for d in tests if d != "all"] or list(protocol.DOFS)
    sweep_runs = [] if args.no_sweep else protocol.sweep(list(ssps), sweep_dofs, args.frequencies, args.sweep_scale)
    for r in runs + sweep_runs:
        if ctrl_params.get(r.controller):
            r.parameters = {"controller": dict(ctrl_params[r.controller])}
    return runs, sweep_runs


def _protocol_sections(args, out: pathlib.Path, figure, results: list, rows: list, sweep_rows: list) -> list:
    """The CSV files, figures and report sections of the protocol and the sweep."""
    tables.write_rows(out / "protocol.csv", rows)
    if sweep_rows:
        tables.write_rows(out / "sweep.csv", sweep_rows)
    figs = []
    if any(r["run"]["test"] != "all" for r in results):
        figs.append(tables.fig4(results, out, "single"))
    if any(r["run"]["test"] == "all" for r in results):
        figs.append(tables.fig4(results, out, "all"))
    if sweep_rows:
        figs.append(tables.bode(sweep_rows, out))
    sections = ["## The paper's protocol", "",
                "Master: `stewart_cosim.cosim.master` on fmpy's `FMU2Slave`, fixed 1 ms communication step, "
                "Gauss–Seidel order (Trajectory and plant outputs at t_k → controller inputs → controller "
                "`u(t_k)` → plant input → every component steps): no delay on the loop beyond the "
                "zero-order hold of `u`. A Jacobi master (fmpy's `simulate_ssp`, libcosim) adds one "
                "step (1 ms) of delay on the controller path.", "",
                f"Each run: {protocol.RAMP_TIME:g} s fade-in of the reference (`ramp_time`), {protocol.SETTLE:g} s "
                f"settling, then a DFT at the drive frequency over whole periods to the end of the run "
                f"(duration {args.duration:g} s).", "",
                tables.protocol_tables(rows)]
    maxima = tables.maxima(rows)
    if maxima:
        fig = figures.paper_vs_measured(maxima, tables.COLORS, out)
        checks = figures.gap_checks(rows, maxima)
        sections += [figure(fig, "The paper's maxima beside the measured ones: for each controller the largest "
                            "phase lag and fading over the single-DOF tests, linear (surge, sway, heave) and "
                            "angular (roll, pitch, yaw); solid: measured here, hatched: the paper's (which has no TFL)."),
                     "Each gap to the paper, its likely cause and, where a run can test the cause, that run:", "",
                     figures.gap_discussion(rows, maxima, checks), ""]
    for f in figs:
        if f.name.startswith("fig4"):
            what = "each DOF driven alone (panel: the run that drives it)" if f.stem.endswith("single") \
                else "all six DOFs driven at once (one run per controller)"
            sections += [figure(f, f"Reference (dashed) and each controller's response, {what}, over the last "
                                   "second of the run."), ""]
    if sweep_rows:
        sections += ["## Frequency response", "",
                     f"Each DOF alone at {', '.join(f'{f:g}' for f in args.frequencies)} Hz; amplitude = the "
                     f"paper's amplitude of that DOF × {args.sweep_scale:g} up to the paper's frequency, then "
                     "falling as 1/f (the peak velocity stays at most that of the paper's test). "
                     "Saturated points are marked in the plot and listed below.", "",
                     tables.sweep_summary(sweep_rows), "",
                     figure(out / "bode.png", "Amplitude ratio (top) and phase (bottom) of pose over reference of "
                            "each DOF driven alone, per controller. Dashed line: −3 dB; x: a valve saturated in "
                            "that run; open circle: no steady state (gain and phase not meaningful)."), "",
                     "### Motion-platform figures (from the healthy sweep points)", "",
                     tables.motion_table(sweep_rows), ""]
        tables.write_rows(out / "motion_figures.csv", tables.motion_figures(sweep_rows))
    return sections


def _linear_plant_sections(out: pathlib.Path, figure, tests: list) -> list:
    """The linearized plant at rest: its modes and its Bode beside the nonlinear plant's."""
    from .report.linear_plant import linear_section

    try:
        return [linear_section(out, figure, dofs=[d for d in tests if d in protocol.DOFS] or protocol.DOFS), ""]
    except FileNotFoundError as e:
        return ["## The linearized plant", "", f"Not computed: {e}.", ""]


def _runtime_sections(args, ssps: dict, all_results: list, n_runs: int, sim_time: float) -> list:
    """The runs' wall time, where one step's time goes, and the data files."""
    timing_md, _ = _timing_section(ssps)
    total_steps = sum(r["steps"] for r in all_results)
    where = f"Dask cluster at {args.scheduler}" if args.scheduler else f"{args.processes} worker processes"
    sections = ["## Runtime", "",
                f"{n_runs} runs, {total_steps} communication steps in {sim_time:.1f} s of wall time "
                f"({where}); the whole command (with figures, CSV, the study and the 3D view) "
                f"{TOTAL}.", ""]
    if timing_md:
        sections += ["Where one step's time goes (heave, 2 s, one process, medians of 3 runs):", "",
                     timing_md, ""]
    sections += ["Data: `protocol.csv` (the table), `sweep.csv`, `runs/<controller>_<test>.csv` "
                 "(every signal of every protocol run, 1 ms).", ""]
    return sections


def _study_sections(args, out: pathlib.Path, ssps: dict, tests: list, ctrl_params: dict) -> tuple[list, list]:
    """The small uncertainty study (none with --study-plants 0): its sections and the
    CSV files of its worst cases."""
    if args.study_plants <= 0:
        return [], []
    from .study.commands import study_section, worst_case_csvs
    from .study.uncertainty import VARIANTS

    variants = [v for v, (fmu, _) in VARIANTS.items() if fmu in ssps] + [c for c in ssps if user_controllers.get(c)]
    md, _ = study_section(out / "study", args.study_plants, variants=variants, tests=tests,
                          scheduler=args.scheduler, workers=args.processes, progress=not args.no_progress,
                          controller_params={v: p for v, p in ctrl_params.items() if v in variants})
    for a, b in (("](study_", "](study/study_"), ("`runs/", "`study/runs/"),
                 ("`study.parquet`", "`study/study.parquet`")):
        md = md.replace(a, b)
    return [md, ""], worst_case_csvs(out / "study")
