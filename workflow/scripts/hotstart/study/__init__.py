"""Study: the paper's protocol and the evidence around it (paper Sec. IV-A, V).

``config`` and ``fleet`` (the validated config and the machines), ``split`` (training and
validation pairs), ``pairs`` (one machine-task pair from config to run record), ``runfile``
(run files), ``dataset`` (the benchmark dataset), ``predict`` (every method's hot starts),
``baselines`` (the starts without learning), ``table1`` and ``diagnostics`` (Table I and why),
``evidence``, ``diagnosis`` and ``fidelity`` (intervals over splits, the hybrid starts, the label
check) and ``figures``.

It may import ``control``, ``learning`` and ``base``.
"""
