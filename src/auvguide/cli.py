"""The ``auvguide`` command line.

Exit codes: 0 success (every waypoint hit), 1 a waypoint missed or the run stopped
early, 2 bad input (one line naming the file, the field and the problem; nothing is
created), 3 the results could not be written (a full disk, a read-only folder: one line,
no partial file left), 130 interrupted (Ctrl-C or SIGTERM).
"""

import os
import sys
from pathlib import Path
from typing import Optional

import numpy as np
import typer
from rich.console import Console, Group
from rich.markup import escape
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Column, Table
from rich.text import Text
from typer.core import TyperGroup

from .errors import InputError

BAD_INPUT, WRITE_FAILED, INTERRUPTED = 2, 3, 130


class OneLineErrors(TyperGroup):
    """Command-line mistakes (an unknown option, a value of the wrong type) in one line, exit 2,
    like every other bad input; Ctrl-C anywhere exits 130."""

    def main(self, args=None, prog_name=None, complete_var=None, standalone_mode=True, **extra):
        from .signals import interrupts

        seen = []
        try:
            with interrupts() as seen:  # SIGTERM stops like Ctrl-C (typer turns either into 130)
                code = super().main(args, prog_name, complete_var, standalone_mode=False, **extra)
        except typer.TyperException as e:  # click's usage errors, as typer ships them
            if type(e).__name__ == "NoArgsIsHelpError":  # `auvguide` alone: the help, as before
                out.print(e.ctx.get_help(), highlight=False)
                code = 0
            else:
                err.print(
                    f"[bold red]error:[/] {escape(' '.join(e.format_message().split()))}{_try_help(e)}",
                    highlight=False,
                    soft_wrap=True,
                )
                code = getattr(e, "exit_code", BAD_INPUT)
        except (typer.Abort, KeyboardInterrupt):
            seen, code = [True], INTERRUPTED
        if code == INTERRUPTED and seen:  # not reported by the command itself
            err.print("[bold red]interrupted[/]; nothing more was written", highlight=False)
        if not standalone_mode:
            return code
        if code == INTERRUPTED:
            # The command is over: what it stored is committed and closed and its cluster is
            # down. A further Ctrl-C cannot cut the exit short, and the interpreter's teardown
            # (seconds of Dask's and numba's exit handlers, which have nothing left to do) is
            # skipped, so the prompt returns as soon as the closing line is printed.
            import os
            import signal

            for sig in (signal.SIGINT, signal.SIGTERM):
                signal.signal(sig, signal.SIG_IGN)
            sys.stdout.flush()
            sys.stderr.flush()
            os._exit(code)
        sys.exit(code or 0)


def _try_help(e):
    """The usage error's pointer to the help of the command it came from ("" without one)."""
    ctx = getattr(e, "ctx", None)
    if ctx is None:
        return ""
    return f"; try '{ctx.command_path} --help'"


app = typer.Typer(
    cls=OneLineErrors,
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    context_settings={"help_option_names": ["-h", "--help"]},
    help="Nonlinear PD guidance of AUVs through 3-D waypoints (Chen & Lu), on a 6-DOF simulator.",
)


def _console(stderr=False):
    """A console as wide as the terminal, or, writing to a pipe or a file (and no COLUMNS set),
    as wide as its lines: ``auvguide missions | cat`` is not wrapped at 80 columns."""
    console = Console(stderr=stderr)
    if not console.is_terminal and "COLUMNS" not in os.environ:
        console.width = PIPE_WIDTH
    return console


PIPE_WIDTH = 1000
out = _console()
err = _console(stderr=True)


def _show_version(value: bool):
    if value:
        from ._version import __version__

        out.print(f"auvguide {__version__}", highlight=False)
        raise typer.Exit()


@app.callback()
def _main(
    version: bool = typer.Option(
        False, "--version", callback=_show_version, is_eager=True, help="Show the version and exit."
    ),
):
    """Nonlinear PD guidance of AUVs through 3-D waypoints (Chen & Lu), on a 6-DOF simulator."""


def fail_input(error):
    """Report a user error in one line and exit 2."""
    err.print(f"[bold red]error:[/] {escape(str(error))}", highlight=False, soft_wrap=True)
    raise typer.Exit(BAD_INPUT)


def fail_write(error, folder):
    """Report results that could not be written (OSError) in one line and exit 3."""
    from .io import write_problem

    err.print(
        f"[bold red]error:[/] {escape(write_problem(error))}; nothing half-written is left in {escape(str(folder))}",
        highlight=False,
        soft_wrap=True,
    )
    raise typer.Exit(WRITE_FAILED)


class VehiclesGroup(TyperGroup):
    """`auvguide vehicles [NAME]` lists the vehicles or shows one; `import` and `export` convert."""

    def parse_args(self, ctx, args):
        if args and args[0] not in self.commands and not args[0].startswith("-"):
            args = ["show", *args]
        return super().parse_args(ctx, args)


vehicles_app = typer.Typer(
    cls=VehiclesGroup,
    invoke_without_command=True,
    add_completion=False,
    subcommand_metavar="[NAME | import FILE | export NAME --sdf]",
)
app.add_typer(vehicles_app, name="vehicles")


@vehicles_app.callback()
def vehicles(ctx: typer.Context):
    """List the built-in vehicles (`vehicles NAME`: show one with its units and sources; `vehicles import`,
    `vehicles export`: UUV Simulator and gz-sim files, docs/interop.md)."""
    if ctx.invoked_subcommand is None:
        vehicles_show(None)


@vehicles_app.command("import")
def vehicles_import(
    file: Path = typer.Argument(..., help="A UUV Simulator xacro (fossen model) or a gz-sim SDF file."),
    out_file: Optional[Path] = typer.Option(None, "--out", help="The vehicle file to write (default: NAME.yaml here)."),
):
    """Convert a UUV Simulator or gz-sim vehicle into an auvguide vehicle file, each value with its source."""
    from .interop.vehicles_io import import_vehicle

    try:
        path, warnings = import_vehicle(file, out_file)
    except InputError as e:
        fail_input(e)
    for line in warnings:
        err.print(f"[yellow]warning[/]: {escape(line)}", highlight=False, soft_wrap=True)
    out.print(f"vehicle: {escape(str(path))} (see it with: auvguide vehicles {escape(str(path))})")


@vehicles_app.command("export")
def vehicles_export(
    name: str = typer.Argument(..., help="A built-in vehicle name or a vehicle file."),
    sdf: bool = typer.Option(False, "--sdf", help="Write the gz-sim SDF model (Hydrodynamics and Thruster systems)."),
    out_file: Optional[Path] = typer.Option(None, "--out", help="The file to write (default: NAME.sdf here)."),
):
    """Write a vehicle in gz-sim's form (docs/interop.md)."""
    from .interop.vehicles_io import export_vehicle

    try:
        if not sdf:
            raise InputError("vehicles export", "", "say which format: --sdf")
        out.print(f"sdf: {escape(str(export_vehicle(name, out_file)))}")
    except InputError as e:
        fail_input(e)


@vehicles_app.command("show", hidden=True)
def vehicles_show(name: Optional[str] = typer.Argument(None, help="A built-in vehicle name or a vehicle file.")):
    """List the built-in vehicles, or show one with its units and sources."""
    from .vehicles import builtin_vehicles, load_vehicle

    try:
        if name is None:
            table = Table("vehicle", "description", box=None)
            for n in builtin_vehicles():
                table.add_row(Text(n), Text(_first_sentence(load_vehicle(n).description)))
            out.print(table)
            return
        v = load_vehicle(name)
    except InputError as e:
        fail_input(e)
    out.print(f"[bold]{escape(v.name)}[/]  ({escape(v.path)})\n{escape(v.description)}\n")
    shown = v.describe()
    table = Table("parameter", "value", "unit", "source", box=None, show_lines=False)
    for pname, p in shown["parameters"].items():
        value = np.array2string(np.asarray(p.value, dtype=float), precision=4, suppress_small=True, max_line_width=60)
        table.add_row(Text(pname), Text(value), Text(p.unit), _source(p))
    for note in shown["notes"]:
        out.print(escape(note))
    out.print(table)
    if shown["thrusters"] is not None:
        out.print(thruster_table(shown["thrusters"]))


def _source(p):
    return ("[yellow]ASSUMPTION[/] " if p.assumption and "ASSUMPTION" not in p.source else "") + escape(p.source)


def _vector(v):
    return " ".join(f"{x:.3g}" for x in np.where(np.abs(v) < 1e-12, 0.0, v))


def thruster_table(thrusters):
    """Position and direction (body FRD, as the simulation uses them), limits and lag; the
    sources below the table: each thruster's position source, then one line per other column."""
    table = Table(
        "thruster",
        Column("position (m)", no_wrap=True),
        Column("direction", no_wrap=True),
        "fwd (N)",
        "rev (N)",
        "lag (s)",
        title="thrusters (body frame FRD; fwd, rev: the forward and reverse thrust limits)",
        box=None,
    )
    for i in range(len(thrusters.entries)):
        table.add_row(
            Text(thrusters.names[i]),
            _vector(thrusters.positions[i]),
            _vector(thrusters.directions[i]),
            f"{thrusters.forward[i]:g}",
            f"{thrusters.reverse[i]:g}",
            f"{thrusters.time_constants[i]:g}",
        )
    lines = [
        f"position of {escape(thrusters.names[i])}: {_source(e.position)}" for i, e in enumerate(thrusters.entries)
    ]
    for field in ("direction", "orientation", "forward_limit", "reverse_limit", "time_constant"):
        params = [getattr(e, field) for e in thrusters.entries if getattr(e, field) is not None]
        if params:
            sources = dict.fromkeys(_source(p) for p in params)
            more = f" ({len(sources)} sources; the first shown)" if len(sources) > 1 else ""
            lines.append(f"{field}{more}: {next(iter(sources))}")
    return Group(table, *lines)


@app.command()
def missions():
    """List the built-in missions."""
    from .missions import builtin_missions, load_mission

    names = builtin_missions()
    table = Table(
        Column("mission", no_wrap=True, min_width=max(map(len, names), default=7)),
        "waypoints",
        "reference",
        "current",
        "description",
        box=None,
    )
    for n in names:
        m = load_mission(n)
        table.add_row(
            Text(n),
            str(len(m.waypoints)),
            m.spec.reference.mode,
            m.spec.current.model,
            Text(_first_sentence(m.spec.description)),
        )
    out.print(table)


@app.command()
def stages():
    """List every stage's implementations (the registries), with what chooses them."""
    from .missions.schema import REGISTRIES
    from .vehicles import VEHICLE_KINDS

    table = Table("stage", "chosen by", "name", "summary", box=None)
    for selector, registry in REGISTRIES.items():
        for entry in registry:
            table.add_row(registry.stage, selector, escape(entry.name), escape(entry.summary))
    for kind in VEHICLE_KINDS.values():
        table.add_row("vehicle kind", "vehicle file's model", escape(kind.name), escape(kind.summary))
    out.print(table)


TAU_NAMES = ("X", "Y", "Z", "K", "M", "N")
AXIS_NAMES = ("x", "y", "z", "phi", "theta", "psi")


def _first_sentence(text):
    """The first sentence of a description, for the listings (the full text: `auvguide vehicles NAME`)."""
    text = " ".join(str(text).split())
    end = text.find(". ")
    return text if end < 0 else text[: end + 1]


def _progress_bar():
    return Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        TextColumn("{task.fields[sim_time]:>8.1f} s simulated, {task.fields[hits]} hit"),
        TimeElapsedColumn(),
        console=err,
        transient=True,
    )


def run_table(result):
    """The end-of-run table: waypoint, position, hit time, closest distance, hit or missed."""
    table = Table(
        "#",
        "north (m)",
        "east (m)",
        "down (m)",
        "hit time (s)",
        "closest (m)",
        "",
        title=Text(f"{result.mission} on {result.vehicle}; current: {result.current_model}"),
    )
    for i, wp in enumerate(result.waypoints):
        hit = bool(result.hit[i])
        table.add_row(
            str(i + 1),
            f"{wp[0]:.2f}",
            f"{wp[1]:.2f}",
            f"{wp[2]:.2f}",
            f"{result.hit_time[i]:.2f}" if hit else "-",
            _distance(result.closest[i]),
            "[green]hit[/]" if hit else "[red]missed[/]",
        )
    return table


def _distance(d):
    """A distance in m to 6 decimals, truncated (never rounded up), so a hit never reads as the radius."""
    return f"{np.floor(d * 1e6) / 1e6:.6f}" if np.isfinite(d) else "-"


def failure_line(result):
    """Why a run did not finish: where it stopped, the waypoint it is stuck on, and the saturations
    that explain it (the body force at its limit, an integral at its limit)."""
    missed = ", ".join(map(str, result.missed())) or "none"
    line = f"[bold red]{escape(result.message)}[/] at t = {result.final_time:.2f} s; missed waypoints: {missed}"
    k = result.stuck_on
    if k is not None:
        line += f"; stuck on waypoint {k}, closest {_distance(result.closest[k - 1])} m"
    causes = [f"{name} {100 * f:.0f} %" for name, f in zip(TAU_NAMES, result.saturated_fraction) if f > 0.01]
    if causes:
        line += "; body force at its limit: " + ", ".join(causes)
    causes = [f"{name} {100 * f:.0f} %" for name, f in zip(AXIS_NAMES, result.integral_saturated_fraction) if f > 0.01]
    if causes:
        line += "; error integral at gains.integral_limit: " + ", ".join(causes) + " of the steps"
    diagnosis = result.diagnosis()
    if diagnosis:
        line += f"\n{escape(diagnosis)}"
    return line


@app.command()
def run(
    mission: Optional[str] = typer.Argument(
        None, help="A built-in mission (see `auvguide missions`) or a mission file."
    ),
    out_dir: Optional[str] = typer.Option(None, "--out", help="Run folder (default: results/<mission>)."),
    figures: bool = typer.Option(True, help="Write the figures."),
    formats: str = typer.Option("png", "--formats", help="Figure formats, comma-separated: png, pdf, svg."),
    dpi: float = typer.Option(120.0, "--dpi", min=10.0, max=1200.0, help="Resolution of the PNG figures."),
    titles: bool = typer.Option(True, "--titles/--no-titles", help="Title lines above the figures' panels."),
    from_campaign: Optional[tuple[Path, int]] = typer.Option(
        None,
        "--from-campaign",
        metavar="DB RUN_ID",
        help="Re-run one run of a campaign database alone, with its time series (default folder: DB's folder/run-ID).",
    ),
    mcap: bool = typer.Option(False, "--mcap", help="Also write run.mcap (Foxglove; docs/interop.md)."),
):
    """Run a mission; write the time series, summary.json, figures and report.html into the run folder."""
    from .io import check_folder
    from .missions import load_mission
    from .sim import simulate

    campaign_row = None
    try:
        if (mission is None) == (from_campaign is None):
            raise InputError(
                "run", "", "give a mission, or --from-campaign DB RUN_ID (not both); try 'auvguide run --help'"
            )
        if from_campaign is not None:
            from .commands.campaign import mission_from_campaign

            m, campaign_row, default_folder = mission_from_campaign(*from_campaign)
        else:
            m = load_mission(mission)
            default_folder = Path("results") / m.name
        folder = check_folder(out_dir if out_dir is not None else default_folder)  # before the run
        from .plots.style import check_formats

        try:
            formats = check_formats(formats)
        except ValueError as e:
            raise InputError("--formats", "", str(e)) from None
        if mcap:
            from .interop.mcap_export import require_libraries

            require_libraries()
    except InputError as e:
        fail_input(e)
    from .missions.duration import expected_steps
    from .signals import interrupts

    with _progress_bar() as bar:  # Ctrl-C here ends the command (130) with nothing written
        task = bar.add_task(m.name, total=expected_steps(m), sim_time=0.0, hits=0)

        def progress(done, total, hits):  # total: the expected completion (missions/duration.py)
            bar.update(
                task,
                completed=done,
                total=total,
                sim_time=done * m.loop.dt,
                hits=f"{hits}/{len(m.waypoints)}",
                description=m.name if done else f"{m.name} (compiling)",
            )

        def notice(line):
            err.print(escape(line), highlight=False, soft_wrap=True)
            bar.update(task, description=f"{m.name} (compiling)")

        result = simulate(m, progress=progress, notice=notice)
    from .report import write_report

    written = []
    # the results are written whole: Ctrl-C / SIGTERM meanwhile is held, then ends the command
    with interrupts("hold", deliver=False) as held:
        try:
            result.save(folder)
            write_report(result, folder)
            if figures:
                from .plots import save_figures

                written = save_figures(result, folder, formats=formats, dpi=dpi, titles=titles)
            if mcap:
                result.to_mcap(folder)
        except OSError as e:
            fail_write(e, folder)
    if held:
        err.print(
            f"[bold red]interrupted[/] after the results were written to {escape(str(folder))}/",
            highlight=False,
            soft_wrap=True,
        )
        raise typer.Exit(INTERRUPTED)
    out.print(run_table(result))
    out.print(
        f"results: {escape(str(folder))}/ (timeseries.csv, summary.json, report.html, {len(written)} figures); "
        f"{result.steps} steps in {result.wall_time_s:.2f} s"
    )
    if campaign_row is not None:
        from .commands.campaign import differences

        diff = differences(result, campaign_row)
        (err if diff else out).print(
            f"campaign run {campaign_row['run_id']}: "
            + (
                f"[bold red]differs from the stored row in {', '.join(diff)}[/]"
                if diff
                else "reproduces the stored row exactly"
            ),
            highlight=False,
            soft_wrap=True,
        )
    if not result.ok:
        err.print(failure_line(result), highlight=False, soft_wrap=True)
        raise typer.Exit(1)


@app.command()
def export(
    results_dir: Path = typer.Argument(..., help="A run folder (what `auvguide run` wrote)."),
    mcap: bool = typer.Option(False, "--mcap", help="Write the run as MCAP (RESULTS_DIR/run.mcap)."),
    profile: str = typer.Option(
        "foxglove", "--profile", help="foxglove (NED/FRD, Foxglove schemas) or ros2 (ENU/FLU)."
    ),
    out_file: Optional[Path] = typer.Option(None, "--out", help="The .mcap file (default: in RESULTS_DIR)."),
):
    """Write a run folder in the field's formats (docs/interop.md)."""
    from .interop.mcap_export import export_folder

    try:
        if not mcap:
            raise InputError("export", "", "say which format: --mcap")
        out.print(f"mcap ({profile}): {escape(str(export_folder(results_dir, profile, out_file)))}")
    except InputError as e:
        fail_input(e)
    except OSError as e:
        fail_write(e, results_dir)


@app.command()
def animate(
    results_dir: Path = typer.Argument(..., help="A run folder (what `auvguide run` wrote)."),
    out_file: Optional[Path] = typer.Option(
        None, "--out", help="The animation, .gif or .mp4 (default: RESULTS_DIR/animation.gif)."
    ),
    speed: Optional[float] = typer.Option(
        None, "--speed", help="Simulated seconds per second of animation (default: the run in about 15 s)."
    ),
    fps: int = typer.Option(15, "--fps", min=1, max=60, help="Frames per second."),
    follow: bool = typer.Option(False, "--follow", help="The camera follows the vehicle (default: the whole scene)."),
):
    """Animate a run: the vehicle with its attitude moving along its path, waypoints, trail, time."""
    from .animate import SUFFIXES, frame_count, planned_frames
    from .animate import animate as make_animation
    from .io import check_file
    from .results import load_result

    target = out_file if out_file is not None else Path(results_dir) / "animation.gif"
    try:
        if speed is not None and not (np.isfinite(speed) and speed > 0):
            raise InputError("--speed", "", f"must be positive and finite, got {speed}")
        if out_file is not None:
            check_file(out_file, "--out", SUFFIXES, "animation")  # before the run folder is read and anything drawn
        result = load_result(results_dir)
        check_file(target, "--out", SUFFIXES, "animation")
        t = result.t[np.isfinite(result.t)]
        if speed is not None and t.size:
            frame_count(float(t[0]), float(t[-1]), speed, fps)  # too many frames: refused before drawing
        with Progress(
            TextColumn("[bold]rendering"),
            BarColumn(),
            TextColumn("{task.completed}/{task.total} frames"),
            TimeElapsedColumn(),
            console=err,
            transient=True,
        ) as bar:
            task = bar.add_task("frames", total=planned_frames(result, speed, fps))

            def progress(done, total):
                bar.update(task, completed=done, total=total)

            info = make_animation(result, target, speed=speed, fps=fps, progress=progress, follow=follow)
    except InputError as e:
        fail_input(e)
    except OSError as e:
        fail_write(e, target.parent)
    out.print(
        f"animation: {escape(str(info.path))} ({info.frames} frames, {info.duration_s:.1f} s at {fps} fps, "
        f"{info.speed:.3g}x real time)"
    )


SCHEDULER = typer.Option(
    None,
    "--scheduler",
    metavar="ADDRESS",
    help="An existing Dask scheduler, tcp://HOST:PORT (default: a local cluster).",
)
WORKERS = typer.Option(None, "--workers", min=1, help="Local cluster worker processes (default: all cores).")
"""The cluster options of campaign, compare, tune and bench (checked by campaign.runner.check_cluster)."""


@app.command()
def campaign(
    spec: str = typer.Argument(..., help="A built-in campaign (case1-robustness) or a campaign file."),
    out_dir: Optional[str] = typer.Option(None, "--out", help="Output folder (default: results/<campaign>)."),
    runs: Optional[int] = typer.Option(None, "--runs", min=1, help="Number of runs (default: the file's)."),
    scheduler: Optional[str] = SCHEDULER,
    workers: Optional[int] = WORKERS,
    resume: bool = typer.Option(
        False, "--resume", help="Continue the campaign in --out: compute only the missing runs."
    ),
    figures: bool = typer.Option(True, help="Write the report figures and report.html."),
):
    """Monte Carlo campaign on Dask: runs in SQLite (resumable), report and figures."""
    from .commands.campaign import campaign_main

    try:
        code = campaign_main(spec, out_dir, runs, scheduler, workers, resume, figures, out=out, err=err)
    except InputError as e:
        fail_input(e)
    if code:
        raise typer.Exit(code)


@app.command()
def compare(
    spec: str = typer.Argument(..., help="A built-in comparison (baselines) or a comparison file."),
    out_dir: Optional[str] = typer.Option(None, "--out", help="Output folder (default: results/<comparison>)."),
    scheduler: Optional[str] = SCHEDULER,
    workers: Optional[int] = WORKERS,
    resume: bool = typer.Option(
        False, "--resume", help="Continue the comparison in --out: compute only the missing runs."
    ),
    seeds: Optional[int] = typer.Option(None, "--seeds", min=1, help="Current seeds per cell (default: the file's)."),
    figures: bool = typer.Option(True, help="Write the figures (the seed-0 runs re-run with their time series)."),
):
    """Controllers side by side: entries x missions x model errors x current seeds, on Dask."""
    from .commands.compare import compare_main

    try:
        code = compare_main(spec, out_dir, scheduler, workers, resume, figures, seeds, out=out, err=err)
    except InputError as e:
        fail_input(e)
    if code:
        raise typer.Exit(code)


@app.command()
def tune(
    path: str = typer.Argument(..., help="A tuning file (docs/benchmark.md)."),
    out_dir: Optional[str] = typer.Option(None, "--out", help="Output folder (default: results/<tuning>)."),
    scheduler: Optional[str] = SCHEDULER,
    workers: Optional[int] = WORKERS,
    resume: bool = typer.Option(False, "--resume", help="Continue the tuning in --out (the trial in flight first)."),
):
    """Choose an entry's gains with Optuna: each trial a comparison on Dask, the study in SQLite."""
    from .commands.tune import tune_main

    try:
        code = tune_main(path, out_dir, scheduler, workers, resume, out=out, err=err)
    except InputError as e:
        fail_input(e)
    if code:
        raise typer.Exit(code)


@app.command()
def bench(
    suite: str = typer.Argument(..., help="A built-in suite or a suite file (docs/benchmark.md)."),
    out_dir: Optional[str] = typer.Option(None, "--out", help="Output folder (default: results/<suite>)."),
    scheduler: Optional[str] = SCHEDULER,
    workers: Optional[int] = WORKERS,
    resume: bool = typer.Option(False, "--resume", help="Continue the suite in --out: compute only the missing runs."),
    figures: bool = typer.Option(True, help="Write the figures (the seed-0 runs re-run with their time series)."),
):
    """The benchmark: a versioned suite of vehicles x missions x conditions x seeds, one score table."""
    from .commands.bench import bench_main

    try:
        code = bench_main(suite, out_dir, scheduler, workers, resume, figures, out=out, err=err)
    except InputError as e:
        fail_input(e)
    if code:
        raise typer.Exit(code)


def main():
    """Console-script entry point."""
    try:
        app()
    except InputError as e:  # raised outside a command's own handling
        err.print(f"error: {escape(str(e))}", highlight=False, soft_wrap=True)
        sys.exit(BAD_INPUT)
