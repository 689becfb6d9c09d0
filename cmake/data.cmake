# Test and benchmark data, unpacked into the build tree at configure time
# (never into the source tree, never committed).
#
#   ISC_SHARED_DATA_DIR  where the shared archives live (default ../shared/data)
#   ISC_DATA_DIR         ${CMAKE_BINARY_DIR}/data, holding
#       shrec07-dev/ SHREC 2007 Watertight subset   (if the archive exists)
#       tosca-dev/   TOSCA poses subset              (if the archive exists)
#       cgal/      meshes of Debian's libcgal-demo (man.off, bear.off, ...)

set(ISC_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder with shrec07-dev.tar.xz and tosca-dev.tar.xz")
set(ISC_DATA_DIR "${CMAKE_BINARY_DIR}/data")
file(MAKE_DIRECTORY "${ISC_DATA_DIR}")

function(isc_unpack archive folder)
  set(src "${ISC_SHARED_DATA_DIR}/${archive}")
  if(NOT EXISTS "${src}")
    message(STATUS "isc data: ${src} not found; tests that need ${folder} will skip")
    return()
  endif()
  set(stamp "${ISC_DATA_DIR}/.${folder}.stamp")
  if(EXISTS "${stamp}" AND NOT "${src}" IS_NEWER_THAN "${stamp}")
    return()
  endif()
  message(STATUS "isc data: unpacking ${archive}")
  file(ARCHIVE_EXTRACT INPUT "${src}" DESTINATION "${ISC_DATA_DIR}")
  file(TOUCH "${stamp}")
endfunction()

isc_unpack(shrec07-dev.tar.xz shrec07-dev)
isc_unpack(tosca-dev.tar.xz tosca-dev)

# libcgal-demo ships its sample meshes inside data.tar.gz (the path moved
# between package versions, so look in both places).
set(_cgal_data "")
foreach(candidate /usr/share/doc/libcgal-demo/data.tar.gz /usr/share/doc/libcgal-dev/data.tar.gz)
  if(EXISTS "${candidate}")
    set(_cgal_data "${candidate}")
    break()
  endif()
endforeach()
if(_cgal_data)
  if(NOT EXISTS "${ISC_DATA_DIR}/cgal/man.off")
    message(STATUS "isc data: unpacking CGAL demo meshes from ${_cgal_data}")
    set(_tmp "${ISC_DATA_DIR}/.cgal-tmp")
    file(ARCHIVE_EXTRACT INPUT "${_cgal_data}" DESTINATION "${_tmp}" PATTERNS "data/meshes/*.off")
    file(MAKE_DIRECTORY "${ISC_DATA_DIR}/cgal")
    file(GLOB _meshes "${_tmp}/data/meshes/*.off")
    file(COPY ${_meshes} DESTINATION "${ISC_DATA_DIR}/cgal")
    file(REMOVE_RECURSE "${_tmp}")
  endif()
else()
  message(STATUS "isc data: libcgal-demo not installed; tests that need its meshes will skip")
endif()
