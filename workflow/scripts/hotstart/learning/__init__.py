"""Learning: the hot-start models and the data they learn from (paper Sec. IV-B, IV-C).

``forest`` (the direct approach), ``burner`` (a machine's burner run), ``simulator`` (the
randomized simulated set), ``network`` (the two-legged network of Fig. 7), ``burner_data`` and
``training`` (the training sets: simulated shards, real burner runs, converged labels).

It may import ``control`` and ``base``; nothing of ``study``.
"""
