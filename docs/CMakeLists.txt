# The manual (docs/, MyST Markdown, Sphinx): `cmake --build build --target docs` (tools/docs.sh) regenerates
# the reference tables from the program and builds HTML into build/docs/html with warnings as errors.
add_custom_target(docs
  COMMAND bash ${CMAKE_SOURCE_DIR}/tools/docs.sh $<TARGET_FILE:monotower> ${CMAKE_BINARY_DIR}/docs/html
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  DEPENDS monotower
  COMMENT "manual: build/docs/html/index.html"
  USES_TERMINAL)

if(BUILD_TESTING)
  set(check ${CMAKE_SOURCE_DIR}/tools/check_docs.py)
  # Sphinx with -W; skipped (exit 77) with a message when Sphinx, MyST or furo is not installed.
  add_test(NAME docs_build COMMAND /usr/bin/python3 ${check} sphinx ${CMAKE_SOURCE_DIR}/docs
           ${CMAKE_BINARY_DIR}/docs/test-html)
  set_tests_properties(docs_build PROPERTIES LABELS docs SKIP_RETURN_CODE 77 FIXTURES_SETUP docs_html
                       TIMEOUT 600)
  add_test(NAME docs_links COMMAND /usr/bin/python3 ${check} links ${CMAKE_BINARY_DIR}/docs/test-html)
  set_tests_properties(docs_links PROPERTIES LABELS docs FIXTURES_REQUIRED docs_html SKIP_RETURN_CODE 77)
  add_test(NAME docs_tables COMMAND /usr/bin/python3 ${check} tables $<TARGET_FILE:monotower>
           ${CMAKE_SOURCE_DIR})
  add_test(NAME docs_help COMMAND /usr/bin/python3 ${check} help $<TARGET_FILE:monotower> ${CMAKE_SOURCE_DIR})
  add_test(NAME docs_pages COMMAND /usr/bin/python3 ${check} pages ${CMAKE_SOURCE_DIR})
  set_tests_properties(docs_tables docs_help docs_pages PROPERTIES LABELS "docs;quick")
  # The HDF5 dataset reference against the files small example runs write today (~15 s).
  add_test(NAME docs_hdf5 COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/hdf5_reference.py
           $<TARGET_FILE:monotower> ${CMAKE_SOURCE_DIR}/docs/reference/generated/hdf5-datasets.md --check
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(docs_hdf5 PROPERTIES LABELS "docs;slow" TIMEOUT 300)
endif()
