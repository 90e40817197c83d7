"""The `leo` command: teach Leo in physics, list scenarios, compare Q-learning, bench, describe."""

import argparse
import sys
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path

import mujoco

from description import LEO_URDF, LEO_XML
from description.joints import JOINT_GROUPS
from description.scene import COLORS, MAX_BUTTONS, MIN_BUTTONS
from description.urdf import check_urdf
from learning import TaskLearner, qlearning
from learning.errors import TaskFileError
from learning.persistence import write_json_atomic
from leo import bench
from leo.errors import LeoError
from leo.interaction.session import Session
from leo.scenarios.format import (
    DEFAULT_SCENARIO,
    ButtonSpec,
    ScenarioError,
    builtin_scenarios,
    load_scenario,
)
from leo.sim.render import CAMERAS, FrameRenderer, RenderError, check_camera, parse_size, save_png
from leo.sim.video import VideoError, VideoRecorder, check_writable, contact_sheet
from leo.sim.world import World


class UsageError(LeoError):
    """A command-line argument is wrong; the message names it and says why."""


def parse_buttons(text: str) -> tuple[ButtonSpec, ...]:
    """Buttons from "red:OFF,green:ON", Leo's left first."""
    buttons = []
    for i, item in enumerate(filter(None, (part.strip() for part in text.split(",")))):
        color, sep, state = item.partition(":")
        state = state.upper() if sep else "OFF"
        if color not in COLORS:
            raise UsageError(f"--buttons item {i} {item!r}: unknown colour {color!r} "
                             f"(known: {', '.join(sorted(COLORS))})")
        if state not in ("ON", "OFF"):
            raise UsageError(f"--buttons item {i} {item!r}: state must be ON or OFF")
        buttons.append(ButtonSpec(color, state))
    if not MIN_BUTTONS <= len(buttons) <= MAX_BUTTONS:
        raise UsageError(f"--buttons {text!r}: {len(buttons)} buttons, "
                         f"a scene holds {MIN_BUTTONS} to {MAX_BUTTONS}")
    return tuple(buttons)


def describe() -> str:
    """The joint table, actuators, mass and URDF check, read off the compiled model."""
    model = mujoco.MjModel.from_xml_path(str(LEO_XML))
    names = {model.joint(i).name for i in range(model.njnt)}
    lines = [f"Leo ({LEO_XML.name}): {model.njnt} joints, {model.nu} actuators, "
             f"{model.nbody - 1} bodies, {model.ngeom} geoms", "",
             f"{'group':<8} {'n':>3}  joints"]
    total = 0
    for group, joints in JOINT_GROUPS.items():
        present = [j for j in joints if j in names]
        total += len(present)
        lines.append(f"{group:<8} {len(present):>3}  {', '.join(present)}")
    lines.append(f"{'total':<8} {total:>3}")
    lines += ["", f"{'actuators':<8} {'n':>3}  torque motors, force range (N·m)"]
    for group, joints in JOINT_GROUPS.items():
        limits = sorted({tuple(model.actuator(j).forcerange) for j in joints}, reverse=True)
        shown = ", ".join(f"±{hi:g}" for _, hi in limits)
        lines.append(f"{group:<8} {len(joints):>3}  {shown}")
    problems = check_urdf(LEO_URDF)
    lines += ["", f"total mass: {model.body_mass.sum():.2f} kg",
              f"URDF check ({LEO_URDF.name}): {'ok' if not problems else '; '.join(problems)}"]
    return "\n".join(lines)


def snapshot(out: Path, camera: str, buttons: Sequence[ButtonSpec], size: str) -> Path:
    """Render one still of Leo in its ready pose at the buttons."""
    world = World(tuple(buttons))
    renderer = FrameRenderer(world.model, check_camera(camera), parse_size(size))
    frame = renderer.render(world.data)
    renderer.close()
    try:
        save_png(frame, out)
    except OSError as error:
        raise UsageError(f"--out {out}: cannot write there ({error.strerror})") from None
    return out


def write_json(path: Path, document: dict) -> None:
    """Write a JSON file atomically, creating its folder."""
    path.parent.mkdir(parents=True, exist_ok=True)
    write_json_atomic(document, path)


def _check_report_path(path: Path) -> None:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=path.parent):
            pass
    except OSError as error:
        raise UsageError(f"--report {path}: cannot write there ({error.strerror})") from None


def _teach(args: argparse.Namespace) -> int:
    scenario = load_scenario(args.scenario)
    report_path = Path(args.report) if args.report else None
    if report_path is not None:
        _check_report_path(report_path)
    video = None
    if args.video:
        check_camera(args.camera)
        size = parse_size(args.size)
        if not 1 <= args.fps <= 120:
            raise UsageError(f"--fps {args.fps}: frames per second must be 1 to 120")
        check_writable(Path(args.video))
        video = VideoRecorder(Path(args.video), args.camera, size, args.fps)
    tasks = Path(args.tasks) if args.tasks else None
    learner = TaskLearner.load(tasks) if tasks is not None and tasks.exists() else TaskLearner()
    log = (lambda line: None) if args.quiet else (video.print if video else print)
    session = Session(scenario, seed=args.seed, video=video, log=log, learner=learner)
    try:
        report = session.run()
    finally:
        if video is not None:
            video.close()
    if report_path is not None:
        write_json(report_path, report)
    if tasks is not None:
        learner.save(tasks)
        print(f"learned tasks: {tasks}")
    if not args.quiet:
        print(f"sim {report['sim_time_s']:.1f} s in {report['wall_time_s']:.1f} s wall "
              f"({report['real_time_factor']}x real time)")
    if video is not None:
        print(f"video: {args.video} ({video.frames} frames)")
    if report_path is not None:
        print(f"report: {report_path}")
    return 0


def _strip(args: argparse.Namespace) -> int:
    try:
        times = [float(t) for t in args.times.split(",")]
    except ValueError:
        raise UsageError(f"--times {args.times!r}: expected seconds like 5,20,40") from None
    if not Path(args.video).is_file():
        raise UsageError(f"{args.video}: no such video")
    print(f"wrote {contact_sheet(Path(args.video), times, Path(args.out), args.width)}")
    return 0


def _scenarios(args: argparse.Namespace) -> int:
    for scenario in builtin_scenarios():
        print(f"{scenario.name:<20} {scenario.description}")
    return 0


def _qlearning(args: argparse.Namespace) -> int:
    result = qlearning.run_table(runs=args.runs, seed=args.seed)
    print(qlearning.format_table(result))
    sweep = qlearning.sweep(runs=args.runs, seed=args.seed)
    print()
    print(qlearning.format_sweep(sweep))
    if args.json:
        write_json(Path(args.json), {**result, "sweep": sweep})
        print(f"wrote {args.json}")
    return 0


def _bench(args: argparse.Namespace) -> int:
    rows = bench.run()
    print(bench.format_table(rows))
    if args.json:
        write_json(Path(args.json), bench.to_json(rows))
        print(f"wrote {args.json}")
    return 0


def _describe(args: argparse.Namespace) -> int:
    print(describe())
    return 0


def _snapshot(args: argparse.Namespace) -> int:
    buttons = parse_buttons(args.buttons)
    print(f"wrote {snapshot(Path(args.out), args.camera, buttons, args.size)}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="leo", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    teach = sub.add_parser("teach", help="run a teaching scenario in physics, headless")
    teach.add_argument("scenario", nargs="?", default=DEFAULT_SCENARIO,
                       help=f"a built-in name or a TOML file (default: {DEFAULT_SCENARIO})")
    teach.add_argument("--seed", type=int, default=None, help="seed (default: the scenario's)")
    teach.add_argument("--video", help="render the session offscreen to this .mp4")
    teach.add_argument("--camera", default="front", help=f"one of {', '.join(CAMERAS)}")
    teach.add_argument("--size", default="640x480", help="video WIDTHxHEIGHT")
    teach.add_argument("--fps", type=int, default=30, help="video frames per second of sim time")
    teach.add_argument("--report", help="write the JSON report here")
    teach.add_argument("--tasks", help="learned tasks: loaded from this JSON if it exists, "
                       "saved back (atomically) at the end")
    teach.add_argument("--quiet", action="store_true", help="no transcript on stdout")
    teach.set_defaults(run=_teach)
    sub.add_parser("scenarios", help="the built-in scenarios").set_defaults(run=_scenarios)
    ql = sub.add_parser("qlearning", help="the paper's Table II beside ours")
    ql.add_argument("--runs", type=int, default=25)
    ql.add_argument("--seed", type=int, default=0)
    ql.add_argument("--json", help="write the table here")
    ql.set_defaults(run=_qlearning)
    strip = sub.add_parser("strip", help="a strip of frames from a video, for the README")
    strip.add_argument("video", help="an .mp4 made by leo teach --video")
    strip.add_argument("--out", required=True, help="image file to write")
    strip.add_argument("--times", default="3,8,30,45,58,72", help="seconds of sim time")
    strip.add_argument("--width", type=int, default=320, help="width of each frame")
    strip.set_defaults(run=_strip)
    perf = sub.add_parser("bench", help="the performance table")
    perf.add_argument("--json", help="write the table here")
    perf.set_defaults(run=_bench)
    sub.add_parser("describe", help="the joint table, actuators and URDF check").set_defaults(
        run=_describe
    )
    snap = sub.add_parser("snapshot", help="render a still frame offscreen")
    snap.add_argument("--out", required=True, help="PNG file to write")
    snap.add_argument("--camera", default="front", help=f"one of {', '.join(CAMERAS)}")
    snap.add_argument("--buttons", default="red:OFF,green:ON,blue:OFF",
                      help="colour:state list, Leo's left first (2 to 5)")
    snap.add_argument("--size", default="640x480", help="WIDTHxHEIGHT")
    snap.set_defaults(run=_snapshot)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the `leo` command; bad input exits 2 with the argument and the reason."""
    args = build_parser().parse_args(argv)
    run: Callable[[argparse.Namespace], int] = args.run
    try:
        return run(args)
    except (UsageError, RenderError, VideoError, ScenarioError, TaskFileError) as error:
        print(f"leo {args.command}: {error}", file=sys.stderr)
        return 2
    except LeoError as error:
        print(f"leo {args.command}: {error}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
