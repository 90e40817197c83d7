"""Pronunciations: the CMU dictionary for its words, espeak-ng's letter-to-sound for the rest."""

from leo.speech.pronounce import known, letter_to_sound, pronunciations


def test_a_dictionary_word_has_all_its_variants() -> None:
    assert pronunciations("a") == ["AH", "EY"]
    assert pronunciations("button") == ["B AH T AH N"]


def test_a_hyphenated_task_name_is_its_words_in_a_row() -> None:
    assert pronunciations("buttons-on") == ["B AH T AH N Z AA N"]
    assert pronunciations("on-then-off") == ["AA N DH EH N AO F"]


def test_a_made_up_word_is_read_by_letter_to_sound() -> None:
    assert not known("zorp")
    assert pronunciations("zorp") == ["Z AO R P"]
    assert letter_to_sound("blicket") == "B L IH K IH T"
    assert pronunciations("zorp-on") == ["Z AO R P AA N"]
