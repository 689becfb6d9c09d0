# OpenCV for isc: the imported targets opencv_core and opencv_imgproc.
#
# OpenCV's own CMake package (OpenCVConfig.cmake) comes with Debian's
# libopencv-dev meta-package, which also pulls in VTK, Qt, GDAL, FFmpeg and
# more. isc needs only the core and imgproc modules, whose split packages
# (libopencv-core-dev, libopencv-imgproc-dev) ship headers and libraries but
# no CMake package. So: OpenCV's package when it is there, else the same
# target names made from the headers and libraries. Used by isc's own build
# and by the installed isc-config.cmake.

if(NOT TARGET opencv_core)
  find_package(OpenCV 4 QUIET CONFIG COMPONENTS core imgproc)
  if(NOT OpenCV_FOUND)
    find_path(ISC_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4
              DOC "Folder holding opencv2/core.hpp")
    find_library(ISC_OPENCV_CORE_LIBRARY opencv_core DOC "OpenCV's core module")
    find_library(ISC_OPENCV_IMGPROC_LIBRARY opencv_imgproc DOC "OpenCV's imgproc module")
    if(NOT ISC_OPENCV_INCLUDE_DIR OR NOT ISC_OPENCV_CORE_LIBRARY OR NOT ISC_OPENCV_IMGPROC_LIBRARY)
      message(FATAL_ERROR "isc needs OpenCV's core and imgproc modules "
                          "(Debian: libopencv-core-dev libopencv-imgproc-dev)")
    endif()
    add_library(opencv_core SHARED IMPORTED)
    set_target_properties(opencv_core PROPERTIES IMPORTED_LOCATION "${ISC_OPENCV_CORE_LIBRARY}"
                                                 INTERFACE_INCLUDE_DIRECTORIES "${ISC_OPENCV_INCLUDE_DIR}")
    add_library(opencv_imgproc SHARED IMPORTED)
    set_target_properties(opencv_imgproc PROPERTIES IMPORTED_LOCATION "${ISC_OPENCV_IMGPROC_LIBRARY}"
                                                    INTERFACE_LINK_LIBRARIES opencv_core)
  endif()
endif()
