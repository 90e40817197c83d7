"""The house drawn from its imports: floors of leo/ that only look down, no import cycles, and
the layer rules (learning/ imports nothing of mujoco, control or leo; control/ nothing of leo or
learning). Read with ast over the files, so it holds for imports inside functions too."""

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


def _floor(module: str) -> int:
    best = None
    for level, prefixes in enumerate(FLOORS):
        for prefix in prefixes:
            if (module == prefix or module.startswith(prefix + ".")) and (
                    best is None or len(prefix) > len(best[1])):
                best = (level, prefix)
    assert best is not None, f"{module} is on no floor of FLOORS"
    return best[0]


def test_no_import_runs_back_up_a_floor_of_leo() -> None:
    upward = [f"{module} (floor {_floor(module)}) -> {target} (floor {_floor(target)})"
              for module, targets in _graph("leo").items() for target in sorted(targets)
              if _floor(target) > _floor(module)]
    assert upward == []


def test_no_modules_of_leo_import_each_other_in_a_cycle() -> None:
    graph = _graph("leo")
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
