# sp_document: the mission being edited, its undo stack and the commands that change it.
add_library(sp_document STATIC
    mission_document.h mission_document.cpp
    commands.h commands.cpp
)
target_include_directories(sp_document PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sp_document
    PUBLIC sp_mission Qt6::Gui
    PRIVATE StripPilot::warnings)
