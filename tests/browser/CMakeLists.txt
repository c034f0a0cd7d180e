# Headless chromium checks of report.html and index.html (issue 16): a real
# --quick run of the demo, its pages loaded from file:// with no console
# error or failed load, a screenshot that is not blank, the video playing,
# sorting on a click, and faults injected into copies that must be caught.
# Debian's python3 (standard library only) drives chromium over
# --remote-debugging-pipe. scripts/setup.sh installs chromium: without it the test fails.
if(TARGET odori)
  add_test(NAME browser.report_pages
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_pages_test.py $<TARGET_FILE:odori>
            ${CMAKE_BINARY_DIR}/test-runs/browser
    WORKING_DIRECTORY ${ODORI_SOURCE_ROOT})
  set_tests_properties(browser.report_pages PROPERTIES LABELS browser TIMEOUT 300)
endif()
