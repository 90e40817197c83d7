"""Task hypotheses: what one is, how an example expands into them, and how one is chosen.

A hypothesis (:mod:`~learning.hypotheses.hypothesis`), the paper's expansion of an example
(:mod:`~learning.hypotheses.expansion`, section IV-C) and its Bayesian choice
(:mod:`~learning.hypotheses.choice`); the default learner's literal hypothesis
(:mod:`~learning.hypotheses.literal`) and its hypothesis space summed block by block
(:mod:`~learning.hypotheses.space`).
"""
