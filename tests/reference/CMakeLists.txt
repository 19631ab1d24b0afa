# test_spectra_reference reads the gzip-compressed PEER NGA-West2 flatfile excerpt (data/records/chinohills2008_peer_ngawest2/).
find_package(ZLIB REQUIRED)
target_link_libraries(test_spectra_reference PRIVATE ZLIB::ZLIB)
