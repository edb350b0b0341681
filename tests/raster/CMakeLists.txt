# Rasteriser tests: coverage against a supersampling oracle, PNG round trips, golden images.
meko_add_module_tests(raster LIBS meko::raster meko::runtime_internal)
