# Benchmark programs: they measure and print, they do not pass or fail.
add_executable(fovx_bench_edges edges_bench.cpp)
target_link_libraries(fovx_bench_edges PRIVATE fovx fovx_options opencv_core opencv_imgproc opencv_imgcodecs)
