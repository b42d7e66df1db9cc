"""The base layer, importable from every package: process set-up, atomic writes and provenance
(``runtime``), the keys of the dataset files that study and learning share (``keys``), and the
module closure behind the rules' ``code`` params (``closure``).

It imports nothing of the library outside ``base``.
"""
