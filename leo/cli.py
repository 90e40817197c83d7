"""The `leo` command: teach Leo in physics, list scenarios, compare Q-learning, bench, describe."""

import argparse
import importlib
import math
import signal
import sys
from collections.abc import Callable, Iterator, Sequence
from contextlib import ExitStack, contextmanager
from pathlib import Path
from typing import TYPE_CHECKING

from leo.arguments import (
    MAX_SEED,
    PERCEPTION,
    PERCEPTION_HELP,
    buttons_list,
    choice_of,
    floats_in,
    int_in,
    learner_spec,
    size_in,
)
from leo.errors import UsageError, exit_status
from leo.scenarios.format import DEFAULT_SCENARIO, builtin_scenarios, load_scenario
from leo.sim.render import CAMERAS
from leo.vocabulary.buttons import ButtonSpec
from leo.vocabulary.transcript import printable

if TYPE_CHECKING:
    from leo.paths import Output
    from leo.speech.ear import Ear

# Physics, rendering, IK and dynamics are imported by the commands that use them, so that
# `leo --help`, `leo scenarios` and a refused argument answer at once.

MODULE_COMMANDS = {
    "chat": ("leo.chat", "teach Leo yourself, typing in a terminal"),
    "faces": ("leo.sim.faces", "a contact sheet of every expression (PNG)"),
    "hear": ("leo.speech.command", "the dialog act Leo hears in a WAV recording"),
    "study": ("leo.studies.command",
              "many lessons, teachers, conditions and seeds; results in SQLite"),
    "plot": ("leo.studies.plot_command",
             "a session report's confidence and hypotheses per trial, as a PNG"),
    "serve": ("leo.web.serve", "a local web page to teach Leo live"),
}
"""Subcommands kept in their own module (`add_parser`/`run`), imported only when chosen: name,
module and the one-line help shown by `leo --help`."""


def describe() -> str:
    """The joint table, actuators, mass and URDF check, read off the compiled model."""
    import mujoco

    from description import LEO_URDF, LEO_XML
    from description.joints import JOINT_GROUPS
    from description.urdf import check_urdf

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


def snapshot(
    out: "Output", camera: str, buttons: Sequence[ButtonSpec], size: tuple[int, int]
) -> None:
    """Render one still of Leo in its ready pose at the buttons into ``out``."""
    from leo.sim.render import FrameRenderer, check_camera, save_png
    from leo.sim.world import World

    world = World(tuple(buttons))
    renderer = FrameRenderer(world.model, check_camera(camera), size)
    frame = renderer.render(world.data)
    renderer.close()
    with out.staged() as temporary:
        save_png(frame, temporary)


def _image_suffix(option: str, path: str) -> str:
    """The suffix of an image file name, if Pillow can write that format."""
    from PIL import Image

    suffix = Path(path).suffix.lower()
    if suffix not in Image.registered_extensions():
        raise UsageError(f"{option} {path}: not an image file name (use .png or .jpg)")
    return suffix


def _teach(args: argparse.Namespace) -> int:
    from leo.interaction.agent import PRIMITIVES
    from leo.learners import build, start_from
    from leo.paths import plan_outputs

    scenario = load_scenario(args.scenario)
    source = args.scenario if Path(args.scenario).exists() else None
    outputs = plan_outputs(
        {"--video": args.video, "--report": args.report, "--tasks": args.tasks},
        inputs={"SCENARIO": source, "--tasks": args.tasks},
        suffixes={"--video": ".mp4"},
    )
    tasks = outputs.get("--tasks")
    learner = build(args.learner, args.seed if args.seed is not None else scenario.seed)
    if tasks is not None:
        start_from(learner, tasks.target, set(PRIMITIVES.values()))
    try:
        with _signals_stop():
            try:
                report, video = _run_session(args, scenario, outputs, learner)
            except BaseException as error:  # a crash, a stop: what was learned is still kept
                kept = (f"learned tasks: {learner.save(tasks.target)}"
                        if tasks is not None and learner.tasks else None)
                if isinstance(error, KeyboardInterrupt):
                    raise Stopped(_stop_number(error), kept) from None
                if kept is not None:
                    print(printable(f"leo teach: stopped; {kept}"), file=sys.stderr)
                raise
    except Stopped as stop:  # no report, no video: the run did not end
        print(printable(f"leo teach: {stop}"), file=sys.stderr)
        return STOPPED + stop.number
    if "--report" in outputs:
        outputs["--report"].write_json(report)
    if tasks is not None:
        print(printable(f"learned tasks: {learner.save(tasks.target)}"))  # names from a file
    if not args.quiet:
        print(f"sim {report['sim_time_s']:.1f} s in {report['wall_time_s']:.1f} s wall "
              f"({report['real_time_factor']}x real time)")
    if video is not None:
        print(f"video: {args.video} ({video.frames} frames)")
    if "--report" in outputs:
        print(f"report: {args.report}")
    return _goal_check(report) if args.goal_check else 0


def _run_session(args: argparse.Namespace, scenario, outputs: dict, learner) -> tuple:
    """Run the lesson with its video, if one is asked for; the report and the recorder."""
    from leo.interaction.session import Session
    from leo.sim.video import VideoRecorder

    with ExitStack() as stack:
        video = None
        if "--video" in outputs:
            temporary = stack.enter_context(outputs["--video"].staged())
            progress = sys.stderr.isatty() and not args.quiet
            video = VideoRecorder(temporary, args.camera, args.size, args.fps, progress=progress)
            stack.callback(video.close)
        show = video.print if video else _say
        log = (lambda line: None) if args.quiet else (lambda line: show(printable(line)))
        ear = _ear(scenario, args.seed, learner) if args.speech == "asr" else None
        session = Session(scenario, seed=args.seed, video=video, log=log, learner=learner,
                          perception=args.perception, ear=ear)
        return session.run(), video


STOPPED = 128
"""A run stopped by a signal exits with this plus the signal's number (Ctrl-C: 130)."""
STOPS = {signal.SIGINT: "Ctrl-C (SIGINT)", signal.SIGTERM: "kill (SIGTERM)",
         signal.SIGHUP: "the terminal closed (SIGHUP)"}
"""The signals that stop a run, saving what was learned, and how they are named."""


class Stopped(BaseException):
    """A run stopped by a signal, after it saved what was learned (``kept``: what it says of
    that, None if there was nothing to save)."""

    def __init__(self, number: int, kept: str | None) -> None:
        super().__init__(f"stopped by {STOPS.get(number, signal.Signals(number).name)}; "
                         f"{kept or 'nothing learned to save'}")
        self.number = number


class _Stop(KeyboardInterrupt):
    """A stopping signal arrived (a KeyboardInterrupt, so that code which cleans up after
    Ctrl-C does so after SIGTERM and SIGHUP too)."""

    def __init__(self, number: int) -> None:
        super().__init__(f"{signal.Signals(number).name} received")
        self.number = number


def _stop_number(interrupt: KeyboardInterrupt) -> int:
    """The signal that stopped a run (a bare KeyboardInterrupt: Ctrl-C)."""
    return interrupt.number if isinstance(interrupt, _Stop) else signal.SIGINT


@contextmanager
def _signals_stop() -> Iterator[None]:
    """While a session runs, Ctrl-C (SIGINT), ``kill`` (SIGTERM) and a closed terminal
    (SIGHUP) stop it alike, so what was learned is saved, also when the parent process left
    SIGINT ignored or blocked; after the first, all three are ignored until the block ends (a
    second must not cut the saving short); the handlers before are put back after."""
    def interrupt(number: int, frame: object) -> None:
        for other in STOPS:
            signal.signal(other, signal.SIG_IGN)
        raise _Stop(number)

    previous = {number: signal.signal(number, interrupt) for number in STOPS}
    blocked = signal.pthread_sigmask(signal.SIG_UNBLOCK, set(STOPS)) & set(STOPS)
    try:
        yield
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)
        signal.pthread_sigmask(signal.SIG_BLOCK, blocked)


def _ear(scenario, seed: int | None, learner) -> "Ear":
    """Leo's ear for ``--speech asr``: the lesson's tasks and the learner's in its grammar."""
    from leo.speech.ear import Ear, lesson_tasks

    return Ear(scenario.seed if seed is None else seed, scenario.speech_snr_db,
               tasks={*lesson_tasks(scenario), *learner.tasks})


def _say(line: str) -> None:
    """A transcript line, out at once even through a pipe (a person watches it as it goes)."""
    print(line, flush=True)


GOAL_MISSED = 3
"""The exit status of a `leo teach` run in which a trial missed its ground-truth goal."""


def _goal_check(report: dict) -> int:
    """Say which trials missed their ground-truth goal, or never understood something."""
    for trial in report["trials"]:
        for text in trial["not_understood"]:
            print(f"leo teach: trial {trial['index']}: Leo never understood {text!r}",
                  file=sys.stderr)
    missed = [t for t in report["trials"] if t["goal_achieved"] is False]
    for trial in missed:
        print(f"leo teach: trial {trial['index']}: the goal of {trial['task']} was not achieved "
              f"(buttons after: {_layout(trial['buttons_after'])})", file=sys.stderr)
    return GOAL_MISSED if missed else 0


def _layout(buttons: list[dict]) -> str:
    return ", ".join(f"{b['color']}:{b['state']}" for b in buttons)


def _readable_video(path: str) -> None:
    """Fail now, naming the file, if the video cannot be opened (not a video, cut short)."""
    import imageio.v2 as imageio

    from leo.paths import check_input

    check_input("VIDEO", path)
    try:
        reader = imageio.get_reader(path)
        try:
            fps = reader.get_meta_data().get("fps")
        finally:
            reader.close()
    except (OSError, ValueError, RuntimeError) as error:
        reason = str(error).splitlines()[0] if str(error) else type(error).__name__
        raise UsageError(f"VIDEO {path}: not a video this build can read ({reason})") from None
    if not isinstance(fps, int | float) or not 0 < fps < math.inf:  # an image: no frame rate
        raise UsageError(f"VIDEO {path}: not a video (it has no frame rate: an image?)")


def _strip(args: argparse.Namespace) -> int:
    from leo.paths import plan_outputs
    from leo.sim.video import contact_sheet, default_times

    _image_suffix("--out", args.out)
    _readable_video(args.video)
    out = plan_outputs({"--out": args.out}, inputs={"VIDEO": args.video})["--out"]
    times = args.times if args.times is not None else default_times(Path(args.video))
    with out.staged() as temporary:
        contact_sheet(Path(args.video), times, temporary, args.width)
    print(f"wrote {args.out}")
    return 0


def _scenarios(args: argparse.Namespace) -> int:
    for scenario in builtin_scenarios():
        print(f"{scenario.name:<20} {scenario.description}")
    return 0


def _qlearning(args: argparse.Namespace) -> int:
    from learning.qlearning import baseline
    from leo.paths import plan_outputs

    outputs = plan_outputs({"--json": args.json})
    result = baseline.run_table(runs=args.runs, seed=args.seed)
    print(baseline.format_table(result))
    sweep = baseline.sweep(runs=args.runs, seed=args.seed)
    print()
    print(baseline.format_sweep(sweep))
    if args.json:
        outputs["--json"].write_json({**result, "sweep": sweep})
        print(f"wrote {args.json}")
    return 0


def _bench(args: argparse.Namespace) -> int:
    from leo import bench
    from leo.paths import plan_outputs

    outputs = plan_outputs({"--json": args.json})
    rows = bench.run(quick=args.quick)
    print(bench.format_table(rows))
    if args.json:
        outputs["--json"].write_json(bench.to_json(rows))
        print(f"wrote {args.json}")
    return 0


def _describe(args: argparse.Namespace) -> int:
    print(describe())
    return 0


def _snapshot(args: argparse.Namespace) -> int:
    from leo.paths import plan_outputs

    _image_suffix("--out", args.out)
    out = plan_outputs({"--out": args.out})["--out"]
    snapshot(out, args.camera, args.buttons, args.size)
    print(f"wrote {args.out}")
    return 0


SEED = int_in(0, MAX_SEED)
FPS = int_in(1, 120)
RUNS = int_in(1, 1000)
STRIP_WIDTH = int_in(16, 1280)
TIMES = floats_in(0.0, 3600.0, 12)
CAMERA = choice_of(CAMERAS)
LEARNER = learner_spec(("default", "paper", "qlearning", "qlearning-seeded"))
"""leo.learners.BUILTIN's names, spelled out so that parsing arguments imports no learner."""
SPEECH = choice_of(("text", "asr"))
FRAME = size_in((16, 1920), (16, 1080))
VIDEO_FRAME = size_in((16, 1920), (16, 1080), even=True)
BUTTONS = buttons_list()


def build_parser(chosen: str | None = None) -> argparse.ArgumentParser:
    """The parser of every subcommand; given the subcommand about to run (`chosen`, "" for
    none), the modules of the others are not imported: they are only listed with their help."""
    parser = argparse.ArgumentParser(prog="leo", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    teach = sub.add_parser("teach", help="run a teaching scenario in physics, headless")
    teach.add_argument("scenario", nargs="?", default=DEFAULT_SCENARIO,
                       help=f"a built-in name or a TOML file (default: {DEFAULT_SCENARIO})")
    teach.add_argument("--seed", type=SEED, default=None,
                       help=f"seed, {SEED} (default: the scenario's)")
    teach.add_argument("--video", help="render the session offscreen to this .mp4")
    teach.add_argument("--camera", type=CAMERA, default="front",
                       help=f"the video's camera, one of {CAMERA} (default: front, which shows "
                       "Leo's face, the buttons and the teacher's pointing arm)")
    teach.add_argument("--size", type=VIDEO_FRAME, default="640x480",
                       help=f"video WIDTHxHEIGHT, {VIDEO_FRAME} (default: 640x480)")
    teach.add_argument("--fps", type=FPS, default=30,
                       help=f"video frames per second of sim time, {FPS} (default: 30)")
    teach.add_argument("--report", help="write the JSON report here")
    teach.add_argument("--tasks", help="learned tasks: loaded from this JSON (created for this "
                       "--learner if missing: another learner's run on it is refused), merged "
                       "back into it (locked, atomically) at the end")
    teach.add_argument("--learner", type=LEARNER, default="default",
                       help=f"the learner: ours (default), the paper's 2004 one, Q-learning in "
                       f"the loop, or your own: {LEARNER}")
    teach.add_argument("--perception", type=PERCEPTION, default="state",
                       help=f"{PERCEPTION_HELP}: {PERCEPTION} (default: state)")
    teach.add_argument("--speech", type=SPEECH, default="text",
                       help=f"hear the teacher's words as typed, or synthesised, noised at the "
                       f"scenario's speech_snr_db and recognised by PocketSphinx: {SPEECH} "
                       "(default: text)")
    teach.add_argument("--quiet", action="store_true",
                       help="no transcript on stdout and no progress bar")
    teach.add_argument("--no-goal-check", dest="goal_check", action="store_false",
                       help=f"exit 0 even if a trial misses its ground-truth goal "
                       f"(by default such a run exits {GOAL_MISSED})")
    teach.set_defaults(run=_teach)
    _add_module_command(sub, "chat", chosen)
    sub.add_parser("scenarios", help="the built-in scenarios").set_defaults(run=_scenarios)
    ql = sub.add_parser("qlearning", help="the paper's Table II beside ours")
    ql.add_argument("--runs", type=RUNS, default=25, help=f"runs per row, {RUNS} (default: 25)")
    ql.add_argument("--seed", type=SEED, default=0, help=f"seed, {SEED} (default: 0)")
    ql.add_argument("--json", help="write the table here")
    ql.set_defaults(run=_qlearning)
    strip = sub.add_parser("strip", help="a strip of frames from a video, for the README")
    strip.add_argument("video", help="an .mp4 made by leo teach --video")
    strip.add_argument("--out", required=True, help="image file to write")
    strip.add_argument("--times", type=TIMES, default=None,
                       help=f"seconds of sim time, {TIMES} (default: six spread evenly "
                       "over the video)")
    strip.add_argument("--width", type=STRIP_WIDTH, default=320,
                       help=f"width of each frame in pixels, {STRIP_WIDTH} (default: 320)")
    strip.set_defaults(run=_strip)
    perf = sub.add_parser("bench", help="the performance table")
    perf.add_argument("--json", help="write the table here")
    perf.add_argument("--quick", action="store_true",
                      help="few samples, a short session and a small video (a smoke test)")
    perf.set_defaults(run=_bench)
    sub.add_parser("describe", help="the joint table, actuators and URDF check").set_defaults(
        run=_describe
    )
    snap = sub.add_parser("snapshot", help="render a still frame offscreen")
    snap.add_argument("--out", required=True, help="PNG file to write")
    snap.add_argument("--camera", type=CAMERA, default="front", help=f"one of {CAMERA}")
    snap.add_argument("--buttons", type=BUTTONS, default="red:OFF,green:ON,blue:OFF",
                      help=f"colour:state list, Leo's left first, {BUTTONS}")
    snap.add_argument("--size", type=FRAME, default="640x480",
                      help=f"WIDTHxHEIGHT, {FRAME} (default: 640x480)")
    snap.set_defaults(run=_snapshot)
    for name in ("faces", "hear", "study", "plot", "serve"):
        _add_module_command(sub, name, chosen)
    return parser


def _add_module_command(sub: argparse._SubParsersAction, name: str, chosen: str | None) -> None:
    """A subcommand kept in a module of its own: the module's parser if it is the one chosen
    (or if none is: None), else only its name and help."""
    module, summary = MODULE_COMMANDS[name]
    if chosen is None or name == chosen:
        importlib.import_module(module).add_parser(sub)
    else:
        sub.add_parser(name, help=summary)


def _command(argv: Sequence[str]) -> str | None:
    """The subcommand named in argv, if any (its first word that is not an option)."""
    return next((word for word in argv if not word.startswith("-")), None)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the `leo` command; bad input exits 2 with the argument and the reason."""
    argv = sys.argv[1:] if argv is None else list(argv)
    try:
        args = build_parser(_command(argv) or "").parse_args(argv)
    except SystemExit as done:  # argparse: --help (0) or a refused argument (2)
        return done.code if isinstance(done.code, int) else 2
    run: Callable[[argparse.Namespace], int] = args.run
    try:
        return run(args)
    except Exception as error:
        status = exit_status(error)
        if status is None:
            raise
        print(printable(f"leo {args.command}: {error}"), file=sys.stderr)
        return status


if __name__ == "__main__":
    sys.exit(main())
