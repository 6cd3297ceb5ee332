# continuum_cli: the headless verbs check, fit and bench. Links no GLFW and opens no display.
# render.cpp and replay.cpp draw with GL and the editor: they are built into continuum_editor (app/CMakeLists.txt).
file(GLOB CONTINUUM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CONTINUUM_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/render.cpp ${CMAKE_CURRENT_SOURCE_DIR}/replay.cpp
                                          ${CMAKE_CURRENT_SOURCE_DIR}/bench_edit.cpp)
add_library(continuum_cli STATIC ${CONTINUUM_CLI_SOURCES})
target_link_libraries(continuum_cli PUBLIC continuum_core PRIVATE nlohmann_json::nlohmann_json continuum_warnings)
