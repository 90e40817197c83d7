"""Leo's ears: the teacher's words as sound, heard through an offline speech recogniser.

A scripted teacher's utterance is synthesised (:mod:`leo.speech.voice`), noised at an SNR
(:mod:`leo.speech.noise`), its onset found by voice-activity detection (:mod:`leo.speech.vad`)
and its words recognised by PocketSphinx (:mod:`leo.speech.recognizer`) with a JSGF grammar
built from the dialog grammar and the session's tasks, colours and labels
(:mod:`leo.speech.grammar`, pronunciations from :mod:`leo.speech.pronounce`). The hypothesis goes
through the same :func:`leo.vocabulary.dialog.parse` as typed text. :mod:`leo.speech.ear` puts
it all in front of the agent.
"""
