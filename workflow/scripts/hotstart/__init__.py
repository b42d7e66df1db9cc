"""Library of the hot-starting study: slider-crank model, plants, ILC, models and metrics.

Modules map to the paper (Willems et al., CCTA 2022): ``model`` (Appendix, Eq. 11-12),
``tasks`` (Sec. III-B/D, Eq. 9-10), ``plant`` (Sec. III-C), ``ocp`` (Sec. II-A, Eq. 2-6),
``ilc`` (Eq. 7-8 and the convergence rule).
"""
