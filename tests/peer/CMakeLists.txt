# The independent peer (docs/robot-link.md, "Independent peer"): node-mavlink, installed from npm
# into the build tree by the peer_npm_ci fixture, as the robot on the other end of a socat pty
# (robot_peer.mjs), and as a second decoder and encoder of every message StripPilot speaks
# (decode_frames.mjs, encode_frames.mjs).

# The scripts and the npm manifest go into one build directory, where `npm ci` puts node_modules:
# ES modules find their packages next to the importing file, not through NODE_PATH.
set(STRIPPILOT_PEER_DIR ${CMAKE_CURRENT_BINARY_DIR}/npm)
foreach(file package.json package-lock.json .npmrc mavlink_json.mjs robot_peer.mjs decode_frames.mjs
        encode_frames.mjs)
    configure_file(${file} ${STRIPPILOT_PEER_DIR}/${file} COPYONLY)
endforeach()

# Found at configure time when present; otherwise the name, so that a missing Node.js fails the
# tests with a clear message (npm_ci.sh) instead of leaving them out.
find_program(STRIPPILOT_NODE_EXECUTABLE node)
if(NOT STRIPPILOT_NODE_EXECUTABLE)
    set(STRIPPILOT_NODE_EXECUTABLE node)
endif()

add_test(NAME peer_npm_ci COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/npm_ci.sh ${STRIPPILOT_PEER_DIR})
set_tests_properties(peer_npm_ci PROPERTIES FIXTURES_SETUP peer_node_mavlink TIMEOUT 600)

add_executable(peer_tests peer_test_main.cpp peer_json.h peer_harness.h peer_upload_test.cpp peer_frames_test.cpp)
target_link_libraries(peer_tests PRIVATE sp_serial sp_link sp_mission GTest::gtest GTest::gmock StripPilot::warnings)
target_compile_definitions(peer_tests PRIVATE
    STRIPPILOT_CLI="$<TARGET_FILE:strippilot-cli>"
    STRIPPILOT_NODE="${STRIPPILOT_NODE_EXECUTABLE}"
    STRIPPILOT_PEER_DIR="${STRIPPILOT_PEER_DIR}"
    STRIPPILOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(peer_tests strippilot-cli)
gtest_discover_tests(peer_tests
    PROPERTIES FIXTURES_REQUIRED peer_node_mavlink
    DISCOVERY_TIMEOUT 60)
