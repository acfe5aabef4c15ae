# Tests of the raster area.
