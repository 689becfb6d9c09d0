# Template matching (cv::matchTemplate), template banks and classification.
isc_library(classify SOURCES matching.cpp template_bank.cpp bank_binary.cpp template_products.cpp classify.cpp distance.cpp retrieval.cpp fused_distance.cpp
            DEPS isc_core isc_io isc_descriptor opencv_core opencv_imgproc)
target_link_libraries(isc_classify PRIVATE ZLIB::ZLIB)
isc_fuzz_coverage(template_bank.cpp bank_binary.cpp)
