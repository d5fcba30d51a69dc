"""The planners MPV is compared with: OMPL's planners through one bridge
(:mod:`mpv_planner.ompl.bridge`) and a LazyPRM* of our own, behind one interface (:mod:`.planners`)."""
