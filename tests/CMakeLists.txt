include(Catch)

add_executable(fovx_tests
  test_main.cpp
  geometry/rotation_test.cpp
  geometry/ros_frames_test.cpp
  geometry/printed_forms_test.cpp
  geometry/rigid_transform_test.cpp
  geometry/pose_extrapolation_test.cpp
  geometry/motion_compensation_test.cpp
  geometry/local_frame_test.cpp
  geometry/navigation_history_test.cpp
  geometry/frame_transform_test.cpp
  geometry/principal_components_test.cpp
  conformance/vector_runner_test.cpp
  trace/coverage_test.cpp
  core/atomic_file_test.cpp
  core/result_directory_test.cpp
  trace/trace_site_test.cpp
  sensors/laser_physics_test.cpp
  sensors/beam_model_test.cpp
  sensors/inverse_sensor_model_test.cpp
  sensors/camera_model_test.cpp
  sensors/distortion_test.cpp
  sensors/camera_test.cpp
  edges/filters_test.cpp
  edges/canny_test.cpp
  edges/concavity_test.cpp
  edges/lawn_finding_test.cpp
  map/occupancy_test.cpp
  map/enu_tree_test.cpp
  map/integration_test.cpp
  map/free_marking_test.cpp
  map/free_marking_approaches_test.cpp
  map/insert_ray_reference_test.cpp
  map/map_file_check_test.cpp
  map/map_view_test.cpp
  map/occupancy_map_test.cpp
  map/leaf_comparison_test.cpp
  map/map_fixtures_test.cpp
  map/mapping_work_test.cpp
  calibration/line_features_test.cpp
  calibration/extrinsic_solver_test.cpp
  calibration/laser_target_test.cpp
  calibration/image_target_test.cpp
  calibration/leg_pairing_test.cpp
  calibration/calibration_errors_test.cpp
  calibration/parameter_uncertainty_test.cpp
  fusion/edge_pixels_test.cpp
  fusion/pseudo_measurements_test.cpp
  fusion/line_subsets_test.cpp
  fusion/trapezoids_test.cpp
  fusion/laser_buffer_test.cpp
  fusion/segment_points_test.cpp
  fusion/segment_planes_test.cpp
  fusion/polygon_backprojection_test.cpp
  fusion/plane_merging_test.cpp
  fusion/snapshot_test.cpp
  fusion/laser_distance_test.cpp
  fusion/fused_integration_test.cpp
  fusion/snapshot_cell_update_test.cpp
  fusion/range_comparison_test.cpp
  fusion/significance_test.cpp
  fusion/laser_trapezoid_test.cpp
  fusion/approximated_points_test.cpp
  validation/cell_plane_cut_test.cpp
  validation/contingency_table_test.cpp
  validation/detection_measures_test.cpp
  validation/ground_plane_test.cpp
  validation/occupied_cells_test.cpp
  validation/extension_ceiling_test.cpp
  validation/validation_trees_test.cpp
  pipeline/dataset_rays_test.cpp
  pipeline/navigation_window_test.cpp
  pipeline/dataset_calibration_test.cpp
  pipeline/cylinder_cells_test.cpp
  pipeline/validation_run_test.cpp
  pipeline/frame_fusion_test.cpp
  report/line_chart_test.cpp
  report/validation_outcome_test.cpp
  core/located_json_test.cpp
  core/text_table_test.cpp
  dataset/dataset_test.cpp
  dataset/dataset_directory_test.cpp
  dataset/dataset_receivers_test.cpp
  sim/extent_findings_test.cpp
  sim/scene_test.cpp
  sim/laser_simulator_test.cpp
  sim/camera_simulator_test.cpp
  sim/trajectory_test.cpp
  sim/navigation_simulator_test.cpp
  sim/meadow_findings_test.cpp
  sim/scenario_test.cpp
  sim/simulation_test.cpp
  sim/parallel_for_test.cpp
  rosbag/bag_round_trip_test.cpp
  cli/exit_status_test.cpp
)
target_link_libraries(fovx_tests PRIVATE fovx fovx_rosbag fovx_commands fovx_options Catch2::Catch2 rapidcheck rapidcheck_catch
                                         opencv_core opencv_calib3d opencv_imgproc opencv_imgcodecs ${OCTOMAP_LIBRARIES})
target_include_directories(fovx_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fovx_tests PRIVATE FOVX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                              FOVX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The map fixtures were written by the release build; only it reproduces every log-odds bit.
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT FOVX_SANITIZE)
  target_compile_definitions(fovx_tests PRIVATE FOVX_RELEASE_ROUNDING=1)
  add_test(NAME fused_map_z30_fixture COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/fused_map_fixture.sh $<TARGET_FILE:fovx_cli>
                                              ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/fused_map_fixture)
  # Chapter 4 end to end: fused maps, validation and a fusion frame byte for byte (fixtures/goldens/chapter4).
  add_test(NAME chapter4_goldens COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/chapter4_goldens.sh $<TARGET_FILE:fovx_cli>
                                         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/chapter4_goldens)
endif()
# Kills at points spread over a run: the release build only, whose runs are short enough to be hit at many
# points (the recovery code runs under the sanitizers in result_directory_test).
if(NOT FOVX_SANITIZE)
  add_test(NAME fault_injection COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/fault_injection.sh $<TARGET_FILE:fovx_cli>)
endif()
# CMake splits test names at ';' and Catch2 passes a filter that matches nothing: --warn NoTests makes
# such a test fail instead of silently running nothing.
catch_discover_tests(fovx_tests EXTRA_ARGS --warn NoTests)

add_test(NAME traceability COMMAND fovx_cli trace --root ${PROJECT_SOURCE_DIR})
add_test(NAME trace_EQ-2.20 COMMAND fovx_cli trace --root ${PROJECT_SOURCE_DIR} EQ-2.20)
add_test(NAME trace_EQ-3.6 COMMAND fovx_cli trace --root ${PROJECT_SOURCE_DIR} EQ-3.6)
# An equation number as the dissertation prints it finds its entry.
add_test(NAME trace_tag_4.13 COMMAND fovx_cli trace --root ${PROJECT_SOURCE_DIR} "\\tag{4.13}")
set_tests_properties(trace_tag_4.13 PROPERTIES PASS_REGULAR_EXPRESSION "EQ-4.13 — pixels per metre")
add_test(NAME trace_site_in_browser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/trace_site_browser.sh $<TARGET_FILE:fovx_cli>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/trace_site_browser)
add_test(NAME conformance_vectors COMMAND fovx_cli conform ${PROJECT_SOURCE_DIR}/fixtures/vectors)
add_test(NAME cli_errors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_errors.sh $<TARGET_FILE:fovx_cli>
                                    ${CMAKE_CURRENT_SOURCE_DIR}/data)
# The demo runs once (its log beside its directory); the browser then opens the report it wrote. Two runs
# of the demo cost 2 min of the sanitizer build's tests.
add_test(NAME demo_runs COMMAND bash -c "\"$1\" demo --out \"$2\" --scans 40 > \"$2.log\" 2>&1 || { tail -20 \"$2.log\"; exit 1; }"
                              demo_runs $<TARGET_FILE:fovx_cli> ${CMAKE_CURRENT_BINARY_DIR}/demo)
set_tests_properties(demo_runs PROPERTIES FIXTURES_SETUP demo_output)
add_test(NAME report_in_browser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_browser.sh ${CMAKE_CURRENT_BINARY_DIR}/demo
         ${CMAKE_CURRENT_BINARY_DIR}/report_browser)
set_tests_properties(report_in_browser PROPERTIES FIXTURES_REQUIRED demo_output)
add_test(NAME calibrate_formats COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/calibrate_formats.sh $<TARGET_FILE:fovx_cli>
                                           ${CMAKE_CURRENT_BINARY_DIR}/calibrate_formats)
add_test(NAME bag_round_trip COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bag_round_trip.sh $<TARGET_FILE:fovx_cli>
                                        ${CMAKE_CURRENT_BINARY_DIR}/bag_round_trip)
add_test(NAME install_consumer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_consumer.sh ${PROJECT_BINARY_DIR}
                                          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_consumer
                                          ${CMAKE_BUILD_TYPE})
add_test(NAME vectors_regenerate COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vectors/regenerate.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(vectors_regenerate PROPERTIES SKIP_RETURN_CODE 77)
# The scalings the mathematics guarantees (P up to scale and sign, a ray's points one pixel, lengths,
# counts), on every value vector of 44 IDs: 51 batch runs of fovx, seconds even under the sanitizers.
add_test(NAME scale_sweep COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/sweeps/scale_invariance.py
                                  $<TARGET_FILE:fovx_cli> ${PROJECT_SOURCE_DIR})
# Every numeric input of every eval ID set to NaN, +Inf and -Inf, one at a time: each must be rejected under
# its own name (tools/sweeps/nonfinite_inputs.py). 2865 cases, one `fovx eval --jsonl --keep-going` batch
# per ID (tools/sweeps/eval_batch.py): 15 s in the release build (5 min when every case was a process of its
# own); in the release build only, since the fuzz harnesses cover bad input under the sanitizers.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME nonfinite_sweep COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/sweeps/nonfinite_inputs.py
                                        $<TARGET_FILE:fovx_cli> ${PROJECT_SOURCE_DIR})
  # The same inputs set to ±1e308, 5e-324 and -0 (tools/sweeps/extreme_inputs.py, 3820 cases, 15 s; 8-10 min
  # a process a case): each accepted with finite outputs or rejected naming the input. They start first.
  add_test(NAME extreme_sweep COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/sweeps/extreme_inputs.py
                                      $<TARGET_FILE:fovx_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(extreme_sweep nonfinite_sweep PROPERTIES COST 10000)
  # Every string input (a choice, a symbol string) set to a value the spec does not name: each rejected
  # naming the input (tools/sweeps/enum_inputs.py, 7 cases, 2 s).
  # Every include of another module goes to a lower layer (docs/architecture.md, "Boundaries").
  add_test(NAME include_layers COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/checks/include_layers.py ${PROJECT_SOURCE_DIR})
  # Every C++ source as .clang-format lays it out (clang-format-14).
  add_test(NAME format_check COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/checks/format_check.py ${PROJECT_SOURCE_DIR})
  add_test(NAME enum_sweep COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/sweeps/enum_inputs.py
                                   $<TARGET_FILE:fovx_cli> ${PROJECT_SOURCE_DIR})
  # Every tie a spec entry decides, drawn where it happens exactly and compared with the spec's words
  # (tools/sweeps/exact_ties.py, 540 cases over 9 IDs, 3 s).
  add_test(NAME tie_sweep COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/sweeps/exact_ties.py $<TARGET_FILE:fovx_cli>)
  # Both ends of every interval the spec states for a scalar input, open or closed as stated, with the
  # nearest numbers outside and inside (tools/sweeps/interval_ends.py, 492 cases, 10 s).
  add_test(NAME interval_sweep COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/sweeps/interval_ends.py
                                       $<TARGET_FILE:fovx_cli> ${PROJECT_SOURCE_DIR})
endif()
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT FOVX_SANITIZE)
  add_test(NAME map_streaming_memory COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/map_streaming_memory.sh
                                             $<TARGET_FILE:fovx_cli> ${CMAKE_CURRENT_BINARY_DIR}/map_streaming_memory)
  # import-bag streams its frames: 48 frames of 4 MB peak within 20 % of 24 (the import that held them: 1.53).
  add_test(NAME bag_streaming_memory COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/bag_streaming_memory.py
                                             $<TARGET_FILE:fovx_cli> ${CMAKE_CURRENT_BINARY_DIR}/bag_streaming_memory)
endif()
if(FOVX_BUILD_BENCH)
  add_test(NAME edge_hits_smoke COMMAND fovx_bench_edge_hits --out ${CMAKE_CURRENT_BINARY_DIR}/edge_hits)
  add_test(NAME calibration_study_smoke COMMAND fovx_bench_calibration --runs 3 --min-views 6 --max-views 7
                                               --out ${CMAKE_CURRENT_BINARY_DIR}/calibration_study)
  # Every benchmark answers --help (CLI11) with exit status 0 and does no work.
  foreach(bench IN ITEMS fovx_bench_edges fovx_bench_simulate fovx_bench_free_marking fovx_bench_scan_dat
                         fovx_bench_calibration fovx_bench_edge_hits fovx_bench_fuse fovx_bench_sculpting
                         fovx_bench_fused_map)
    add_test(NAME ${bench}_help COMMAND ${bench} --help)
  endforeach()
endif()
