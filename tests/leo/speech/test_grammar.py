"""The JSGF grammar: made from the session's words, tight enough that what it accepts parses."""

import random
from collections import Counter
from pathlib import Path

import pytest
from pocketsphinx import Jsgf, LogMath

from leo.speech.bench import EVERYDAY, FAMILIES, LABELS, TASKS
from leo.speech.grammar import Vocabulary, jsgf
from leo.vocabulary.dialog import ParseError, parse

Machine = tuple[int, int, dict[int, list[tuple[int, str | None]]]]


def _machine(vocabulary: Vocabulary, folder: Path) -> Machine:
    """The finite-state machine PocketSphinx compiles from the grammar (its text form:
    TRANSITION from to prob [word]): start, final state and arcs (None: no word)."""
    (folder / "leo.gram").write_text(jsgf(vocabulary), encoding="utf-8")
    grammar = Jsgf(str(folder / "leo.gram"))
    grammar.build_fsg(grammar.get_rule("leo.utterance"), LogMath(), 1.0).writefile(
        str(folder / "leo.fsg"))
    arcs: dict[int, list[tuple[int, str | None]]] = {}
    start = final = -1
    for line in (folder / "leo.fsg").read_text().splitlines():
        fields = line.split()
        if fields[:1] == ["START_STATE"]:
            start = int(fields[1])
        elif fields[:1] == ["FINAL_STATE"]:
            final = int(fields[1])
        elif fields[:1] == ["TRANSITION"]:
            word = fields[4] if len(fields) > 4 else None
            arcs.setdefault(int(fields[1]), []).append((int(fields[2]), word))
    return start, final, arcs


def _sentences(machine: Machine, count: int, seed: int = 0) -> list[str]:
    """Random sentences of the grammar: random walks through its machine."""
    start, final, arcs = machine
    rng = random.Random(seed)
    sentences = []
    for _ in range(count):
        state, words = start, []
        while state != final:
            state, word = rng.choice(arcs[state])
            if word is not None:
                words.append(word)
        sentences.append(" ".join(words))
    return sentences


def _accepts(machine: Machine, sentence: str) -> bool:
    """Whether the machine accepts the words (a walk of the states they can reach)."""
    start, final, arcs = machine

    def closure(states: set[int]) -> set[int]:
        todo, seen = list(states), set(states)
        while todo:
            for to, word in arcs.get(todo.pop(), []):
                if word is None and to not in seen:
                    seen.add(to)
                    todo.append(to)
        return seen

    states = closure({start})
    for said in sentence.split():
        states = closure({to for state in states for to, word in arcs.get(state, [])
                          if word == said})
    return final in states


def test_every_phrase_of_every_family_is_made_of_the_grammar_s_words() -> None:
    words = Vocabulary.of(TASKS, LABELS).words()
    for texts in (*FAMILIES.values(), *EVERYDAY.values()):
        for text in texts:
            spoken = text.lower().replace(",", "").replace("?", "").replace("!", "").split()
            assert set(spoken) <= words, text


def test_a_learned_task_or_label_changes_the_grammar() -> None:
    base = Vocabulary.of(["buttons-on"])
    assert "zorp-on" not in base.words()
    assert "zorp-on" in base.with_task("zorp-on").words()
    assert "zorp" in base.with_label("ZORP").words()
    assert jsgf(base) != jsgf(base.with_task("zorp-on"))
    assert jsgf(base) == jsgf(Vocabulary.of(["BUTTONS-ON"]))


def test_a_bad_task_name_is_refused() -> None:
    with pytest.raises(ValueError, match="not task names: two words"):
        Vocabulary.of(["two words"])


def test_every_sentence_the_grammar_accepts_parses(tmp_path: Path) -> None:
    sentences = _sentences(_machine(Vocabulary.of(TASKS, LABELS), tmp_path), 2000)
    assert len(set(sentences)) > 1000
    refused, acts = [], Counter()
    for sentence in sentences:
        try:
            acts[type(parse(sentence)).__name__] += 1
        except ParseError as error:
            refused.append(str(error))
    assert refused == []
    # every rule is walked, the everyday ones ("do it again", "look at me", "no, this one") too
    assert set(acts) == {"Answer", "BeginTask", "CanYou", "DoAgain", "DoTask", "EndTask",
                         "Good", "Instead", "Label", "LookAt", "LookAtMe", "NotQuite",
                         "PointAt", "Press"}
    assert min(acts.values()) >= 20


def test_the_everyday_words_a_person_says_are_in_the_grammar(tmp_path: Path) -> None:
    machine = _machine(Vocabulary.of(TASKS, LABELS), tmp_path)
    for heard in ("turn on the red button", "turn the green button on", "hit the red button",
                  "press the second one", "press the last red button", "do it again",
                  "one more time", "look at me", "no this one", "we're done with buttons-on",
                  "all done", "show me buttons-on", "show me the red button", "nice",
                  "perfect", "not yet", "almost", "call this one a", "would you press this",
                  "let's learn a new task called zorp-on"):
        assert _accepts(machine, heard), heard
    for unheard in ("u press the red button", "pls press this", "do it", "this one",
                    "turn on", "look at", "the red", "we're done", "will you press this"):
        assert not _accepts(machine, unheard), unheard
