"""The Q-learning baseline of the paper's section V-B and Table II.

The state is the buttons' ON/OFF configuration (bit ``i`` set = button ``i`` ON), the actions are
the presses (pressing toggles one button), the reward is 1 on reaching all-ON and 0 otherwise,
and the transition model is deterministic. Each trial starts in a uniformly random non-terminal
state and acts greedily on the Q-values (optimistic initialisation to .5 does the exploring) until
all buttons are ON. After every trial the greedy policy is checked: it is optimal when, in every
non-terminal state, every action of maximal value presses an OFF button, which is exactly "from
any start state the greedy policy reaches all-ON in the least number of presses (the number of OFF
buttons)" whichever way its ties are broken. A run counts the trials and the presses (actions)
spent until the first trial after which the policy is optimal.

The paper does not give the learning rate, the discount or the tie-breaking. We use
``ALPHA = 0.1``, ``GAMMA = 0.5`` and uniformly random tie-breaking among equal maxima (seeded);
:func:`sweep` shows how the numbers move with the two rates. Pure greedy action on a .5
initialisation only explores while an untried action's .5 beats a tried detour's discounted
value, so from ``GAMMA**2 > .5`` on a run can stick to a detour forever; the sweep reports those
pairs as not converging (within ``MAX_TRIALS``) instead of inventing numbers.

The seeded configuration follows the paper: the Q-values of actions 0 and 1 in a three-button
state are copied from the two-button state made of buttons 0 and 1 (so ``{01, 0}`` seeds ``{001,
0}`` and ``{101, 0}``), and every value of action 2 is initialised to the largest value of the
(non-terminal part of the) trained two-button table. The two-button table is trained afresh for
each run, and only the three-button trials and actions are counted, as in Table II.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from learning.errors import NotConvergedError

ALPHA = 0.1
GAMMA = 0.5
INITIAL_Q = 0.5
MAX_TRIALS = 1_000
TIE_BREAKING = "random"

PAPER = {
    (3, False): {"trials": {"mean": 12, "min": 5, "max": 35},
                 "actions": {"mean": 45, "min": 34, "max": 80}},
    (2, False): {"trials": {"mean": 3, "min": 1, "max": 5},
                 "actions": {"mean": 9, "min": 5, "max": 12}},
    (3, True): {"trials": {"mean": 9, "min": 3, "max": 16},
                "actions": {"mean": 31, "min": 17, "max": 44}},
}
"""Table II of the paper, keyed by (buttons, seeded from the two-button table)."""

CONFIGURATIONS = ((3, False), (2, False), (3, True))
"""The columns of Table II, in the paper's order."""


@dataclass(frozen=True)
class RunResult:
    """What one learning run cost: trials and actions until the greedy policy was optimal."""

    trials: int
    actions: int
    q: np.ndarray


def initial_table(buttons: int) -> np.ndarray:
    """A Q-table (states x actions) with every value at the paper's .5."""
    return np.full((2**buttons, buttons), INITIAL_Q)


def seeded_table(two_button: np.ndarray) -> np.ndarray:
    """A three-button Q-table seeded from a trained two-button table, as the paper describes."""
    q = np.empty((8, 3))
    states = np.arange(8)
    q[:, :2] = two_button[states & 0b11]
    q[:, 2] = two_button[:3].max()
    return q


def is_optimal(q: np.ndarray) -> bool:
    """Whether every greedy action, in every non-terminal state, presses an OFF button."""
    buttons = q.shape[1]
    for state in range(2**buttons - 1):
        greedy = np.flatnonzero(q[state] == q[state].max())
        if any(state >> int(a) & 1 for a in greedy):
            return False
    return True


def run_trial(q: np.ndarray, rng: np.random.Generator, alpha: float, gamma: float) -> int:
    """One trial from a random non-terminal state to all-ON, updating ``q``; returns its presses."""
    goal = q.shape[0] - 1
    state = int(rng.integers(goal))
    actions = 0
    while state != goal:
        row = q[state]
        action = int(rng.choice(np.flatnonzero(row == row.max())))
        after = state ^ (1 << action)
        reward, future = (1.0, 0.0) if after == goal else (0.0, q[after].max())
        row[action] += alpha * (reward + gamma * future - row[action])
        state = after
        actions += 1
    return actions


def learn(q: np.ndarray, rng: np.random.Generator, alpha: float, gamma: float) -> RunResult:
    """Run trials on ``q`` until its greedy policy is optimal; ``q`` is updated in place."""
    actions = 0
    for trial in range(1, MAX_TRIALS + 1):
        actions += run_trial(q, rng, alpha, gamma)
        if is_optimal(q):
            return RunResult(trial, actions, q)
    raise NotConvergedError(q.shape[1], MAX_TRIALS, alpha, gamma)


def run_configuration(
    buttons: int, seeded: bool, rng: np.random.Generator, alpha: float, gamma: float
) -> RunResult:
    """One run of a Table II configuration (the seeded one trains its two-button table first)."""
    if not seeded:
        return learn(initial_table(buttons), rng, alpha, gamma)
    if buttons != 3:
        raise ValueError(f"only the three-button configuration is seeded, not {buttons} buttons")
    two = learn(initial_table(2), rng, alpha, gamma)
    return learn(seeded_table(two.q), rng, alpha, gamma)


def _stats(values: list[int]) -> dict[str, float]:
    return {"mean": float(np.mean(values)), "min": int(min(values)), "max": int(max(values))}


def run_table(
    runs: int = 25, seed: int = 0, alpha: float = ALPHA, gamma: float = GAMMA
) -> dict:
    """Table II: each configuration run ``runs`` times; JSON-able, with the paper's numbers."""
    rng = np.random.default_rng(seed)
    configurations = []
    for buttons, seeded in CONFIGURATIONS:
        results = [run_configuration(buttons, seeded, rng, alpha, gamma) for _ in range(runs)]
        configurations.append({
            "buttons": buttons,
            "seeded": seeded,
            "trials": _stats([r.trials for r in results]),
            "actions": _stats([r.actions for r in results]),
            "paper": PAPER[(buttons, seeded)],
        })
    return {"alpha": alpha, "gamma": gamma, "runs": runs, "tie_breaking": TIE_BREAKING,
            "configurations": configurations}


def sweep(
    alphas: tuple[float, ...] = (0.1, 0.3, 0.5, 0.9),
    gammas: tuple[float, ...] = (0.3, 0.5, 0.7, 0.9),
    runs: int = 25,
    seed: int = 0,
) -> list[dict]:
    """:func:`run_table` for every learning rate and discount pair, to show what they change.

    A pair under which some run does not converge gets ``"configurations": None`` and the
    reason under ``"error"``.
    """
    results = []
    for alpha in alphas:
        for gamma in gammas:
            try:
                results.append(run_table(runs, seed, alpha, gamma))
            except NotConvergedError as error:
                results.append({"alpha": alpha, "gamma": gamma, "runs": runs,
                                "configurations": None, "error": str(error)})
    return results


def _cell(stats: dict) -> str:
    return f"{stats['mean']:5.1f} ({stats['min']}, {stats['max']})"


def format_table(result: dict) -> str:
    """Table II as text, ours beside the paper's, with the parameters used."""
    lines = [
        f"Q-learning, {result['runs']} runs each, alpha={result['alpha']}, "
        f"gamma={result['gamma']}, ties broken {result['tie_breaking']}ly",
        f"{'configuration':<16}{'trials':>16}{'paper':>16}{'actions':>16}{'paper':>16}",
    ]
    for config in result["configurations"]:
        name = f"{config['buttons']} (init {'w/ 2' if config['seeded'] else '.5'})"
        paper = config["paper"]
        lines.append(
            f"{name:<16}{_cell(config['trials']):>16}{_cell(paper['trials']):>16}"
            f"{_cell(config['actions']):>16}{_cell(paper['actions']):>16}"
        )
    return "\n".join(lines)


def format_sweep(results: list[dict]) -> str:
    """The sweep as text: mean trials and actions per configuration for each (alpha, gamma).

    Every row keeps the header's columns: a pair that did not converge shows "-" in its
    cells and a numbered note under the table says why.
    """
    names = [f"{b}{' seeded' if s else ''}" for b, s in CONFIGURATIONS]
    header = "".join(f"{name + ' trials':>18}{'acts':>8}" for name in names)
    lines = [f"{'alpha':>6}{'gamma':>7}{header}"]
    notes = []
    for result in results:
        if result["configurations"] is None:
            notes.append(result["error"])
            cells = "".join(f"{'-':>18}{'-':>8}" for _ in names) + f"  ({len(notes)})"
        else:
            cells = "".join(
                f"{c['trials']['mean']:>18.1f}{c['actions']['mean']:>8.1f}"
                for c in result["configurations"]
            )
        lines.append(f"{result['alpha']:>6}{result['gamma']:>7}{cells}")
    lines += [f"({i}) {note}" for i, note in enumerate(notes, 1)]
    return "\n".join(lines)
