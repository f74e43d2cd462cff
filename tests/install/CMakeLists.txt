# `cmake --install` and the installed binary finding its assets (tests/install/install_test.sh).
add_test(NAME install_binary_and_assets
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install_binary_and_assets PROPERTIES LABELS install)
