# ruff: noqa: RUF001  (the IPA symbols of espeak-ng are meant, not look-alikes of ASCII)
"""Pronunciations in the acoustic model's phones (CMU ARPAbet, no stress) for any word Leo hears.

A dictionary word is looked up in the CMU dictionary PocketSphinx ships with its model (all its
variants: "a" is both AH and EY). A task name of several words ("buttons-on") is the words one
after the other. Anything else (a made-up task name, "zorp-on", a label) is read by espeak-ng's
letter-to-sound rules (``espeak-ng -q --ipa=3``, which joins the letters of one phoneme with a
zero-width joiner) and its IPA phonemes mapped onto ARPAbet by :data:`IPA_TO_CMU`.
"""

from __future__ import annotations

import functools
import re
import shutil
import subprocess
from collections.abc import Iterator
from pathlib import Path

from pocketsphinx import get_model_path

from leo.errors import LeoError

DICTIONARY = Path(get_model_path()) / "en-us" / "cmudict-en-us.dict"
"""The CMU pronouncing dictionary shipped in the pocketsphinx wheel."""

IPA_TO_CMU: dict[str, str] = {
    # vowels and diphthongs (espeak-ng's en-us phonemes in IPA)
    "ɑ": "AA", "ɑː": "AA", "ɒ": "AA", "a": "AA", "æ": "AE", "ʌ": "AH", "ə": "AH", "ɐ": "AH",
    "ɚ": "ER", "ɝ": "ER", "ɜ": "ER", "ɜː": "ER", "ɔ": "AO", "ɔː": "AO", "aʊ": "AW", "aɪ": "AY",
    "ɛ": "EH", "e": "EH", "eɪ": "EY", "ɪ": "IH", "ᵻ": "IH", "i": "IY", "iː": "IY", "oʊ": "OW",
    "o": "OW", "oː": "OW", "ɔɪ": "OY", "ʊ": "UH", "u": "UW", "uː": "UW",
    "oːɹ": "AO R", "ɔːɹ": "AO R", "ɑːɹ": "AA R", "ɛɹ": "EH R", "ɪɹ": "IH R", "ʊɹ": "UH R",
    "aɪɚ": "AY ER", "aʊɚ": "AW ER", "iə": "IY AH",
    # consonants
    "b": "B", "tʃ": "CH", "d": "D", "ð": "DH", "f": "F", "ɡ": "G", "g": "G", "h": "HH",
    "dʒ": "JH", "k": "K", "x": "K", "l": "L", "ɫ": "L", "m": "M", "n": "N", "ŋ": "NG", "p": "P",
    "ɹ": "R", "r": "R", "s": "S", "ʃ": "SH", "t": "T", "ʔ": "T", "ɾ": "T", "θ": "TH", "v": "V",
    "w": "W", "j": "Y", "z": "Z", "ʒ": "ZH", "n̩": "AH N", "l̩": "AH L", "m̩": "AH M",
}
"""espeak-ng's IPA phonemes (stress marks removed) as CMU phones."""
_JOINER = "\u200d"
_MODIFIERS = frozenset("ː\u0329")  # length, syllabic
_IGNORED = frozenset("ˈˌ-_ .,'\u0361")


class PronunciationError(LeoError):
    """A word that cannot be given a pronunciation (espeak-ng missing, or phonemes unknown)."""


def pronunciations(word: str) -> list[str]:
    """Every pronunciation of a word (lower case, hyphens between words), as phone strings."""
    parts = word.lower().split("-")
    if len(parts) > 1:
        return [" ".join(pronunciations(part)[0] for part in parts)]
    known = _cmudict().get(word.lower())
    return list(known) if known else [letter_to_sound(word)]


def letter_to_sound(word: str) -> str:
    """A word's pronunciation by espeak-ng's letter-to-sound rules, as CMU phones."""
    return " ".join(_cmu_phones(_espeak_ipa(word.lower()), word))


def known(word: str) -> bool:
    """Whether the CMU dictionary has the word itself."""
    return word.lower() in _cmudict()


@functools.lru_cache(maxsize=1)
def _cmudict() -> dict[str, tuple[str, ...]]:
    """The CMU dictionary: word -> its pronunciations, variants ``word(2)`` merged in order."""
    entries: dict[str, list[str]] = {}
    for line in DICTIONARY.read_text(encoding="utf-8").splitlines():
        head, _, phones = line.partition(" ")
        word = re.sub(r"\(\d+\)$", "", head)
        entries.setdefault(word, []).append(phones.split("#")[0].strip())
    return {word: tuple(phones) for word, phones in entries.items()}


@functools.lru_cache(maxsize=256)
def _espeak_ipa(word: str) -> str:
    program = shutil.which("espeak-ng")
    if program is None:
        raise PronunciationError(f"{word!r} is not in the CMU dictionary, and espeak-ng (Debian "
                                 "package espeak-ng) is not installed to read it")
    done = subprocess.run([program, "-v", "en-us", "-q", "--ipa=3", word], capture_output=True,
                          check=False)
    if done.returncode != 0:
        raise PronunciationError(f"espeak-ng could not read {word!r}: {done.stderr.decode()}")
    return done.stdout.decode("utf-8").strip()


def _cmu_phones(ipa: str, word: str) -> Iterator[str]:
    for phoneme in _phonemes(ipa):
        if phoneme in IPA_TO_CMU:
            yield IPA_TO_CMU[phoneme]
            continue
        for symbol in phoneme:  # a joined group without a table entry: its letters one by one
            if symbol not in IPA_TO_CMU:
                raise PronunciationError(f"{word!r}: espeak-ng phoneme {symbol!r} of {ipa!r} "
                                         "has no CMU phone")
            yield IPA_TO_CMU[symbol]


def _phonemes(ipa: str) -> Iterator[str]:
    """espeak-ng's IPA split into phonemes: joined letters together, length marks kept."""
    current = ""
    joined = False
    for symbol in ipa:
        if symbol in _IGNORED:
            if current:
                yield current
            current, joined = "", False
        elif symbol == _JOINER:
            joined = True
        elif symbol in _MODIFIERS or joined:
            current += symbol
            joined = False
        else:
            if current:
                yield current
            current = symbol
    if current:
        yield current
