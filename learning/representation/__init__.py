"""How a task is represented (paper, sections IV-A and IV-B), over what the robot gives and takes.

The world as object beliefs (:mod:`~learning.representation.world`), the primitive actions the
robot carries out (:mod:`~learning.representation.action`), goals
(:mod:`~learning.representation.goal`) and a task's executables
(:mod:`~learning.representation.executable`). The floor of ``learning/``: it imports only
:mod:`learning.errors` below it.
"""
