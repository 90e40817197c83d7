"""Teaching studies: many lessons, teachers, conditions and seeds, run headless in parallel.

A study file (:mod:`leo.studies.study`) names lessons, conditions and seeds; its cells are their
product. The runner (:mod:`leo.studies.runner`) runs them on local worker processes or a Ray
cluster and stores one row per session and per trial in SQLite (:mod:`leo.studies.store`);
:mod:`leo.studies.plots` draws the results. This package's ``__init__`` imports nothing, so a
worker process can set up its environment before MuJoCo is loaded.
"""
