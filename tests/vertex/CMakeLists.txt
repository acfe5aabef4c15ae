# Tests of the vertex area.
