# link_tests_asan: the link tests and every sp_link source compiled again with
# -fsanitize=address,undefined, so the parser's robustness tests run under AddressSanitizer.
# Only these sources are instrumented; sp_link's dependencies (sp_mission, sp_geo, Qt, GTest)
# are linked as they are.
get_target_property(_sp_link_sources sp_link SOURCES)
get_target_property(_sp_link_dir sp_link SOURCE_DIR)
set(_sp_link_asan_sources "")
foreach(_src IN LISTS _sp_link_sources)
    if(_src MATCHES "\\.cpp$")
        list(APPEND _sp_link_asan_sources ${_sp_link_dir}/${_src})
    endif()
endforeach()

set(_sp_asan_flags -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
add_executable(link_tests_asan ${STRIPPILOT_LINK_TEST_SOURCES} ${_sp_link_asan_sources})
target_include_directories(link_tests_asan PRIVATE ${STRIPPILOT_CORE_INCLUDE} ${PROJECT_SOURCE_DIR}/core)
target_compile_options(link_tests_asan PRIVATE ${_sp_asan_flags})
target_link_options(link_tests_asan PRIVATE -fsanitize=address,undefined)
get_target_property(_sp_link_deps sp_link LINK_LIBRARIES)
target_link_libraries(link_tests_asan PRIVATE ${_sp_link_deps} GTest::gtest GTest::gmock GTest::gtest_main)
target_compile_definitions(link_tests_asan PRIVATE
    STRIPPILOT_TEST_DATA_DIR="${STRIPPILOT_TEST_DATA_DIR}"
    STRIPPILOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# One ctest entry for the whole binary (not one per test), so the ASan run shows as its own line.
add_test(NAME link_tests_asan COMMAND link_tests_asan)
set_tests_properties(link_tests_asan PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1")
