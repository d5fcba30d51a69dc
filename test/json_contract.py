"""The keys of the recovery JSON object (docs/design.md, "JSON contract"), for the tests of
``mpv recover --json`` and the node's ``~/query`` response."""

RECOVERY_JSON_FIELDS = frozenset(
    {
        "scenario",
        "robot",
        "urdf",
        "resolution",
        "joint_names",
        "locked",
        "limits",
        "initial_joint_names",
        "initial_path",
        "path",
        "obstacles",
        "method",
        "reason",
        "cost",
        "reconfigurations",
        "nodes",
        "ranked_paths",
        "valid_paths",
        "time_s",
        "rank_time_s",
        "checks",
        "mpv_bound",
        "feasible",
        "deviation",
        "frechet",
        "kept_fraction",
        "violated_stretches",
        "violated_states",
        "candidates",
        "margin",
        "shortcuts",
        "shortcut_time_s",
    }
)
