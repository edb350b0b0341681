# `meko bench` through the real meko and meko-bench executables (bench/).
meko_add_module_tests(bench LIBS nlohmann_json::nlohmann_json)
add_dependencies(meko_bench_tests meko meko-bench)
target_compile_definitions(meko_bench_tests PRIVATE MEKO_CLI="$<TARGET_FILE:meko>")
target_compile_definitions(meko_bench_tests PRIVATE MEKO_BENCH_PEERS_BUILT=$<TARGET_EXISTS:meko-bench-peers>)
