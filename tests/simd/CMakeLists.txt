# Tests of the simd area.
