"""The MPV method: the PRM roadmap (:mod:`.roadmap`, :mod:`.graph`), the topology of
C-free and its critical points (:mod:`.topology`), coarsely diverse paths
(:mod:`.diverse`), their ranking (:mod:`.ranking`, Algorithm 1), recovery after a change
(:mod:`.recovery`, Algorithm 2), the planner that holds them (:mod:`.planner`), time
parameterisation (:mod:`.trajectory`) and path metrics (:mod:`.metrics`)."""
