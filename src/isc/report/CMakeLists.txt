# Pictures: colour maps, PNG files, descriptor pictures, bar charts, heat maps
# and line charts.
isc_library(report SOURCES colormap.cpp png.cpp descriptor_png.cpp plot.cpp curve_plot.cpp DEPS isc_core opencv_core opencv_imgproc)
target_link_libraries(isc_report PRIVATE PNG::PNG)
# Out of the stage's unity source (src/CMakeLists.txt): its colours and
# sizes are named as plot.cpp's are.
set_source_files_properties(curve_plot.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
