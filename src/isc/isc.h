#pragma once
// isc's public API in one header: `#include <isc/isc.h>`, then link isc::isc
// (CMake: find_package(isc CONFIG REQUIRED)). Each header below states its
// own shapes and conventions; exceptions are in isc/core/exceptions.h. Every
// header installed under include/isc/ is listed here (src/CMakeLists.txt
// checks it at configure time).

#include "isc/classify/classify.h"
#include "isc/classify/matching.h"
#include "isc/classify/template_bank.h"
#include "isc/core/atomic_file.h"
#include "isc/core/enum_table.h"
#include "isc/core/exceptions.h"
#include "isc/core/input_file.h"
#include "isc/core/mesh.h"
#include "isc/core/parallel.h"
#include "isc/core/version.h"
#include "isc/correspondence/assignment.h"
#include "isc/correspondence/correspondence.h"
#include "isc/correspondence/evaluation.h"
#include "isc/descriptor/chart.h"
#include "isc/descriptor/descriptor.h"
#include "isc/descriptor/descriptor_cache.h"
#include "isc/descriptor/descriptor_io.h"
#include "isc/descriptor/descriptor_options.h"
#include "isc/geodesic/geodesic.h"
#include "isc/geodesic/sampling.h"
#include "isc/io/manifest.h"
#include "isc/io/mesh_io.h"
#include "isc/mesh/intake.h"
#include "isc/mesh/mesh_check.h"
#include "isc/mesh/resample.h"
#include "isc/report/colormap.h"
#include "isc/report/curve_plot.h"
#include "isc/report/plot.h"
#include "isc/report/png.h"
#include "isc/spectral/hks.h"
#include "isc/spectral/laplacian.h"
#include "isc/spectral/spectrum.h"
