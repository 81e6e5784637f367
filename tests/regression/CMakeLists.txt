# The project's own regression suite: `stemsim regress --junit` over scenarios/ (expected values
# from independent sources next to each scenario), then the JUnit file read back by a real XML
# parser (every expectation passed, counts consistent).
add_test(NAME regression.suite
  COMMAND stemsim regress ${CMAKE_CURRENT_SOURCE_DIR}/scenarios --quiet --jobs 2
          --out ${CMAKE_CURRENT_BINARY_DIR}/out --junit ${CMAKE_CURRENT_BINARY_DIR}/junit.xml
          --report ${CMAKE_CURRENT_BINARY_DIR}/report.html)
set_tests_properties(regression.suite PROPERTIES FIXTURES_SETUP regression_junit TIMEOUT 1200)
add_test(NAME regression.junit
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/app/check_junit.py
          ${CMAKE_CURRENT_BINARY_DIR}/junit.xml 2 5 0 0)
set_tests_properties(regression.junit PROPERTIES FIXTURES_REQUIRED regression_junit)
