"""Peer planners run side by side with ours in the benchmarks (issue 12).

``peers.mplib_peer``: mplib 0.2.1 (OMPL RRT-Connect + FCL) in a persistent subprocess of its own venv
``.venv-peer`` (``bash bench/peers/setup_peer.sh``), with our collision rule (self pairs, hand-held
contact, static base). Import with ``bench/`` on ``sys.path``, as ``bench/mbm.py`` runs::

    from peers.mplib_peer import PeerProblem, PeerResult, solve

Nothing is imported here, so ``import peers`` is free; the submodule imports ``gmmgrasp``.
"""
