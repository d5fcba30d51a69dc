"""The MPV method: the PRM roadmap (:mod:`.roadmap`, its graph arrays :mod:`.graph` and
:mod:`.shortest_paths`), the topology of C-free and its critical points
(:mod:`.topology`), coarsely diverse paths (:mod:`.diverse`), their ranking
(:mod:`.ranking`, Algorithm 1) and its shortening (:mod:`.path_shortening` over
:mod:`.shortcuts` and :mod:`.vertex_reduction`), path distances (:mod:`.distances`),
recovery after a change (:mod:`.recovery`, Algorithm 2), the planner that holds them
(:mod:`.planner`, its :mod:`.rank_result` and :mod:`.ranking_file`), time
parameterisation (:mod:`.trajectory`) and path metrics (:mod:`.metrics`)."""
