"""Control: the plant, the model and the two-step ILC (paper Sec. II-A, III, Appendix).

``model`` (P-hat, Eq. 11-12), ``tasks`` (tasks and tau = M p, Eq. 9-10), ``ocp`` (the control
and model correction steps, Eq. 2-6), ``drive_ocp`` (the control step on a model with the
drive's lag and delay), ``plant`` (the simulated machines, Sec. III-C), ``identification`` (a
machine's parameters fitted to one run) and ``sensitivity`` (that run's exact derivatives by the
parameters), ``codegen`` (compiling the generated C code) and ``ilc`` (the ILC loop, Eq. 7-8 and
the convergence rule).

It may import ``base``; nothing of ``learning`` or ``study``.
"""
