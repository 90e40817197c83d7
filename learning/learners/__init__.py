"""The learners behind one protocol, and how a tutelage learner acts.

The :class:`~learning.learners.protocol.Learner` protocol every front end calls; the dialog the
two tutelage learners share (:mod:`~learning.learners.tutelage`), the paper's learner
(:mod:`~learning.learners.paper`), the default one (:mod:`~learning.learners.default`) and the
two by name (:mod:`~learning.learners.modes`); the focus-stack execution of a task
(:mod:`~learning.learners.execution`, section IV-D).
"""
