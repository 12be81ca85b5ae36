# The documentation's links: every relative link of README.md and docs/*.md names a file of
# the repository and, with #anchor, a heading of it (checkLinks.py; its self-test checks the
# anchor rule and that a broken link and anchor are caught).
add_test(NAME docs_linkCheckerSelfTest COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/checkLinks.py -self-test)
add_test(NAME docs_links COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/checkLinks.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_linkCheckerSelfTest docs_links PROPERTIES TIMEOUT 60 LABELS docs)
