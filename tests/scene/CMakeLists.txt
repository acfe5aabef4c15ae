# Tests of the scene area.
