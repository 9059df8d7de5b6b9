"""The `study` and `tune` subcommands of ``stewart-cosim``."""

from __future__ import annotations

import argparse
import math
import os
import pathlib
import shutil
import sys
import time

from ..experiments import protocol
from ..system import controllers, user_controllers
from ..system.paths import OUT_DIR
from . import uncertainty

FIRST_SEED = 1000  # the study's plants: seeds 1000, 1001, … (tuning trains on 1, 2, …)


def _cluster_options(p):
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                   help="run on this existing Dask scheduler (default: a LocalCluster on this machine)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                   help="workers of the LocalCluster (default: cores)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--engine", choices=("master", "loop"), default="master",
                   help="run each case through the master on the SSP's three FMUs (default) or on the "
                        "controller's one-FMU loop StewartLoop_<CTRL>.fmu (the same results, bit for bit; "
                        "a LocalCluster: the workers read target/fmu/)")


def _study_args(argv):
    p = argparse.ArgumentParser(
        prog="stewart-cosim study",
        description="Uncertainty study: N plants drawn around nominal (seeded), every controller on the paper's "
                    "tests; results in OUT/runs/*.parquet as each run completes (a study started again resumes), "
                    "report in OUT/study.md. With --rerun: one case, here, its signals in OUT/rerun_*.csv.",
    )
    p.add_argument("--plants", type=int, default=50, help="plants drawn (default 50), besides the nominal one")
    p.add_argument("--first-seed", type=int, default=FIRST_SEED, help=f"seed of the first plant (default {FIRST_SEED})")
    p.add_argument("--variant", action="append", metavar="VARIANT",
                   help="controller variant (repeatable; default all: " + ", ".join(uncertainty.VARIANTS) +
                        ", and the --controller-fmu given)")
    p.add_argument("--test", action="append", choices=list(uncertainty.TESTS),
                   help="test (repeatable; default the six DOFs alone and 'all')")
    p.add_argument("--out", type=pathlib.Path, default=OUT_DIR / "study", help="folder (default out/study)")
    p.add_argument("--duration", type=float, default=protocol.PAPER_DURATION,
                   help=f"simulated time of each run in s (default {protocol.PAPER_DURATION:g})")
    p.add_argument("--fresh", action="store_true", help="discard the stored results first (default: resume)")
    p.add_argument("--rerun", type=int, metavar="SEED", help="rerun one case: plant SEED, --variant, --test")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="a controller parameter, checked against the FMU's declared range (repeatable; with "
                        "--rerun, or with one --variant)")
    user_controllers.add_options(p)
    _cluster_options(p)
    args = p.parse_args(argv)
    return _with_user_controllers(p, args)


def _with_user_controllers(p, args):
    """Register the user's controllers of the options; check --variant names."""
    args.user_controllers = user_controllers.apply_options(args)
    if args.variant:
        known = uncertainty.variants()
        for v in args.variant:
            if v not in known:
                p.error(f"--variant {v}: no such variant (known: {', '.join(known)}; your own: --controller-fmu PATH)")
    return args


def checked_sets(items, variant: str) -> dict:
    """--set NAME=VALUE items of `variant`'s controller, checked against its FMU: every
    problem at once, as a SystemExit."""
    from ..system import interface_check

    try:
        values = user_controllers.parse_sets(items)
    except user_controllers.ControllerError as e:
        raise SystemExit(f"stewart-cosim: {e}") from None
    if not values:
        return {}
    fmu, _ = uncertainty.variant(variant)
    user = user_controllers.get(fmu)
    path = uncertainty.fmu_file(fmu)
    if user is None and not path.is_file():  # not packaged yet: its checked-in description
        from ..system.paths import MODEL_DESCRIPTIONS

        path = MODEL_DESCRIPTIONS / f"{fmu}.xml"
    itf = user.interface if user is not None else interface_check.check(path)
    problems = user_controllers.parameter_problems(values, itf, f"{variant} ({uncertainty.fmu_file(fmu).name})")
    if problems:
        raise SystemExit("stewart-cosim: " + "\n".join(problems))
    return values


def record_case(seed: int, variant: str, test: str, csv: pathlib.Path, controller_params: dict | None = None,
                duration: float = protocol.PAPER_DURATION) -> pathlib.Path:
    """Run one case here and write every recorded signal (1 ms) to `csv`, the form the
    protocol's runs/*.csv have, so the report's tools and the 3D view read it."""
    run = uncertainty.case_run(seed, variant, test, controller_params, duration=duration)
    run.keep = True
    csv.parent.mkdir(parents=True, exist_ok=True)
    return protocol.write_table(protocol.run_one(run, table=True)["table"], csv)


def worst_case_csvs(study_dir: pathlib.Path) -> list[pathlib.Path]:
    """Per controller variant, the steady case of the drawn plants with the largest lag
    in `study_dir`/study.parquet, recorded again into `study_dir`/worst/ (a case the
    study found unsteady has no lag to rank it, and its run may not finish). The file
    names read as the view's labels: `AFLC_TD_worst-heave-seed1003` → "AFLC_TD · worst-…"."""
    import pyarrow.parquet as pq

    rows = [r for r in pq.read_table(study_dir / "study.parquet").to_pylist()
            if r["seed"] != uncertainty.NOMINAL_SEED and r["steady"] and not math.isnan(r["lag_deg"])]
    worst: dict = {}
    for r in rows:
        if r["variant"] not in worst or r["lag_deg"] > worst[r["variant"]]["lag_deg"]:
            worst[r["variant"]] = r
    return [record_case(r["seed"], v, r["test"], study_dir / "worst" / f"{v}_worst-{r['test']}-seed{r['seed']}.csv")
            for v, r in sorted(worst.items())]


def rerun(args) -> int:
    if not args.variant or not args.test or len(args.variant) != 1 or len(args.test) != 1:
        raise SystemExit("--rerun needs exactly one --variant and one --test")
    from ..cosim.master import Master  # noqa: F401 (fail early if fmpy is missing)
    from ..system.ssp_writer import build_ssp

    variant, test = args.variant[0], args.test[0]
    ctrl = checked_sets(args.set, variant)
    fmu, _ = uncertainty.variant(variant)
    if user_controllers.get(fmu) is None:
        build_ssp(fmu)
    csv = record_case(args.rerun, variant, test, args.out / f"rerun_{variant}_{test}_{args.rerun}.csv", ctrl,
                      duration=args.duration)
    rows = uncertainty.run_case(args.rerun, variant, test, ctrl or None, args.duration, uncertainty.nominal(), None, None,
                      uncertainty.variant(variant))
    plant, drawn = uncertainty.draw(args.rerun)
    print(f"plant {args.rerun}: " + ", ".join(f"{k} = {v:.6g}" for k, v in plant.items()) if plant else
          "nominal plant")
    for r in rows:
        print(f"{variant} {test} {r['dof']}: lag {r['lag_deg']:.2f} deg, gain {r['gain_db']:+.3f} dB, "
              f"RMS error {r['err_rms']:.3g}, peak {r['err_peak']:.3g}, saturated {r['saturation_s']:.3f} s, "
              f"steady {r['steady']}{' (' + r['error'] + ')' if r['error'] else ''}")
    print(f"signals: {csv}")
    return 0


def study_section(out: pathlib.Path, plants: int, first_seed: int = FIRST_SEED, variants=None, tests=None,
                  scheduler=None, workers=None, progress=True, heading="##", fresh=False,
                  duration=protocol.PAPER_DURATION, controller_params=None, engine="master") -> tuple[str, dict]:
    """Run (or resume) the study in `out` and return its markdown section."""
    from . import report

    if fresh and (out / "runs").is_dir():
        shutil.rmtree(out / "runs")
    seeds = [uncertainty.NOMINAL_SEED] + list(range(first_seed, first_seed + plants))
    variants = variants or list(uncertainty.variants())
    tests = tests or list(uncertainty.TESTS)
    t0 = time.perf_counter()
    summary = uncertainty.run_study(out, seeds, variants, tests, scheduler=scheduler, workers=workers, progress=progress,
                          duration=duration, controller_params=controller_params, engine=engine)
    store = uncertainty.Store(out)
    key = uncertainty.keys(variants, duration, controller_params)
    wanted = {(v, t, s, key[v]) for s, v, t in uncertainty.cases(seeds, variants, tests)}
    rows = [r for r in store.rows() if (r["variant"], r["test"], r["seed"], r.get("key", "")) in wanted]
    import pyarrow as pa
    import pyarrow.parquet as pq

    pq.write_table(pa.Table.from_pylist(rows), out / "study.parquet")
    md = report.section(rows, out, heading)
    where = f"the Dask cluster at {scheduler}" if scheduler else f"a LocalCluster of {workers or os.cpu_count()} workers"
    md += (f"\nThis study: {summary['ran']} runs now, {summary['skipped']} resumed from the store, on {where}, "
           f"{time.perf_counter() - t0:.0f} s. Table: `study.parquet`.\n")
    return md, summary


def main_study(argv) -> int:
    args = _study_args(argv)
    if args.rerun is not None:
        return rerun(args)
    params = {}
    if args.set:
        if not args.variant or len(args.variant) != 1:
            raise SystemExit("stewart-cosim study: --set needs exactly one --variant (the controller it sets)")
        params = {args.variant[0]: checked_sets(args.set, args.variant[0])}
    args.out.mkdir(parents=True, exist_ok=True)
    # Given controller FMUs, the study runs them (the project's too when named with --variant).
    variants = args.variant or args.user_controllers or None
    md, summary = study_section(args.out, args.plants, args.first_seed, variants, args.test, args.scheduler,
                                args.workers, not args.no_progress, heading="#", fresh=args.fresh,
                                duration=args.duration, controller_params=params, engine=args.engine)
    cmd = " ".join(["stewart-cosim study"] + list(argv))
    (args.out / "study.md").write_text(f"Generated by `{cmd}`.\n\n" + md)
    print(f"study: {args.out / 'study.md'} ({summary['ran']} runs, {summary['skipped']} already stored)")
    return 0


# ------------------------------------------------------------------------- tuning


def _tune_args(argv):
    from . import tuning

    p = argparse.ArgumentParser(
        prog="stewart-cosim tune",
        description="Robust tuning: for each controller, scipy's bounded Nelder-Mead over its gains minimizing the "
                    "worst lag over a training sample of plants (seeds 1…N and the nominal plant, the six "
                    f"single-DOF tests) with |gain| <= {tuning.GAIN_LIMIT} dB and stability as penalties; the gains found "
                    "and the defaults are then checked on held-out plants (the study's seeds) and the nominal plant. "
                    "Writes OUT/tune.md and OUT/tune.json.",
    )
    p.add_argument("--variant", action="append", metavar="VARIANT",
                   help="controller variant (repeatable; default: the project's "
                        f"{', '.join(controllers.names(strict=False))}, or the --controller-fmu given)")
    p.add_argument("--gain", action="append", default=[], metavar="NAME=LO:HI[:log]",
                   help="a gain to search and its range (repeatable; default: the FMU's tunable Real parameters "
                        "with a finite declared min and max, log scale where the range spans a decade or more)")
    p.add_argument("--train", type=int, default=6, help="training plants besides the nominal one (default 6)")
    p.add_argument("--evaluations", type=int, default=40, help="objective evaluations per controller (default 40)")
    p.add_argument("--holdout", type=int, default=20,
                   help=f"held-out plants: seeds {FIRST_SEED}… (default 20)")
    p.add_argument("--duration", type=float, default=protocol.PAPER_DURATION,
                   help=f"simulated time of each training run in s (default {protocol.PAPER_DURATION:g})")
    p.add_argument("--out", type=pathlib.Path, default=OUT_DIR / "tune", help="folder (default out/tune)")
    user_controllers.add_options(p)
    _cluster_options(p)
    args = p.parse_args(argv)
    return _with_user_controllers(p, args)


def main_tune(argv) -> int:
    from ..system.ssp_writer import build_ssp
    from . import cluster, tuning

    args = _tune_args(argv)
    import importlib.util

    if importlib.util.find_spec("scipy") is None:  # an optional extra of the package
        raise SystemExit("stewart-cosim tune needs scipy: pip install 'stewart-cosim[tune]' "
                         "(bash scripts/setup.sh installs it)")
    args.out.mkdir(parents=True, exist_ok=True)
    variants = args.variant or args.user_controllers or list(controllers.names())
    if args.gain and len(variants) != 1:
        raise SystemExit("stewart-cosim tune: --gain goes with one controller (one --variant)")
    for v in variants:
        try:
            tuning.space_for(v, args.gain)
        except tuning.SpaceError as e:
            raise SystemExit(f"stewart-cosim tune: {e}") from None
        fmu, _ = uncertainty.variant(v)
        if user_controllers.get(fmu) is None:
            build_ssp(fmu)
    held = list(range(FIRST_SEED, FIRST_SEED + args.holdout))
    results = {}
    t0 = time.perf_counter()
    with cluster.connect(args.scheduler, args.workers) as client:
        for v in variants:
            print(f"tune {v}: {args.evaluations} evaluations on {args.train} + nominal plants", flush=True)
            r = tuning.tune(client, v, args.train, args.evaluations, progress=not args.no_progress,
                       log=lambda s: print(s, flush=True), duration=args.duration, engine=args.engine)
            r["check_default"] = tuning.check(client, v, r["default"], held, engine=args.engine)
            r["check_best"] = tuning.check(client, v, r["best"], held, engine=args.engine)
            results[v] = r
            tuning.save(args.out / "tune.json", results)
    md = tune_section(results, held, time.perf_counter() - t0)
    cmd = " ".join(["stewart-cosim tune"] + list(argv))
    (args.out / "tune.md").write_text(f"Generated by `{cmd}`.\n\n" + md)
    print(md)
    return 0


def peak_cell(check: dict) -> str:
    top = check.get("sweep_peak")
    if top is None:
        return "–"
    return (f"{top['gain_db']:+.2f} dB ({top['dof']}, {top['frequency']:g} Hz), "
            f"{check['sweep_steady']}/{check['sweep_runs']}")


def tune_section(results: dict, held, wall: float) -> str:
    from . import tuning

    lines = ["# Robust tuning", "",
             f"Objective over the training plants (nominal + seeds {tuning.TRAIN_SEED}…) on the six single-DOF tests: "
             f"J = worst lag + {tuning.GAIN_PENALTY:g}°/dB × (worst |gain| − {tuning.GAIN_LIMIT} dB)⁺ + "
             f"{tuning.UNSTABLE_PENALTY:g}° × (cases not steady) + {tuning.PEAK_PENALTY:g}°/dB × (peak − {tuning.PEAK_LIMIT:g} dB)⁺, "
             f"the peak being the largest gain of the nominal and the softest training plant (least bulk modulus) at {', '.join(f'{f:g}' for f in tuning.PEAK_FREQUENCIES)} Hz "
             "(every DOF); scipy.optimize.minimize(method='Nelder-Mead', bounds) "
             "in normalized gains, started at the defaults. Checked on the held-out plants "
             f"(seeds {held[0]}…{held[-1]}, all seven tests), on the nominal plant, and on its whole frequency sweep "
             "(largest gain over 0.5–10 Hz, every DOF).", "",
             "| controller | gains | training: worst lag / \\|gain\\| / not steady | held-out: steady | held-out, "
             "six tests: worst lag / \\|gain\\| | held-out, all six: worst lag / \\|gain\\| | nominal, six tests | "
             "nominal, all six | nominal sweep: peak gain, steady |",
             "|---|---|---|---|---|---|---|---|---|"]
    for v, r in results.items():
        for which in ("default", "best"):
            sc = r[f"{which}_score"]
            ch = r[f"check_{which}"]
            cell = lambda x: ("–" if x is None else "– (none steady)" if not math.isfinite(x["lag"])  # noqa: E731
                              else f"{x['lag']:.2f}° / {x['gain']:.2f} dB")
            h = ch["held_out"]
            lines.append(f"| {v} ({'defaults' if which == 'default' else 'tuned'}) | {tuning.fmt(r[which])} | "
                         f"{sc['lag']:.2f}° / {sc['gain']:.2f} dB / {sc['unsteady']} | "
                         f"{h['cases'] - h['unsteady']}/{h['cases']} | {cell(ch.get('held_out_single'))} | "
                         f"{cell(ch.get('held_out_all'))} | {cell(ch['nominal_single'])} | "
                         f"{cell(ch.get('nominal_all'))} | {peak_cell(ch)} |")
    lines += ["", f"{sum(r['evaluations'] for r in results.values())} evaluations, {wall:.0f} s.", ""]
    return "\n".join(lines)


def dispatch(argv) -> int | None:
    """Run a subcommand of `argv` if it names one, else None."""
    if argv[:1] == ["study"]:
        return main_study(argv[1:])
    if argv[:1] == ["tune"]:
        return main_tune(argv[1:])
    return None


if __name__ == "__main__":
    sys.exit(main_study(sys.argv[1:]))
