"""The planning problem: the robot (:mod:`.robot`, its URDF tree :mod:`.urdf`), its
configuration space with locks and limits (:mod:`.cspace`), the obstacle world
(:mod:`.world`), the changes a fault or a perception update makes (:mod:`.changes`),
scenario files (:mod:`.scenario`), settings (:mod:`.settings`), bundled data
(:mod:`.resources`) and the exceptions (:mod:`.errors`)."""
