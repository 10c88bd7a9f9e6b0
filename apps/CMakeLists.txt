# apps/: command-line tools. They use only the public API (ddcodec::ddcodec) and CLI11.
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)

# What the ddtools share (apps/cli/, one concern per file): exit codes and the StatusCode
# mapping, failure reports, command-line parsing, decoder limits, files, atomic outputs,
# signals, the progress line, terminal-safe text, JSON, main().
add_library(ddc_cli_common STATIC
  cli/arguments.cc
  cli/decode_limits.cc
  cli/display_text.cc
  cli/exit_codes.cc
  cli/failure_report.cc
  cli/files.cc
  cli/json.cc
  cli/progress.cc
  cli/run_main.cc
  cli/safe_output.cc
  cli/signals.cc)
target_link_libraries(ddc_cli_common PUBLIC ddcodec::ddcodec CLI11::CLI11 Threads::Threads)
ddc_target_warnings(ddc_cli_common)

function(ddc_add_app name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ddcodec::ddcodec CLI11::CLI11)
  ddc_target_warnings(${name})
endfunction()

ddc_add_app(ddgen ddgen.cc)            # procedural animation -> folder of mesh files
ddc_add_app(ddmeshinfo ddmeshinfo.cc)  # folder of mesh files -> report (and a rewritten copy)
ddc_add_app(ddmesh ddmesh.cc)          # Laplacian processing: curvature, smooth, param, edit, morph, lsmesh
ddc_add_app(ddenc ddenc.cc)            # folder of mesh files -> .ddm (fixed or rate control)
ddc_add_app(dddec dddec.cc)            # .ddm -> folder of mesh files
ddc_add_app(ddinfo ddinfo.cc)          # .ddm -> header, options, bytes per chunk
ddc_add_app(ddcmp ddcmp.cc)            # two animations -> KG, STED, RMSE, max error
foreach(tool IN ITEMS ddgen ddmeshinfo ddenc dddec ddinfo ddcmp)
  target_link_libraries(${tool} PRIVATE ddc_cli_common)
endforeach()

if(DDC_INSTALL)
  install(TARGETS ddgen ddmeshinfo ddmesh ddenc dddec ddinfo ddcmp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
