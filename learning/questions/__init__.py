"""The default learner's questions: what one is, which to ask, and what an answer says.

A question and the teacher's reply (:mod:`~learning.questions.question`), the choice of the
question worth asking in a world (:mod:`~learning.questions.asking`), and an answer as evidence
about the task (:mod:`~learning.questions.answers`).
"""
