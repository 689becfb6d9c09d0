# Geodesic distances (CGAL's heat method and exact geodesics) and farthest-
# point sampling.
isc_library(geodesic CGAL SOURCES geodesic.cpp sampling.cpp DEPS isc_core)
if(ISC_SANITIZE MATCHES "undefined")
  # CGAL 5.5's Eigen_sparse_matrix() leaves m_is_symmetric uninitialized and
  # Heat_method_3 swaps such a member with a fresh matrix: UBSan's "load of a
  # value not valid for bool" inside std::swap, where the garbage only goes to
  # the temporary being destroyed. Runtime suppressions match the innermost
  # (inlined std::swap) frame, so the bool check is left out of this one file.
  set_source_files_properties(geodesic.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=bool)
endif()
