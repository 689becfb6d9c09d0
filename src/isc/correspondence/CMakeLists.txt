# Point-to-point correspondence: per-point descriptors matched by the
# chi-squared point cost (descriptor/point_cost.h), geodesic error, and its
# evaluation on classes that share their vertex numbering.
isc_library(correspondence SOURCES correspondence.cpp dense_map.cpp evaluation.cpp
            DEPS isc_core isc_io isc_mesh isc_descriptor isc_geodesic isc_fmap opencv_core)
