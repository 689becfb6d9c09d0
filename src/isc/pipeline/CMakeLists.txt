# The top stage: what a run of many meshes does from end to end (describing
# a batch, conforming to a bank, choosing how to score, the match-evaluation
# protocol, checking outputs against inputs), reporting its progress through
# callbacks, so that the front ends (the isc tool, the Python module) only
# parse, call and print. Builds on every other stage; none builds on it.
isc_library(pipeline SOURCES progress.cpp describe_batch.cpp bank_conformance.cpp scoring.cpp output_check.cpp
            match_evaluation.cpp bank_assembly.cpp
            DEPS isc_core isc_io isc_mesh isc_descriptor isc_correspondence isc_classify opencv_core)
