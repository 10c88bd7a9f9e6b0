# The viewer page (web/viewer/) in headless Chromium, against the native decoder. Needs the
# site built by scripts/build-web.sh into DDC_WEB_DIR (the test is skipped, visibly, without it,
# or without node, npm or chromium).
set(DDC_WEB_DIR "${PROJECT_BINARY_DIR}/web" CACHE PATH
    "The site scripts/build-web.sh built, for the web_viewer test")
if(TARGET ddgen AND TARGET ddenc AND TARGET dddec)
  add_test(NAME web_viewer
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/web_viewer_test.sh
      $<TARGET_FILE_DIR:ddenc> ${DDC_WEB_DIR} ${CMAKE_CURRENT_BINARY_DIR}/web_viewer_work)
  set_tests_properties(web_viewer PROPERTIES LABELS web TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()
