"""Leo's eyes: beliefs and the teacher's pointing read from what Leo's eye camera sees.

``camera`` renders the ``leo_eye`` view with depth and turns pixels into world points;
``segment`` finds the toys and the teacher's skin by colour in CIELAB; ``percepts`` names a
toy's colour, place and LED state; ``pointing`` turns the teacher's forearm into a 3-D ray and
finds its referent; ``beliefs`` merges percepts by location over time; ``vision`` is the
perception Leo's agent uses with ``--perception vision``.
"""
