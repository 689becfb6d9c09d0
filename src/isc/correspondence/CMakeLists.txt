# Point-to-point correspondence: assignment, chi-squared costs, geodesic error.
isc_library(correspondence SOURCES assignment.cpp correspondence.cpp
            DEPS isc_core isc_descriptor isc_geodesic opencv_core)
