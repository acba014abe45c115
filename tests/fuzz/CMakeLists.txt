# The libFuzzer harnesses (tests/fuzz/README.md), built by `tools/build fuzz` with clang. Each one is
# also a ctest that fuzzes for FOVX_FUZZ_SECONDS from its seed corpus in fixtures/fuzz/.
set(FOVX_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under ctest")
set(FOVX_FUZZ_TARGETS dataset_manifest dataset_scans dataset_navigation dataset_frames dataset_image dataset_truth
                      scenario vectors eval bt bag)

add_library(fovx_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(fovx_fuzz_support PUBLIC fovx PRIVATE fovx_options)
target_compile_definitions(fovx_fuzz_support PRIVATE FOVX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(target IN LISTS FOVX_FUZZ_TARGETS)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE fovx_fuzz_support fovx_options)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  if(target STREQUAL "bag")
    target_link_libraries(fuzz_${target} PRIVATE fovx_rosbag)
  endif()
  add_test(NAME fuzz_${target}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/short_run.sh $<TARGET_FILE:fuzz_${target}>
                   ${PROJECT_SOURCE_DIR}/fixtures/fuzz/${target} ${FOVX_FUZZ_SECONDS}
                   ${CMAKE_BINARY_DIR}/fuzz-artifacts/${target})
endforeach()
