#pragma once
// isc's public API in one header: `#include <isc/isc.h>`, then link isc::isc
// (CMake: find_package(isc CONFIG REQUIRED)). Each header below states its
// own shapes and conventions; exceptions are in isc/exceptions.h. Every
// header installed under include/isc/ is listed here (src/CMakeLists.txt
// checks it at configure time).

#include "isc/assignment.h"
#include "isc/atomic_file.h"
#include "isc/chart.h"
#include "isc/classify.h"
#include "isc/colormap.h"
#include "isc/correspondence.h"
#include "isc/curve_plot.h"
#include "isc/descriptor.h"
#include "isc/descriptor_cache.h"
#include "isc/descriptor_io.h"
#include "isc/exceptions.h"
#include "isc/geodesic.h"
#include "isc/hks.h"
#include "isc/input_file.h"
#include "isc/laplacian.h"
#include "isc/manifest.h"
#include "isc/matching.h"
#include "isc/mesh.h"
#include "isc/mesh_check.h"
#include "isc/mesh_io.h"
#include "isc/parallel.h"
#include "isc/plot.h"
#include "isc/png.h"
#include "isc/resample.h"
#include "isc/sampling.h"
#include "isc/spectrum.h"
#include "isc/template_bank.h"
#include "isc/version.h"
