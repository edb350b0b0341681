# Benchmarks (Google Benchmark); peers (Chipmunk2D, Box2D) are optional.
