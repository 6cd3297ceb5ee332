# continuum_cli: the headless verbs (check, later fit/render/bench). Links no GLFW and opens no display.
file(GLOB CONTINUUM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(continuum_cli STATIC ${CONTINUUM_CLI_SOURCES})
target_link_libraries(continuum_cli PUBLIC continuum_core PRIVATE nlohmann_json::nlohmann_json continuum_warnings)
