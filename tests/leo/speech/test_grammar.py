"""The JSGF grammar: made from the session's words, tight enough that what it accepts parses."""

import random
from pathlib import Path

import pytest
from pocketsphinx import Jsgf, LogMath

from leo.speech.bench import FAMILIES, LABELS, TASKS
from leo.speech.grammar import Vocabulary, jsgf
from leo.vocabulary.dialog import ParseError, parse


def _sentences(vocabulary: Vocabulary, count: int, folder: Path, seed: int = 0) -> list[str]:
    """Random sentences of the grammar: random walks through the finite-state machine
    PocketSphinx compiles from it (its text form: TRANSITION from to prob [word])."""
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


def test_every_phrase_of_every_family_is_made_of_the_grammar_s_words() -> None:
    words = Vocabulary.of(TASKS, LABELS).words()
    for texts in FAMILIES.values():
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
    sentences = _sentences(Vocabulary.of(TASKS, LABELS), 400, tmp_path)
    assert len(set(sentences)) > 200
    refused = []
    for sentence in sentences:
        try:
            parse(sentence)
        except ParseError as error:
            refused.append(str(error))
    assert refused == []
