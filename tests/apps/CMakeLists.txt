# Command-line tools (label cli): ddgen -> ddmeshinfo round trips and error exits; the codec
# tools ddenc -> dddec -> ddcmp (+ ddinfo) end to end; their shared helper's exit-code table.
if(TARGET ddgen AND TARGET ddmeshinfo)
  add_test(NAME ddgen_ddmeshinfo_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ddgen_ddmeshinfo_test.sh
      $<TARGET_FILE:ddgen> $<TARGET_FILE:ddmeshinfo> ${CMAKE_CURRENT_BINARY_DIR}/ddgen_work)
  set_tests_properties(ddgen_ddmeshinfo_cli PROPERTIES LABELS cli TIMEOUT 120)
endif()
if(TARGET ddgen AND TARGET ddmeshinfo AND TARGET ddmesh)
  add_test(NAME ddmesh_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ddmesh_test.sh
      $<TARGET_FILE:ddgen> $<TARGET_FILE:ddmeshinfo> $<TARGET_FILE:ddmesh>
      ${CMAKE_CURRENT_BINARY_DIR}/ddmesh_work)
  set_tests_properties(ddmesh_cli PROPERTIES LABELS cli TIMEOUT 120)
endif()
if(TARGET ddgen AND TARGET ddenc AND TARGET ddmesh)
  # One vocabulary: ddenc and ddmesh read --laplacian from the same name table.
  add_test(NAME laplacian_names_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/laplacian_names_test.sh
      $<TARGET_FILE:ddgen> $<TARGET_FILE:ddenc> $<TARGET_FILE:ddmesh>
      ${CMAKE_CURRENT_BINARY_DIR}/laplacian_names_work)
  set_tests_properties(laplacian_names_cli PROPERTIES LABELS cli TIMEOUT 120)
endif()
if(TARGET ddenc AND TARGET dddec AND TARGET ddinfo AND TARGET ddcmp)
  add_test(NAME ddtools_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ddtools_test.sh
      $<TARGET_FILE_DIR:ddenc> ${CMAKE_CURRENT_BINARY_DIR}/ddtools_work)
  set_tests_properties(ddtools_cli PROPERTIES LABELS cli TIMEOUT 300)
  # Point caches (PC2, MDD) in and out, and pipes (-o - | dddec -).
  add_test(NAME point_cache_pipe_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/point_cache_pipe_test.sh
      $<TARGET_FILE_DIR:ddenc> ${CMAKE_CURRENT_BINARY_DIR}/point_cache_pipe_work)
  set_tests_properties(point_cache_pipe_cli PROPERTIES LABELS cli TIMEOUT 120)
  # glTF input (built here, and the shared Flamingo.glb / Fox.glb when present).
  add_test(NAME gltf_input_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gltf_input_test.sh
      $<TARGET_FILE_DIR:ddenc> ${CMAKE_CURRENT_BINARY_DIR}/gltf_input_work
      ${DDC_SHARED_DATASETS_DIR}/gltf)
  set_tests_properties(gltf_input_cli PROPERTIES LABELS cli TIMEOUT 120)
  add_test(NAME ddenc_targets_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ddenc_targets_test.sh
      $<TARGET_FILE_DIR:ddenc> ${CMAKE_CURRENT_BINARY_DIR}/ddenc_targets_work)
  set_tests_properties(ddenc_targets_cli PROPERTIES LABELS cli TIMEOUT 300)
  ddc_add_gtest(NAME cli_common_tests SOURCES
    cli/decode_limits_test.cc
    cli/display_text_test.cc
    cli/exit_codes_test.cc
    cli/json_test.cc
    cli/safe_output_test.cc
    LABELS cli unit)
  target_link_libraries(cli_common_tests PRIVATE ddc_cli_common)
endif()
if(TARGET dddec AND TARGET ddinfo AND TARGET ddcmp)
  # Hostile streams (issue 16): the streams are written by make_hostile_streams (tests/codec/).
  add_test(NAME hostile_streams_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_streams_test.sh
      $<TARGET_FILE_DIR:dddec> $<TARGET_FILE:make_hostile_streams> ${CMAKE_CURRENT_BINARY_DIR}/hostile_streams_work)
  set_tests_properties(hostile_streams_cli PROPERTIES LABELS cli TIMEOUT 300)
endif()
if(TARGET ddenc AND TARGET dddec)
  # Busy vertices (issue 16): 10^6 duplicate faces encoded exactly, a 10^5-corner polygon refused.
  # Not timed; the TIMEOUT is the guard (about 10 s here; the duplicates never finished before).
  add_test(NAME busy_mesh_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/busy_mesh_test.sh
      $<TARGET_FILE_DIR:ddenc> ${CMAKE_CURRENT_BINARY_DIR}/busy_mesh_work)
  set_tests_properties(busy_mesh_cli PROPERTIES LABELS cli TIMEOUT 300)
endif()
if(TARGET ddgen AND TARGET ddenc AND TARGET dddec AND TARGET ddmeshinfo AND TARGET ddmesh)
  # No data loss: --force, read-only folder, injected write failure, signals mid-write.
  add_test(NAME attributes_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/attributes_cli_test.sh
      $<TARGET_FILE_DIR:ddenc> ${CMAKE_CURRENT_BINARY_DIR}/attributes_work)
  set_tests_properties(attributes_cli PROPERTIES LABELS cli TIMEOUT 120)
  add_test(NAME no_data_loss_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_data_loss_test.sh
      $<TARGET_FILE_DIR:ddenc> ${CMAKE_CURRENT_BINARY_DIR}/no_data_loss_work)
  set_tests_properties(no_data_loss_cli PROPERTIES LABELS cli TIMEOUT 300)
endif()
if(TARGET ddgen AND TARGET ddenc AND TARGET dddec)
  # dddec -o x.glb, checked by the Khronos glTF-Validator (npm; skipped when unavailable).
  add_test(NAME gltf_output_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gltf_output_test.sh
      $<TARGET_FILE_DIR:ddenc> ${CMAKE_BINARY_DIR}/gltf-validator
      ${CMAKE_CURRENT_BINARY_DIR}/gltf_output_work)
  set_tests_properties(gltf_output_cli PROPERTIES LABELS cli TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()
if(TARGET ddenc AND TARGET dddec AND DDC_WITH_ASSIMP)
  # Assimp input (Collada written by the test, bad files, --input-format, Fox.glb read both ways).
  add_test(NAME assimp_input_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/assimp_input_test.sh
      $<TARGET_FILE_DIR:ddenc> ${CMAKE_CURRENT_BINARY_DIR}/assimp_input_work
      ${DDC_SHARED_DATASETS_DIR}/gltf)
  set_tests_properties(assimp_input_cli PROPERTIES LABELS cli TIMEOUT 120)
endif()
