"""The paper's Q-learning baseline (section V-B): Table II on the abstract toggle model
(:mod:`~learning.qlearning.baseline`) and the same learner in the loop, behind the learner
protocol (:mod:`~learning.qlearning.qlearner`)."""
