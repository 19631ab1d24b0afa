# test_spectra_reference reads the gzip-compressed PEER NGA-West2 flatfile excerpt from ../shared.
find_package(ZLIB REQUIRED)
target_link_libraries(test_spectra_reference PRIVATE ZLIB::ZLIB)
