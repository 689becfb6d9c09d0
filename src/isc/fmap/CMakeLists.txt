# Functional maps: a mesh's Laplacian basis at unit area, probe functions and
# the operators compared between shapes, the map that best preserves them,
# and ZoomOut's refinement into a pointwise map.
isc_library(fmap SOURCES spectral_shape.cpp operators.cpp functional_map.cpp zoomout.cpp DEPS isc_core isc_spectral)
