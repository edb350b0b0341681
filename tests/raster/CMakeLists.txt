# Rasteriser tests: coverage against a supersampling oracle, PNG round trips, golden images.
find_package(ZLIB REQUIRED)
meko_add_module_tests(raster LIBS meko::raster meko::runtime_internal ZLIB::ZLIB)
