# Benchmark programs: they measure and print, they do not pass or fail.
add_executable(fovx_bench_edges edges_bench.cpp)
target_link_libraries(fovx_bench_edges PRIVATE fovx fovx_options opencv_core opencv_imgproc opencv_imgcodecs)

add_executable(fovx_bench_simulate simulate_bench.cpp)
target_link_libraries(fovx_bench_simulate PRIVATE fovx fovx_options)
target_compile_definitions(fovx_bench_simulate PRIVATE FOVX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(fovx_bench_free_marking free_marking_study.cpp)
target_link_libraries(fovx_bench_free_marking PRIVATE fovx fovx_options)
target_compile_definitions(fovx_bench_free_marking PRIVATE FOVX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(fovx_bench_scan_dat scan_dat_bench.cpp)
target_link_libraries(fovx_bench_scan_dat PRIVATE fovx fovx_options)

add_executable(fovx_bench_calibration calibration_study.cpp)
target_link_libraries(fovx_bench_calibration PRIVATE fovx fovx_options)

add_executable(fovx_bench_edge_hits edge_hits.cpp)
target_link_libraries(fovx_bench_edge_hits PRIVATE fovx fovx_options)
target_compile_definitions(fovx_bench_edge_hits PRIVATE FOVX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(fovx_bench_fuse fuse_bench.cpp)
target_link_libraries(fovx_bench_fuse PRIVATE fovx fovx_options opencv_core opencv_imgcodecs)

add_executable(fovx_bench_sculpting sculpting_study.cpp)
target_link_libraries(fovx_bench_sculpting PRIVATE fovx fovx_options opencv_core opencv_imgcodecs)
target_compile_definitions(fovx_bench_sculpting PRIVATE FOVX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(fovx_bench_fused_map fused_map_bench.cpp)
target_link_libraries(fovx_bench_fused_map PRIVATE fovx fovx_options opencv_core opencv_imgcodecs)
target_compile_definitions(fovx_bench_fused_map PRIVATE FOVX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
