"""The house drawn from its imports: floors of leo/ and of learning/ that only look down, no
import cycles, and the layer rules (learning/ imports nothing of mujoco, control or leo; control/
nothing of leo or learning). Read with ast over the files, so it holds for imports inside
functions too."""

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FLOORS = (
    ("leo", "leo.errors", "leo.paths", "leo.arguments", "leo.vocabulary"),
    ("leo.scenarios",),
    ("leo.sim", "leo.perception", "leo.speech"),
    ("leo.interaction",),
    ("leo.studies", "leo.web", "leo.chat", "leo.bench", "leo.perception.measure",
     "leo.perception.bench"),
    ("leo.cli", "leo.docs", "leo.testing"),
)
"""The floors of leo/, lowest first: a module imports only from its floor and those below."""
LEARNING_FLOORS = (
    ("learning.errors",),
    ("learning.representation",),
    ("learning.hypotheses",),
    ("learning.tasks",),
    ("learning.questions", "learning.storage"),
    ("learning.learners", "learning.qlearning"),
    ("learning", "learning.bench"),
)
"""The rooms of learning/, lowest first; ``learning`` itself (its ``__init__``, the public names)
is on the top floor, since it gathers names from every room."""
PACKAGES = {"leo": FLOORS, "learning": LEARNING_FLOORS}
MAX_LINES = 510
"""The longest a module of leo/ may be (about 500 lines: one concept per module)."""


def _modules(package: str) -> dict[str, Path]:
    found = {}
    for path in sorted((ROOT / package).rglob("*.py")):
        parts = path.relative_to(ROOT).with_suffix("").parts
        found[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return found


def _imports(path: Path, known: set[str]) -> set[str]:
    """The modules a file imports (a ``from package import module`` counts as the module)."""
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
            names.update(f"{node.module}.{alias.name}" for alias in node.names
                         if f"{node.module}.{alias.name}" in known)
    return names


def _graph(package: str) -> dict[str, set[str]]:
    modules = _modules(package)
    known = set(modules)
    return {name: {m for m in _imports(path, known) if m in known and m != name}
            for name, path in modules.items()}


def _floor(module: str, floors: tuple[tuple[str, ...], ...] = FLOORS) -> int:
    best = None
    for level, prefixes in enumerate(floors):
        for prefix in prefixes:
            if (module == prefix or module.startswith(prefix + ".")) and (
                    best is None or len(prefix) > len(best[1])):
                best = (level, prefix)
    assert best is not None, f"{module} is on no floor"
    return best[0]


@pytest.mark.parametrize("package", PACKAGES)
def test_no_import_runs_back_up_a_floor(package: str) -> None:
    floors = PACKAGES[package]
    upward = [f"{module} (floor {_floor(module, floors)}) -> {target} "
              f"(floor {_floor(target, floors)})"
              for module, targets in _graph(package).items() for target in sorted(targets)
              if _floor(target, floors) > _floor(module, floors)]
    assert upward == []


def test_every_module_of_learning_is_in_a_room() -> None:
    """Only the package's own ``__init__`` sits on the floor of the bare ``learning`` prefix: a
    new module is given a room (or named beside ``bench``) on purpose."""
    rooms = {prefix for floor in LEARNING_FLOORS for prefix in floor} - {"learning"}
    homeless = [module for module in _modules("learning") if module != "learning"
                and not any(module == room or module.startswith(room + ".") for room in rooms)]
    assert homeless == []


@pytest.mark.parametrize("package", PACKAGES)
def test_no_modules_import_each_other_in_a_cycle(package: str) -> None:
    graph = _graph(package)
    cycles = []
    done: set[str] = set()

    def visit(module: str, path: list[str]) -> None:
        if module in path:
            cycles.append(" -> ".join([*path[path.index(module):], module]))
            return
        if module in done:
            return
        for target in sorted(graph[module]):
            visit(target, [*path, module])
        done.add(module)

    for module in sorted(graph):
        visit(module, [])
    assert cycles == []


@pytest.mark.parametrize(("package", "forbidden"), [
    ("learning", ("mujoco", "control", "leo", "description")),
    ("control", ("leo", "learning")),
])
def test_layers_import_nothing_above_them(package: str, forbidden: tuple[str, ...]) -> None:
    known = set(_modules(package))
    bad = [f"{path.relative_to(ROOT)} imports {name}"
           for path in _modules(package).values() for name in sorted(_imports(path, known))
           if name.split(".")[0] in forbidden]
    assert bad == []


def test_no_module_of_leo_is_much_over_500_lines() -> None:
    long = {str(path.relative_to(ROOT)): n for path in _modules("leo").values()
            if (n := len(path.read_text(encoding="utf-8").splitlines())) > MAX_LINES}
    assert long == {}


def test_the_graph_sees_the_imports_it_judges() -> None:
    graph = _graph("leo")
    assert "leo.vocabulary.dialog" in graph["leo.scenarios.checker"]
    assert "leo.interaction.expression" in graph["leo.interaction.agent"]  # from pkg import mod
    assert _floor("leo.interaction.live") == 3 and _floor("leo.vocabulary.goal") == 0
    graph = _graph("learning")
    assert "learning.storage.atomic" in graph["learning.learners.tutelage"]  # from pkg import mod
    assert "learning.tasks.evidence" in graph["learning.questions.asking"]
    assert _floor("learning.learners.default", LEARNING_FLOORS) == 5
    assert _floor("learning.representation.world", LEARNING_FLOORS) == 1
    assert _floor("learning", LEARNING_FLOORS) == 6
