# The library: one folder per pipeline module. The CLI is a thin layer on top of it.
add_library(fovx
  core/invalid_argument.cpp
  core/require.cpp
  geometry/rotation.cpp
  geometry/exact_dot_sign.cpp
  geometry/printed_forms.cpp
  geometry/rigid_transform.cpp
  geometry/pose_extrapolation.cpp
  geometry/navigation_history.cpp
  geometry/motion_compensation.cpp
  geometry/local_frame.cpp
  geometry/ros_frames.cpp
  geometry/principal_components.cpp
  core/random.cpp
  core/file_error.cpp
  core/atomic_file.cpp
  core/output_lock.cpp
  core/result_directory.cpp
  core/located_json.cpp
  core/text_table.cpp
  sensors/laser_beam.cpp
  sensors/time_of_flight.cpp
  sensors/intensity.cpp
  sensors/scan_geometry.cpp
  sensors/beam_model.cpp
  sensors/inverse_sensor_model.cpp
  sensors/camera_model.cpp
  sensors/camera.cpp
  sensors/distortion.cpp
  sensors/presets.cpp
  sensors/printed_forms.cpp
  edges/image_filters.cpp
  edges/canny.cpp
  edges/histogram_concavity.cpp
  edges/segmentation_check.cpp
  edges/preprocessing.cpp
  map/grid_index.cpp
  map/ray_traversal.cpp
  map/occupancy.cpp
  map/ray_update.cpp
  map/octree_integration.cpp
  map/octree_path.cpp
  map/occupancy_map.cpp
  map/free_marking.cpp
  map/free_marking_approaches.cpp
  map/map_measures.cpp
  map/mapping_work.cpp
  map/leaf_comparison.cpp
  map/map_view.cpp
  map/enu_tree.cpp
  map/map_file_check.cpp
  dataset/dataset_writer.cpp
  dataset/dataset_directory.cpp
  dataset/dataset_reader.cpp
  dataset/frame_image.cpp
  dataset/true_range_image.cpp
  io/heap_policy.cpp
  io/stderr_silenced.cpp
  io/map_file_reader.cpp
  sim/scene.cpp
  sim/photo_texture.cpp
  sim/trajectory.cpp
  sim/laser_simulator.cpp
  sim/camera_simulator.cpp
  sim/navigation_simulator.cpp
  sim/scenario.cpp
  sim/target_views.cpp
  sim/simulation.cpp
  sim/pictures.cpp
  sim/extent_study.cpp
  calibration/line_features.cpp
  calibration/extrinsic_solver.cpp
  calibration/laser_target.cpp
  calibration/image_target.cpp
  calibration/synthetic_views.cpp
  calibration/leg_pairing.cpp
  calibration/calibration_errors.cpp
  calibration/parameter_uncertainty.cpp
  fusion/edge_pixels.cpp
  fusion/pseudo_measurements.cpp
  fusion/line_subsets.cpp
  fusion/trapezoids.cpp
  fusion/laser_buffer.cpp
  fusion/segment_points.cpp
  fusion/segment_planes.cpp
  fusion/polygon_backprojection.cpp
  fusion/plane_merging.cpp
  fusion/snapshot.cpp
  fusion/range_comparison.cpp
  fusion/significance.cpp
  fusion/laser_trapezoid.cpp
  fusion/approximated_points.cpp
  fusion/laser_distance.cpp
  fusion/fused_integration.cpp
  validation/cell_plane_cut.cpp
  validation/contingency_table.cpp
  validation/detection_measures.cpp
  validation/ground_plane.cpp
  validation/extension_ceiling.cpp
  validation/occupied_cells.cpp
  validation/validation_trees.cpp
  validation/detection_curves.cpp
  pipeline/dataset_rays.cpp
  pipeline/dataset_mapping.cpp
  pipeline/navigation_window.cpp
  pipeline/dataset_calibration.cpp
  pipeline/dataset_fusion.cpp
  pipeline/cylinder_cells.cpp
  pipeline/truth_points.cpp
  pipeline/fusion_run_inputs.cpp
  pipeline/validation_run.cpp
  pipeline/frame_fusion.cpp
  pipeline/fused_map_run.cpp
  report/line_chart.cpp
  report/html_report.cpp
  report/validation_outcome.cpp
  conformance/calibration_evaluators.cpp
  conformance/fusion_evaluators.cpp
  conformance/validation_evaluators.cpp
  conformance/sensor_evaluators.cpp
  conformance/edge_evaluators.cpp
  conformance/map_evaluators.cpp
  conformance/json_io.cpp
  conformance/geometry_evaluators.cpp
  conformance/registry.cpp
  conformance/vector_runner.cpp
  trace/spec_index.cpp
  trace/coverage.cpp
  trace/id_dossier.cpp
  trace/trace_site.cpp
)
# Every project header is included as "fovx/<module>/<name>.hpp", in the tree as installed, so that a
# consumer's own core/ or map/ can never shadow ours. In the build tree include/fovx is a link to src/;
# installed, the headers are in include/fovx/ (cmake/install.cmake).
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/include)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/include/fovx SYMBOLIC)
target_include_directories(fovx PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(fovx SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(fovx
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json ${GeographicLib_LIBRARIES} opencv_core opencv_imgproc
         opencv_imgcodecs ${OCTOMAP_LIBRARIES} Threads::Threads
  PRIVATE fovx_options)

# ROS1 bags in and out (docs/rosbag.md): beside the library, so that fovx::fovx needs no ROS.
add_library(fovx_rosbag STATIC
  rosbag/bag_time.cpp
  rosbag/bag_file_check.cpp
  rosbag/bag_export.cpp
  rosbag/bag_import.cpp
)
target_link_libraries(fovx_rosbag PUBLIC fovx fovx::ros_bag PRIVATE fovx_options)

if(FOVX_FUZZ)
  return()  # the harnesses need the libraries only
endif()

# The commands the CLI runs, as a library: main.cpp parses the arguments and calls them, and the tests
# can reach them (tests/cli/exit_status_test.cpp).
add_library(fovx_commands STATIC
  cli/demo_command.cpp
  cli/demo_report.cpp
  cli/edges_command.cpp
  cli/exit_status.cpp
  cli/simulate_command.cpp
  cli/map_command.cpp
  cli/map_outputs.cpp
  cli/output_files.cpp
  cli/progress_report.cpp
  cli/fusion_request.cpp
  cli/dataset_input.cpp
  cli/fused_map_command.cpp
  cli/validate_command.cpp
  cli/trace_command.cpp
  cli/calibrate_command.cpp
  cli/calibration_formats.cpp
  cli/data_directory.cpp
  cli/fuse_command.cpp
  cli/fuse_pictures.cpp
  cli/bag_commands.cpp
)
target_link_libraries(fovx_commands PUBLIC fovx fovx_rosbag PRIVATE fovx_options opencv_core opencv_imgproc opencv_imgcodecs ZLIB::ZLIB)

# The command line (cli/command_line.hpp): each family of commands adds its options and what runs it.
add_executable(fovx_cli cli/main.cpp cli/command_line.cpp cli/protocol_command_lines.cpp cli/data_command_lines.cpp
                        cli/pipeline_command_lines.cpp)
set_target_properties(fovx_cli PROPERTIES OUTPUT_NAME fovx)
target_compile_definitions(fovx_cli PRIVATE FOVX_VERSION="${PROJECT_VERSION}")
target_link_libraries(fovx_cli PRIVATE fovx_commands fovx_options CLI11::CLI11)

# The tool's data beside its folder (cli/data_directory.hpp): in the build tree, links to the checkout.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/fovx)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/fixtures/scenarios ${PROJECT_BINARY_DIR}/share/fovx/scenarios SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/share/fovx/source SYMBOLIC)
set_target_properties(fovx_cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/src)
