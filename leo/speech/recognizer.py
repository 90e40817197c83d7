"""Offline speech recognition: PocketSphinx with the session's JSGF grammar, and a confidence.

:class:`SpeechRecognizer` holds two PocketSphinx decoders on the US-English acoustic model of
the pocketsphinx wheel. The grammar decoder (a dictionary of just the grammar's words) finds the
sentence of Leo's grammar that fits the audio best, and rebuilds its grammar when the vocabulary
grows (a task or a label learned). The phone decoder (PocketSphinx's phone loop with its
phone bigram) hears the same audio without any grammar. The **confidence** is how well the two
agree: one minus the phone edit distance between the sentence's pronunciation and the phones
heard, over the longer of the two, counted in broad phone classes (:data:`PHONE_CLASSES`: vowels,
voiced and voiceless stops, fricatives, nasals, liquids and glides), since the free phone loop
confuses neighbouring phones (IH for IY) far more often than it mistakes a vowel for a stop.
Speech outside the grammar still gets its nearest sentence from the grammar decoder, but the
phones heard do not match it.

The hypothesis goes through the same :func:`leo.vocabulary.dialog.parse` as typed text.
Nothing decoded, a confidence below :attr:`Settings.min_confidence`, or a hypothesis that stops
short of a whole sentence (with no beginning that is one) is a :class:`RecognitionError`: the
hand-to-ear cue.
"""

from __future__ import annotations

import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from pocketsphinx import Decoder, get_model_path

from leo.speech.audio import RATE, Audio
from leo.speech.grammar import Vocabulary, jsgf
from leo.speech.pronounce import pronunciations
from leo.speech.vad import onset
from leo.vocabulary.dialog import DialogAct, RecognitionError, UtteranceError, parse

MODEL = Path(get_model_path()) / "en-us"
ACOUSTIC_MODEL = MODEL / "en-us"
"""The US-English acoustic model shipped in the pocketsphinx wheel."""
PHONE_MODEL = MODEL / "en-us-phone.lm.bin"
"""Its phone bigram, for the phone decoder."""
SEARCH = "leo"
_CLASS_PHONES = {
    "vowel": "AA AE AH AO AW AY EH ER EY IH IY OW OY UH UW",
    "voiced stop": "B D G",
    "voiceless stop": "P T K",
    "fricative": "F TH S SH HH V DH Z ZH CH JH",
    "nasal": "M N NG",
    "liquid or glide": "L R W Y",
}
PHONE_CLASSES: dict[str, str] = {phone: name for name, phones in _CLASS_PHONES.items()
                                 for phone in phones.split()}
"""The broad class of each phone, in which the confidence compares phone strings."""
_NOT_PHONES = frozenset({"SIL", "<s>", "</s>", "<sil>", "+NSN+", "+SPN+"})


@dataclass(frozen=True)
class Settings:
    """The decoders' knobs (the measured choices of docs/speech.md)."""

    min_confidence: float = 0.4
    """Below this agreement between the sentence and the phones heard, nothing is heard."""
    lw: float = 6.5
    """The grammar decoder's language weight."""
    beam: float = 1e-30
    """The grammar decoder's beams: the width of the search (narrower is faster)."""
    wbeam: float = 1e-20
    phone_beam: float = 1e-20
    """The phone decoder's beams."""
    phone_lw: float = 2.0
    """The phone decoder's weight of its phone bigram."""


@dataclass(frozen=True)
class Hearing:
    """What the recogniser made of one utterance."""

    hypothesis: str
    """The grammar decoder's words ("" when nothing was decoded)."""
    phones: str
    """The phones the phone decoder heard."""
    confidence: float
    """Agreement of the hypothesis's pronunciation with the phones heard (0 to 1)."""
    act: DialogAct | None
    error: UtteranceError | None
    onset: float | None
    """Seconds from the clip's start to the detected start of speech (None: no speech found)."""
    duration: float
    """The clip's length (s)."""
    decode_seconds: float
    """Wall time the decoding took."""


class SpeechRecognizer:
    """PocketSphinx over Leo's grammar for one vocabulary at a time, with a confidence."""

    def __init__(self, vocabulary: Vocabulary | None = None, settings: Settings | None = None
                 ) -> None:
        self.settings = settings or Settings()
        self._vocabulary: Vocabulary | None = None
        self._pronounced: dict[str, list[str]] = {}
        vocabulary = vocabulary or Vocabulary()
        self._decoder = self._grammar_decoder(vocabulary)
        s = self.settings
        self._phones = Decoder(hmm=str(ACOUSTIC_MODEL), allphone=str(PHONE_MODEL), samprate=RATE,
                               lw=s.phone_lw, beam=s.phone_beam, pbeam=s.phone_beam,
                               logfn="/dev/null")
        self.use(vocabulary)

    @property
    def vocabulary(self) -> Vocabulary:
        assert self._vocabulary is not None
        return self._vocabulary

    def use(self, vocabulary: Vocabulary) -> None:
        """Decode with the grammar of ``vocabulary`` from now on (rebuilt only if it changed)."""
        if vocabulary == self._vocabulary:
            return
        for word in sorted(vocabulary.words() - self._pronounced.keys()):
            self._pronounced[word] = pronunciations(word)
            for index, phones in enumerate(self._pronounced[word]):
                self._decoder.add_word(_variant(word, index), phones, False)
        self._decoder.add_jsgf_string(SEARCH, jsgf(vocabulary))
        self._decoder.activate_search(SEARCH)
        self._vocabulary = vocabulary

    def recognise(self, audio: Audio, said: str = "") -> Hearing:
        """Decode one utterance; ``said`` (the words meant, if known) names it in an error."""
        start = time.perf_counter()
        words = _decode(self._decoder, audio)
        phones = [p for p in _decode(self._phones, audio) if p not in _NOT_PHONES]
        decoded = time.perf_counter() - start
        words = _sentence([word for word in words if not _filler(word)])
        hypothesis = " ".join(_base(word) for word in words)
        spoken = [phone for word in words
                  for phone in self._pronounced[_base(word)][_index(word)].split()]
        confidence = _agreement(spoken, phones)
        act: DialogAct | None = None
        error: UtteranceError | None = None
        name = said or hypothesis
        if not hypothesis:
            error = RecognitionError(name, "speech recognition heard no words")
        elif confidence < self.settings.min_confidence:
            error = RecognitionError(name, f"speech recognition was unsure ({hypothesis!r}, "
                                     f"confidence {confidence:.2f})")
        else:
            try:
                act = parse(hypothesis)
            except UtteranceError:
                error = RecognitionError(name, f"speech recognition heard only {hypothesis!r}")
        return Hearing(hypothesis, " ".join(phones), confidence, act, error, onset(audio),
                       audio.duration, decoded)

    def _grammar_decoder(self, vocabulary: Vocabulary) -> Decoder:
        words = sorted(vocabulary.words())
        self._pronounced = {word: pronunciations(word) for word in words}
        entries = [f"{_variant(word, i)} {phones}\n"
                   for word in words for i, phones in enumerate(self._pronounced[word])]
        s = self.settings
        with tempfile.TemporaryDirectory() as folder:
            dictionary = Path(folder) / "leo.dict"
            dictionary.write_text("".join(entries), encoding="utf-8")
            return Decoder(hmm=str(ACOUSTIC_MODEL), dict=str(dictionary), samprate=RATE,
                           lw=s.lw, beam=s.beam, wbeam=s.wbeam, logfn="/dev/null")


def _decode(decoder: Decoder, audio: Audio) -> list[str]:
    """The decoded words (or phones) of one clip, best path, in order."""
    decoder.start_utt()
    decoder.process_raw(audio.pcm16(), False, True)
    decoder.end_utt()
    if decoder.hyp() is None:
        return []
    return [segment.word for segment in decoder.seg()]


def _sentence(words: list[str]) -> list[str]:
    """The words, or their longest beginning that is a whole sentence: when no path reaches the
    grammar's end, PocketSphinx gives the best partial one ("press the red button at", the
    decoder taking the last breath for the start of "at the left"). None parse: all of them."""
    for end in range(len(words), 0, -1):
        try:
            parse(" ".join(_base(word) for word in words[:end]))
        except UtteranceError:
            continue
        return words[:end]
    return words


def _agreement(expected: Sequence[str], heard: Sequence[str]) -> float:
    """1 - the edit distance of the phones' classes / the longer length (0 if nothing was
    expected)."""
    if not expected:
        return 0.0
    expected = [PHONE_CLASSES.get(phone, phone) for phone in expected]
    heard = [PHONE_CLASSES.get(phone, phone) for phone in heard]
    row = list(range(len(heard) + 1))
    for i, a in enumerate(expected, 1):
        previous, row[0] = row[:], i
        for j, b in enumerate(heard, 1):
            row[j] = min(previous[j] + 1, row[j - 1] + 1, previous[j - 1] + (a != b))
    return max(0.0, 1.0 - row[-1] / max(len(expected), len(heard)))


def _variant(word: str, index: int) -> str:
    return word if index == 0 else f"{word}({index + 1})"


def _base(word: str) -> str:
    return word.split("(")[0]


def _index(word: str) -> int:
    return int(word[word.index("(") + 1 : -1]) - 1 if word.endswith(")") else 0


def _filler(word: str) -> bool:
    return word in _NOT_PHONES or word.startswith("[") or word.startswith("+")
