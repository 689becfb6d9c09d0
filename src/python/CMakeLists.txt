# The Python package `isc` (README, "Python"): the compiled module isc/_isc
# (pybind11, linking the static parts of the library) beside the package's
# Python files, laid out in the build tree as python/isc/ so that
# PYTHONPATH=build/python imports it, and installed into the prefix's
# Python path (ISC_PYTHON_INSTALL_DIR).

pybind11_add_module(_isc MODULE NO_EXTRAS module.cpp arguments.cpp describing.cpp batch.cpp interrupts.cpp)
target_link_libraries(_isc PRIVATE isc::isc isc_warnings)
# One unity source: each file parses pybind11, NumPy's and the library's headers,
# most of its compile time.
set_target_properties(_isc PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
set(ISC_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/isc)
set_target_properties(_isc PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ISC_PYTHON_PACKAGE_DIR})

# The package's Python files, copied (configure_file reruns CMake when one
# changes). _layout.py says where the shipped banks are, relative to the
# package: in the build tree share/isc/templates beside python/, and in an
# install the same folder of the prefix.
include(GNUInstallDirs)
# Where Debian's python3 looks: /usr/lib/python3/dist-packages for the
# system's packages, PREFIX/lib/python3.X/dist-packages for any other prefix
# (/usr/local by default).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_python_dir lib/python3/dist-packages)
else()
  set(_python_dir lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(ISC_PYTHON_INSTALL_DIR ${_python_dir} CACHE STRING
    "Where cmake --install puts the Python package isc, relative to the prefix")
foreach(file __init__.py dask.py)
  configure_file(isc/${file} ${ISC_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()
file(RELATIVE_PATH _installed_templates ${CMAKE_INSTALL_PREFIX}/${ISC_PYTHON_INSTALL_DIR}/isc
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/isc/templates)
file(WRITE ${ISC_PYTHON_PACKAGE_DIR}/_layout.py
     "# Written by CMake (src/python/CMakeLists.txt): the shipped banks, relative to this package.\n"
     "TEMPLATE_FOLDERS = (\"../../share/isc/templates\", \"${_installed_templates}\")\n")

if(ISC_INSTALL)
  install(TARGETS _isc LIBRARY DESTINATION ${ISC_PYTHON_INSTALL_DIR}/isc)
  install(FILES ${ISC_PYTHON_PACKAGE_DIR}/__init__.py ${ISC_PYTHON_PACKAGE_DIR}/dask.py
                ${ISC_PYTHON_PACKAGE_DIR}/_layout.py DESTINATION ${ISC_PYTHON_INSTALL_DIR}/isc)
endif()
