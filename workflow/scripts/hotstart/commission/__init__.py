"""Commissioning a machine of one's own with the study's answer, rig in the loop.

The procedure the study measures best, as files in and files out around a user's rig: the
burner run's input, the machine read from its measured burner run (``identified``'s fit), the
first trial from the twin start (or the identified start, or the benchmark), then one ILC step
per measured trial until the convergence rule holds. ``files``: the CSV and JSON formats and
their checks; ``solvers``: the compiled solvers and rollouts, built on first use and cached;
``procedure``: the Python API; ``cli``: the ``hotstart`` command over it.

Imports: commission sits on top and may use every layer (base, control, learning, study); no
layer imports it.
"""
