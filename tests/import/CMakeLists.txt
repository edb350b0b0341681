# The importer against independent oracles: images the tests draw themselves with the raster
# library, SVG files whose shapes have known areas.
meko_add_module_tests(import LIBS meko::import meko::raster meko::meshgen)
