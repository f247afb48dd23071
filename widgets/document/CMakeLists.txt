# sp_document: the mission being edited, its undo stack, the commands that change it and the
# worker that plans it off the GUI thread.
add_library(sp_document STATIC
    plan_runner.h plan_runner.cpp
    mission_document.h mission_document.cpp
    commands.h commands.cpp
)
target_include_directories(sp_document PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sp_document
    PUBLIC sp_mission Qt6::Gui
    PRIVATE StripPilot::warnings)
