"""Library of the hot-starting study (Willems et al., CCTA 2022), in three layers on a base.

- ``control``: the slider-crank model P-hat, the tasks and the input parametrization, the
  simulated machines, the two optimization steps and the ILC loop (Sec. II-A, III, Appendix).
- ``learning``: the hot-start models and their data: the forests of the direct approach, the
  burner run, the randomized simulator and the two-legged network (Sec. IV-B, IV-C).
- ``study``: the paper's protocol on top of both: config, fleet, split, the ILC run of a pair,
  run files, the dataset, predictions, Table I, diagnostics, the evidence and the figures
  (Sec. IV-A, V).
- ``commission``: the study's answer for a machine of one's own, rig in the loop: the Python API
  and the ``hotstart`` command (burner run, reading, start, ILC steps, a simulated rig).
- ``base``: what every layer may use: process set-up, atomic writes, provenance, shared keys.

Imports go one way: control uses base; learning uses control and base; study uses those three;
commission uses all.
``tests/test_architecture.py`` checks every import, lazy ones included.
"""
